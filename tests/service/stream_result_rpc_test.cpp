// StreamResult and the message limit of GetResult, in process: a result larger than the
// server's --max-message-bytes is RESOURCE_EXHAUSTED on GetResult, naming StreamResult, and
// arrives whole through StreamResult, equal to the local solve; small results keep working
// on both.
#include "server/service/stream_result_rpc.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "server/service/logging.h"
#include "server/service/luxbound_server.h"
#include "service/grpc_test_client.h"
#include "service/temp_dir.h"
#include "service/test_scenes.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using ::testing::HasSubstr;

// The tiny scene with its grid made `count` x `count` cells.
luxbound::v1::Scene scene_with_grid(int count) {
  luxbound::v1::Scene scene = testing::tiny_scene();
  scene.mutable_grids(0)->set_count_u(count);
  scene.mutable_grids(0)->set_count_v(count);
  return scene;
}

struct Streamed {
  grpc::Status status;
  int chunks = 0;
  int64_t total_bytes = -1;
  std::string bytes;
};

Streamed stream(testing::Stub& stub, const std::string& name) {
  grpc::ClientContext context;
  context.set_deadline(testing::in_seconds(60));
  luxbound::v1::GetResultRequest request;
  request.set_name(name);
  auto reader = stub.StreamResult(&context, request);
  Streamed streamed;
  luxbound::v1::ResultChunk chunk;
  while (reader->Read(&chunk)) {
    if (streamed.chunks++ == 0) streamed.total_bytes = chunk.total_bytes();
    EXPECT_LE(chunk.data().size(), kResultChunkBytes);
    streamed.bytes += chunk.data();
  }
  streamed.status = reader->Finish();
  return streamed;
}

class StreamResultTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { configure_logging("warn", LogFormat::kText).IgnoreError(); }

  void SetUp() override {
    ServerOptions options;
    options.listen = "127.0.0.1:0";
    options.data_dir = (dir_.path() / "data").string();
    options.max_message_bytes = int64_t{4} << 20;  // the smallest limit allowed
    options.threads_per_job = 2;
    absl::StatusOr<std::unique_ptr<LuxboundServer>> server = LuxboundServer::start(options);
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    stub_ = testing::make_stub(server_->address());
  }

  // Submits and waits for SUCCEEDED.
  std::string solved(const luxbound::v1::Scene& scene) {
    Job job;
    const grpc::Status s = testing::submit(*stub_, scene, testing::loose_targets(), &job);
    EXPECT_TRUE(s.ok()) << s.error_message();
    const testing::Watched watched = testing::watch(*stub_, job.name(), 120);
    EXPECT_TRUE(watched.status.ok()) << watched.status.error_message();
    EXPECT_EQ(watched.events.back().state(), Job::SUCCEEDED);
    return job.name();
  }

  testing::TempDir dir_;
  std::unique_ptr<LuxboundServer> server_;
  std::unique_ptr<testing::Stub> stub_;
};

TEST_F(StreamResultTest, AResultOverTheMessageLimitIsStreamedWhole) {
  const luxbound::v1::Scene scene = scene_with_grid(400);  // 160 000 cells, about 4.6 MB
  const std::string name = solved(scene);

  grpc::ClientContext context;
  luxbound::v1::GetResultRequest request;
  request.set_name(name);
  luxbound::v1::SolveResult unary;
  const grpc::Status too_big = stub_->GetResult(&context, request, &unary);
  EXPECT_EQ(too_big.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(too_big.error_message(), HasSubstr("--max-message-bytes 4194304"));
  EXPECT_THAT(too_big.error_message(), HasSubstr("fetch it with StreamResult"));

  const Streamed streamed = stream(*stub_, name);
  ASSERT_TRUE(streamed.status.ok()) << streamed.status.error_message();
  EXPECT_GT(streamed.total_bytes, int64_t{4} << 20);
  EXPECT_EQ(streamed.total_bytes, static_cast<int64_t>(streamed.bytes.size()));
  EXPECT_GE(streamed.chunks, 5);
  luxbound::v1::SolveResult result;
  ASSERT_TRUE(result.ParseFromString(streamed.bytes));
  ASSERT_EQ(result.grids_size(), 1);
  EXPECT_EQ(result.grids(0).cells_size(), 400 * 400);
  testing::clear_run_dependent_stats(&result);
  EXPECT_EQ(result.SerializeAsString(),
            testing::local_result(scene, testing::loose_targets()).SerializeAsString());
}

TEST_F(StreamResultTest, ASmallResultComesBothWaysAlike) {
  const std::string name = solved(testing::tiny_scene());
  grpc::ClientContext context;
  luxbound::v1::GetResultRequest request;
  request.set_name(name);
  luxbound::v1::SolveResult unary;
  ASSERT_TRUE(stub_->GetResult(&context, request, &unary).ok());
  const Streamed streamed = stream(*stub_, name);
  ASSERT_TRUE(streamed.status.ok());
  EXPECT_EQ(streamed.chunks, 1);
  EXPECT_EQ(streamed.bytes, unary.SerializeAsString());
}

TEST_F(StreamResultTest, ErrorsAreThoseOfGetResult) {
  EXPECT_EQ(stream(*stub_, "jobs/0123456789abcdef").status.error_code(),
            grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(stream(*stub_, "nonsense").status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  Job queued;
  ASSERT_TRUE(
      testing::submit(*stub_, api::demo_office_scene(), testing::slow_targets(30), &queued).ok());
  const Streamed early = stream(*stub_, queued.name());
  EXPECT_EQ(early.status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(early.chunks, 0);
  grpc::ClientContext context;
  luxbound::v1::CancelJobRequest cancel;
  cancel.set_name(queued.name());
  Job cancelled;
  EXPECT_TRUE(stub_->CancelJob(&context, cancel, &cancelled).ok());
}

}  // namespace
}  // namespace luxbound::service

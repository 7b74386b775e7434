// WatchJob end to end: hundreds of streams on the real luxbound-server, which now holds them
// as callback reactors (server/service/watch_job_reactor.h), not a thread each: its thread
// count, read from /proc/PID/task, stays far under the streams it holds. Then the job's
// cancel ends them all, and a SIGTERM ends open streams cleanly within the shutdown grace.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "server/api/demo_scene.h"
#include "service/async_watch.h"
#include "service/grpc_test_client.h"
#include "service/server_process.h"
#include "service/temp_dir.h"
#include "service/test_scenes.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using testing::AsyncWatch;
using testing::ServerProcess;

constexpr const char* kServer = LUXBOUND_SERVER_PATH;
constexpr int kStreams = 300;
constexpr int kStreamsPerConnection = 100;

class WatchJobE2e : public ::testing::Test {
 protected:
  void TearDown() override {
    if (HasFailure()) {
      std::ifstream in(log_path());
      std::stringstream ss;
      ss << in.rdbuf();
      std::cout << "luxbound-server log:\n" << ss.str();
    }
  }

  std::unique_ptr<ServerProcess> start() {
    std::unique_ptr<ServerProcess> server = ServerProcess::start(
        kServer,
        {"--listen", "127.0.0.1:0", "--data-dir", (dir_.path() / "data").string(), "--workers", "1",
         "--threads-per-job", "1", "--shutdown-grace-seconds", "1"},
        log_path());
    EXPECT_NE(server, nullptr);
    return server;
  }
  std::string log_path() const { return (dir_.path() / "server.log").string(); }

  // kStreams watches of `name`, spread over connections of their own.
  std::vector<std::unique_ptr<AsyncWatch>> open_streams(const std::string& address,
                                                        const std::string& name) {
    for (int i = 0; i < kStreams; i += kStreamsPerConnection) {
      grpc::ChannelArguments args;
      args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
      stubs_.push_back(luxbound::v1::LightingAnalysis::NewStub(
          grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args)));
    }
    std::vector<std::unique_ptr<AsyncWatch>> watches;
    for (int i = 0; i < kStreams; ++i) {
      watches.push_back(std::make_unique<AsyncWatch>(*stubs_[i / kStreamsPerConnection], name));
    }
    return watches;
  }

  // A job RUNNING until cancelled (the office with a target it cannot meet).
  Job running_job(testing::Stub& stub) {
    Job job;
    const grpc::Status status =
        testing::submit(stub, api::demo_office_scene(), testing::slow_targets(300), &job);
    EXPECT_TRUE(status.ok()) << status.error_message();
    EXPECT_EQ(testing::wait_for_state(stub, job.name(), Job::RUNNING, 60).state(), Job::RUNNING);
    return job;
  }

  testing::TempDir dir_;
  std::vector<std::unique_ptr<testing::Stub>> stubs_;
};

TEST_F(WatchJobE2e, ThreeHundredStreamsOnFewServerThreadsAllEndWithTheCancel) {
  auto server = start();
  ASSERT_NE(server, nullptr);
  auto stub = testing::make_stub(server->address());
  const Job job = running_job(*stub);
  const int threads_before = testing::thread_count(std::to_string(server->pid()));
  auto watches = open_streams(server->address(), job.name());
  for (auto& watch : watches) ASSERT_TRUE(watch->wait_for_events(1, 60));
  const int threads_held = testing::thread_count(std::to_string(server->pid()));
  std::cout << "server threads: " << threads_before << " before, " << threads_held << " with "
            << kStreams << " streams held\n";
  // The synchronous WatchJob had one server thread per stream (kStreams + about 20).
  EXPECT_LT(threads_held, kStreams / 4);
  EXPECT_LT(threads_held - threads_before, 20);

  grpc::ClientContext context;
  context.set_deadline(testing::in_seconds(30));
  luxbound::v1::CancelJobRequest cancel;
  cancel.set_name(job.name());
  Job cancelled;
  ASSERT_TRUE(stub->CancelJob(&context, cancel, &cancelled).ok());
  for (auto& watch : watches) {
    ASSERT_TRUE(watch->wait_done(60));
    EXPECT_TRUE(watch->status().ok()) << watch->status().error_message();
    EXPECT_EQ(watch->events().back().state(), Job::CANCELLED);
  }
}

TEST_F(WatchJobE2e, SigtermEndsOpenStreamsWithUnavailableWithinTheGrace) {
  auto server = start();
  ASSERT_NE(server, nullptr);
  auto stub = testing::make_stub(server->address());
  const Job job = running_job(*stub);
  auto watches = open_streams(server->address(), job.name());
  for (auto& watch : watches) ASSERT_TRUE(watch->wait_for_events(1, 60));
  const auto before = std::chrono::steady_clock::now();
  server->signal(SIGTERM);
  // The running job gets --shutdown-grace-seconds 1 and stops at its next refinement round;
  // then the broadcast closes and the streams end UNAVAILABLE (a stream gRPC had to cancel
  // after its own 2 s grace would end CANCELLED).
  for (auto& watch : watches) {
    ASSERT_TRUE(watch->wait_done(30));
    EXPECT_EQ(watch->status().error_code(), grpc::StatusCode::UNAVAILABLE)
        << watch->status().error_message();
  }
  EXPECT_EQ(server->wait(30), 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  std::cout << kStreams << " streams ended and the server exited " << seconds
            << " s after SIGTERM\n";
  EXPECT_LT(seconds, 20);
}

}  // namespace
}  // namespace luxbound::service

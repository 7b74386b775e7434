// Tenants of the in-process server with a tokens file (plaintext on loopback, where the token
// check runs on gRPC's local credentials): every RPC without a valid token is
// UNAUTHENTICATED while health stays open; another tenant's job is NOT_FOUND on every RPC,
// with the same message as an unknown job; ListJobs and request_id are per tenant; quotas
// answer RESOURCE_EXHAUSTED naming the limit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "grpc_test_client.h"
#include "server/service/logging.h"
#include "server/service/luxbound_server.h"
#include "server/service/token_hash.h"
#include "temp_dir.h"
#include "test_scenes.h"
#include "token_hex.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using ::testing::HasSubstr;

constexpr const char* kTokenA = "token-of-acme-0123456789";
constexpr const char* kTokenB = "token-of-globex-9876543210";

// A call context with a deadline and, unless empty, the bearer token.
std::unique_ptr<grpc::ClientContext> context_with(const std::string& token) {
  auto context = std::make_unique<grpc::ClientContext>();
  context->set_deadline(testing::in_seconds(30));
  if (!token.empty()) context->AddMetadata("authorization", "Bearer " + token);
  return context;
}

class TenantsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { configure_logging("warn", LogFormat::kText).IgnoreError(); }

  void SetUp() override {
    tokens_path_ = (dir_.path() / "tokens").string();
    std::ofstream(tokens_path_) << "# test tenants\nacme " << hex(sha256(kTokenA)) << "\n"
                                << "globex " << hex(sha256(kTokenB)) << "\n";
  }

  void start(const TenantQuotas& quotas = {}) {
    ServerOptions options;
    options.listen = "127.0.0.1:0";
    options.data_dir = (dir_.path() / "data").string();
    options.shutdown_grace = absl::ZeroDuration();
    options.tokens_file = tokens_path_;
    options.quotas = quotas;
    absl::StatusOr<std::unique_ptr<LuxboundServer>> server = LuxboundServer::start(options);
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    channel_ = testing::make_channel(server_->address());
    stub_ = luxbound::v1::LightingAnalysis::NewStub(channel_);
  }

  grpc::Status submit(const std::string& token, Job* job, const std::string& request_id = "",
                      const luxbound::v1::Targets& targets = testing::loose_targets(),
                      const std::string& scene_name = "tiny",
                      const luxbound::v1::Scene& scene = testing::tiny_scene()) {
    luxbound::v1::SubmitJobRequest request;
    *request.mutable_scene() = scene;
    request.mutable_scene()->set_name(scene_name);
    *request.mutable_targets() = targets;
    request.set_request_id(request_id);
    return stub_->SubmitJob(context_with(token).get(), request, job);
  }

  Job submit_ok(const std::string& token, const std::string& request_id = "") {
    Job job;
    const grpc::Status status = submit(token, &job, request_id);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return job;
  }

  Job get(const std::string& token, const std::string& name, grpc::Status* status) {
    luxbound::v1::GetJobRequest request;
    request.set_name(name);
    Job job;
    *status = stub_->GetJob(context_with(token).get(), request, &job);
    return job;
  }

  Job wait_until_done(const std::string& token, const std::string& name) {
    const auto end = testing::in_seconds(60);
    grpc::Status status;
    Job job;
    do {
      job = get(token, name, &status);
      if (is_terminal(job.state())) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } while (std::chrono::system_clock::now() < end);
    return job;
  }

  std::vector<std::string> list(const std::string& token, grpc::Status* status) {
    luxbound::v1::ListJobsResponse response;
    *status =
        stub_->ListJobs(context_with(token).get(), luxbound::v1::ListJobsRequest(), &response);
    std::vector<std::string> names;
    for (const Job& job : response.jobs()) names.push_back(job.name());
    return names;
  }

  // Every RPC that names a job, as `token` on `name`: the statuses in the order Get, Watch,
  // Result, RenderMap, Cancel, Delete.
  std::vector<grpc::Status> every_job_rpc(const std::string& token, const std::string& name) {
    std::vector<grpc::Status> statuses;
    grpc::Status status;
    get(token, name, &status);
    statuses.push_back(status);
    {
      luxbound::v1::WatchJobRequest request;
      request.set_name(name);
      auto context = context_with(token);
      auto reader = stub_->WatchJob(context.get(), request);
      luxbound::v1::WatchJobResponse response;
      while (reader->Read(&response)) {
      }
      statuses.push_back(reader->Finish());
    }
    {
      luxbound::v1::GetResultRequest request;
      request.set_name(name);
      luxbound::v1::SolveResult result;
      statuses.push_back(stub_->GetResult(context_with(token).get(), request, &result));
    }
    {
      luxbound::v1::RenderMapRequest request;
      request.set_name(name);
      request.mutable_view()->set_grid_id("g");
      request.mutable_view()->set_width_px(64);
      request.set_format(luxbound::v1::MAP_FORMAT_PNG);
      auto context = context_with(token);
      auto reader = stub_->RenderMap(context.get(), request);
      luxbound::v1::RenderMapChunk chunk;
      while (reader->Read(&chunk)) {
      }
      statuses.push_back(reader->Finish());
    }
    {
      luxbound::v1::CancelJobRequest request;
      request.set_name(name);
      Job job;
      statuses.push_back(stub_->CancelJob(context_with(token).get(), request, &job));
    }
    {
      luxbound::v1::DeleteJobRequest request;
      request.set_name(name);
      google::protobuf::Empty empty;
      statuses.push_back(stub_->DeleteJob(context_with(token).get(), request, &empty));
    }
    return statuses;
  }

  testing::TempDir dir_;
  std::string tokens_path_;
  std::unique_ptr<LuxboundServer> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<luxbound::v1::LightingAnalysis::Stub> stub_;
};

TEST_F(TenantsTest, WithoutAValidTokenEveryRpcIsUnauthenticatedButHealthIsOpen) {
  start();
  const Job job = submit_ok(kTokenA);
  for (const std::string token : {"", "not-a-known-token"}) {
    Job ignored;
    const grpc::Status submitted = submit(token, &ignored);
    EXPECT_EQ(submitted.error_code(), grpc::StatusCode::UNAUTHENTICATED) << token;
    grpc::Status listed;
    list(token, &listed);
    EXPECT_EQ(listed.error_code(), grpc::StatusCode::UNAUTHENTICATED) << token;
    for (const grpc::Status& status : every_job_rpc(token, job.name())) {
      EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED)
          << "token \"" << token << "\": " << status.error_message();
    }
  }
  Job ignored;
  EXPECT_THAT(submit("", &ignored).error_message(), HasSubstr("authorization: Bearer"));
  // A token in the tokens file's place (the hash) is not a token either.
  EXPECT_EQ(submit(hex(sha256(kTokenA)), &ignored).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(testing::health_status(channel_), 1);  // SERVING, without a token
  EXPECT_EQ(testing::health_status(channel_, "luxbound.v1.LightingAnalysis"), 1);
}

TEST_F(TenantsTest, AnotherTenantsJobIsNotFoundOnEveryRpcAndAbsentFromItsList) {
  start();
  const Job queued = submit_ok(kTokenA);
  const Job done = wait_until_done(kTokenA, queued.name());
  ASSERT_EQ(done.state(), Job::SUCCEEDED);
  const std::string unknown = "jobs/0123456789abcdef";

  const std::vector<grpc::Status> of_other = every_job_rpc(kTokenB, done.name());
  const std::vector<grpc::Status> of_unknown = every_job_rpc(kTokenB, unknown);
  ASSERT_EQ(of_other.size(), 6u);
  const char* kRpcs[] = {"GetJob", "WatchJob", "GetResult", "RenderMap", "CancelJob", "DeleteJob"};
  for (size_t i = 0; i < of_other.size(); ++i) {
    EXPECT_EQ(of_other[i].error_code(), grpc::StatusCode::NOT_FOUND)
        << kRpcs[i] << ": " << of_other[i].error_message();
    EXPECT_EQ(of_other[i].error_message(), done.name() + " not found") << kRpcs[i];
    EXPECT_EQ(of_unknown[i].error_message(), unknown + " not found") << kRpcs[i];
  }
  grpc::Status status;
  EXPECT_TRUE(list(kTokenB, &status).empty());
  EXPECT_TRUE(status.ok()) << status.error_message();

  // The owner still has it, untouched by the other tenant's Cancel and Delete: its Get,
  // Result and Delete work.
  EXPECT_EQ(list(kTokenA, &status), std::vector<std::string>{done.name()});
  const std::vector<grpc::Status> of_owner = every_job_rpc(kTokenA, done.name());
  EXPECT_TRUE(of_owner[0].ok()) << of_owner[0].error_message();
  EXPECT_TRUE(of_owner[2].ok()) << of_owner[2].error_message();
  EXPECT_TRUE(of_owner[3].ok()) << of_owner[3].error_code() << " " << of_owner[3].error_message();
  EXPECT_EQ(of_owner[4].error_code(), grpc::StatusCode::FAILED_PRECONDITION);  // SUCCEEDED
  EXPECT_TRUE(of_owner[5].ok()) << of_owner[5].error_message();
}

TEST_F(TenantsTest, TwoTenantsOnOneConnectionEachSeeOnlyTheirOwnJobs) {
  // A proxy multiplexes many clients over one connection: the tenant is the call's, never the
  // connection's (gRPC's AuthContext is shared by a connection's calls).
  start();
  const Job a = submit_ok(kTokenA);
  const Job b = submit_ok(kTokenB);
  for (int round = 0; round < 3; ++round) {
    grpc::Status status;
    EXPECT_EQ(list(kTokenA, &status), std::vector<std::string>{a.name()});
    EXPECT_EQ(list(kTokenB, &status), std::vector<std::string>{b.name()});
    get(kTokenB, a.name(), &status);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
    get(kTokenA, a.name(), &status);
    EXPECT_TRUE(status.ok()) << status.error_message();
  }
}

TEST_F(TenantsTest, RequestIdsArePerTenant) {
  start();
  const Job a = submit_ok(kTokenA, "same-request-id");
  const Job b = submit_ok(kTokenB, "same-request-id");
  EXPECT_NE(a.name(), b.name());
  EXPECT_EQ(submit_ok(kTokenA, "same-request-id").name(), a.name());  // a retry
  EXPECT_EQ(submit_ok(kTokenB, "same-request-id").name(), b.name());
  // Another scene under a tenant's used request_id is that tenant's conflict only.
  Job ignored;
  EXPECT_EQ(
      submit(kTokenB, &ignored, "same-request-id", testing::loose_targets(), "other").error_code(),
      grpc::StatusCode::ALREADY_EXISTS);
}

TEST_F(TenantsTest, ActiveJobsQuotaIsPerTenantAndNamesTheLimit) {
  TenantQuotas quotas;
  quotas.max_active_jobs = 1;
  start(quotas);
  // The slow job keeps the only worker busy, so the tenant's second job would be QUEUED.
  Job slow;
  ASSERT_TRUE(
      submit(kTokenA, &slow, "", testing::slow_targets(30), "slow", api::demo_office_scene()).ok());
  Job refused;
  const grpc::Status status = submit(kTokenA, &refused);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(status.error_message(), HasSubstr("tenant-max-active-jobs = 1"));
  submit_ok(kTokenB);  // another tenant's count is its own

  luxbound::v1::CancelJobRequest cancel;
  cancel.set_name(slow.name());
  Job cancelled;
  ASSERT_TRUE(stub_->CancelJob(context_with(kTokenA).get(), cancel, &cancelled).ok());
  wait_until_done(kTokenA, slow.name());
  submit_ok(kTokenA);  // room again
}

TEST_F(TenantsTest, StoredBytesQuotaNamesTheLimit) {
  TenantQuotas quotas;
  quotas.max_stored_bytes = 2000;  // one tiny job (about 700 bytes) and its result fit
  start(quotas);
  const Job first = submit_ok(kTokenA);
  ASSERT_EQ(wait_until_done(kTokenA, first.name()).state(), Job::SUCCEEDED);
  Job refused;
  grpc::Status status = submit(kTokenA, &refused);
  for (int i = 0; i < 5 && status.ok(); ++i) status = submit(kTokenA, &refused);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(status.error_message(), HasSubstr("tenant-max-stored-bytes = 2000"));
  submit_ok(kTokenB);
}

TEST_F(TenantsTest, ABudgetAboveAJobCapIsRefusedNamingTheCap) {
  TenantQuotas quotas;
  quotas.max_job_seconds = 20;
  quotas.max_job_elements = 1000;
  start(quotas);
  luxbound::v1::Targets targets = testing::loose_targets();
  targets.mutable_budget()->set_max_seconds(30);
  Job job;
  grpc::Status status = submit(kTokenA, &job, "", targets);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(status.error_message(), HasSubstr("job-max-seconds = 20"));
  EXPECT_THAT(status.error_message(), HasSubstr("targets.budget.max_seconds"));
  targets.mutable_budget()->set_max_seconds(10);
  targets.mutable_budget()->set_max_elements(5000);
  status = submit(kTokenA, &job, "", targets);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(status.error_message(), HasSubstr("job-max-elements = 1000"));
  // Within the caps; the unset element budget gets the cap (below the engine's 200000).
  targets.mutable_budget()->set_max_elements(0);
  ASSERT_TRUE(submit(kTokenA, &job, "", targets).ok());
  const Job done = wait_until_done(kTokenA, job.name());
  EXPECT_EQ(done.state(), Job::SUCCEEDED);
  EXPECT_EQ(done.targets().budget().max_elements(), 1000);
}

}  // namespace
}  // namespace luxbound::service

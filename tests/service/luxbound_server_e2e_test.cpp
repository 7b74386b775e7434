// End-to-end tests of the luxbound-server binary on loopback: many concurrent clients,
// kill -9 in the middle of a job and a restart on the same data directory, graceful SIGTERM.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "server/api/demo_scene.h"
#include "service/client_load.h"
#include "service/grpc_test_client.h"
#include "service/server_process.h"
#include "service/temp_dir.h"
#include "service/test_scenes.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using ::testing::HasSubstr;
using testing::ServerProcess;

constexpr const char* kServer = LUXBOUND_SERVER_PATH;

class LuxboundServerE2e : public ::testing::Test {
 protected:
  void TearDown() override {
    if (HasFailure()) std::cout << "luxbound-server log:\n" << log();
  }

  std::unique_ptr<ServerProcess> start(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"--listen", "127.0.0.1:0", "--data-dir", data_dir()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::unique_ptr<ServerProcess> server = ServerProcess::start(kServer, args, log_path());
    EXPECT_NE(server, nullptr) << "luxbound-server did not start; its log:\n" << log();
    return server;
  }

  std::string data_dir() const { return (dir_.path() / "data").string(); }
  std::string log_path() const { return (dir_.path() / "server.log").string(); }
  std::string log() const {
    std::ifstream in(log_path());
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  testing::TempDir dir_;
};

TEST_F(LuxboundServerE2e, TwentyClientsSubmittingFiveJobsEachAllSucceed) {
  auto server = start({"--workers", "2", "--threads-per-job", "1"});
  ASSERT_NE(server, nullptr);
  const testing::LoadResult load = testing::run_clients(
      server->address(), 20, 5, testing::tiny_scene(), testing::loose_targets());
  EXPECT_THAT(load.failures, ::testing::IsEmpty());
  EXPECT_EQ(load.submitted, 100);
  EXPECT_EQ(load.succeeded, 100);
  std::cout << "100 tiny jobs from 20 clients: " << load.seconds << " s, "
            << load.succeeded / load.seconds << " jobs/s; SubmitJob median "
            << 1e3 * testing::percentile(load.submit_seconds, 0.5) << " ms, p99 "
            << 1e3 * testing::percentile(load.submit_seconds, 0.99) << " ms\n";

  // Every acknowledged job is listed once, SUCCEEDED.
  auto stub = testing::make_stub(server->address());
  grpc::ClientContext context;
  luxbound::v1::ListJobsRequest request;
  request.set_page_size(1000);
  luxbound::v1::ListJobsResponse response;
  ASSERT_TRUE(stub->ListJobs(&context, request, &response).ok());
  EXPECT_EQ(response.jobs_size(), 100);
  for (const Job& job : response.jobs()) EXPECT_EQ(job.state(), Job::SUCCEEDED) << job.name();
}

TEST_F(LuxboundServerE2e, KillMinusNineMidJobThenRestartLosesNoAcknowledgedJob) {
  auto server = start({"--workers", "1"});
  ASSERT_NE(server, nullptr);
  auto stub = testing::make_stub(server->address());
  Job slow;
  ASSERT_TRUE(
      testing::submit(*stub, api::demo_office_scene(), testing::slow_targets(3), &slow).ok());
  std::vector<std::string> acknowledged = {slow.name()};
  for (int i = 0; i < 5; ++i) {  // queued behind the slow one
    Job job;
    ASSERT_TRUE(testing::submit(*stub, testing::tiny_scene(), testing::loose_targets(), &job).ok());
    acknowledged.push_back(job.name());
  }
  // Kill it once the slow job has reported progress: it is in the middle of its solve.
  const auto end = testing::in_seconds(30);
  Job seen;
  do {
    seen = testing::get_job(*stub, slow.name());
  } while (!(seen.state() == Job::RUNNING && seen.has_progress()) &&
           std::chrono::system_clock::now() < end);
  ASSERT_EQ(seen.state(), Job::RUNNING);
  server->signal(SIGKILL);
  EXPECT_EQ(server->wait(), -SIGKILL);

  server = start({"--workers", "1"});
  ASSERT_NE(server, nullptr);
  stub = testing::make_stub(server->address());
  for (const std::string& name : acknowledged) {
    const testing::Watched watched = testing::watch(*stub, name, 60);
    ASSERT_TRUE(watched.status.ok()) << name << ": " << watched.status.error_message();
    EXPECT_EQ(watched.events.back().state(), Job::SUCCEEDED) << name;
  }
  EXPECT_EQ(testing::get_job(*stub, slow.name()).attempts(), 2);
  EXPECT_THAT(log(), HasSubstr(slow.name() + ": its run's lease expired"));
  luxbound::v1::SolveResult result;
  grpc::ClientContext context;
  luxbound::v1::GetResultRequest request;
  request.set_name(slow.name());
  EXPECT_TRUE(stub->GetResult(&context, request, &result).ok());
  EXPECT_GT(result.grids_size(), 0);
}

TEST_F(LuxboundServerE2e, SigtermDrainsRequeuesAndExitsZero) {
  // Flags from a TOML config file, one of them overridden on the command line.
  const std::string config = (dir_.path() / "server.toml").string();
  std::ofstream(config) << "shutdown-grace-seconds = 0.2\nlog-format = \"json\"\n"
                        << "workers = 3\n";
  auto server = start({"--config", config, "--workers", "1"});
  ASSERT_NE(server, nullptr);
  auto stub = testing::make_stub(server->address());
  Job slow;
  ASSERT_TRUE(
      testing::submit(*stub, api::demo_office_scene(), testing::slow_targets(60), &slow).ok());
  ASSERT_EQ(testing::wait_for_state(*stub, slow.name(), Job::RUNNING).state(), Job::RUNNING);

  // A second server on the same data directory, or on the same port, is refused.
  auto second = ServerProcess::start(kServer, {"--listen", "127.0.0.1:0", "--data-dir", data_dir()},
                                     log_path(), 10);
  EXPECT_EQ(second, nullptr);
  const std::string address = server->address();
  second = ServerProcess::start(
      kServer, {"--listen", address, "--data-dir", (dir_.path() / "other").string()}, log_path(),
      10);
  EXPECT_EQ(second, nullptr);

  const auto t0 = std::chrono::steady_clock::now();
  server->signal(SIGTERM);
  EXPECT_EQ(server->wait(30), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20));
  const std::string text = log();
  EXPECT_THAT(text, HasSubstr("\"msg\":\"received SIGTERM\""));
  EXPECT_THAT(text, HasSubstr("\"job\":\"" + slow.name() + "\""));
  EXPECT_THAT(text, HasSubstr("1 worker(s)"));  // the command line beat the file
  EXPECT_THAT(text, HasSubstr("in use by another luxbound-server"));
  EXPECT_THAT(text, HasSubstr("cannot listen on " + address));

  // The stopped job was re-queued, not lost: the next server runs it again.
  server = start();
  ASSERT_NE(server, nullptr);
  stub = testing::make_stub(server->address());
  const Job again = testing::wait_for_state(*stub, slow.name(), Job::RUNNING);
  EXPECT_EQ(again.state(), Job::RUNNING);
  EXPECT_EQ(again.attempts(), 2);
  grpc::ClientContext context;
  luxbound::v1::CancelJobRequest cancel;
  cancel.set_name(slow.name());
  Job cancelled;
  ASSERT_TRUE(stub->CancelJob(&context, cancel, &cancelled).ok());
  server->signal(SIGTERM);
  EXPECT_EQ(server->wait(30), 0);
}

}  // namespace
}  // namespace luxbound::service

// The real luxbound-server when its disk fills while a job runs, simulated without root by
// lowering the server's RLIMIT_FSIZE to 0 with prlimit(2) (every file write then fails with
// EFBIG, as SQLite sees a full disk) and raising it again: health goes NOT_SERVING,
// submissions are refused UNAVAILABLE, watch streams end UNAVAILABLE, the finished job's
// outcome is retried until it can be stored, and everything is SERVING and stored again once
// the writes succeed, with a store that passes its start-up checks afterwards.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <string>
#include <thread>

#include "server/api/demo_scene.h"
#include "server/service/sqlite_job_store.h"
#include "service/fifo_log.h"
#include "service/grpc_test_client.h"
#include "service/server_process.h"
#include "service/temp_dir.h"
#include "service/test_scenes.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using ::testing::HasSubstr;
using testing::ServerProcess;

constexpr int kServing = 1;
constexpr int kNotServing = 2;

bool set_file_size_limit(pid_t pid, rlim_t bytes) {
  rlimit limit{bytes, RLIM_INFINITY};
  return prlimit(pid, RLIMIT_FSIZE, &limit, nullptr) == 0;
}

// Polls `done` every 20 ms for up to `seconds`; true once it holds.
template <typename Predicate>
bool eventually(Predicate done, double seconds = 60) {
  const auto end = testing::in_seconds(seconds);
  while (!done()) {
    if (std::chrono::system_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

TEST(LuxboundServerDiskFull, OutcomesWaitForSpaceAndTheServerSaysSoMeanwhile) {
  testing::TempDir dir;
  testing::FifoLog log((dir.path() / "server.log").string());
  const std::string data_dir = (dir.path() / "data").string();
  auto server = ServerProcess::start(
      LUXBOUND_SERVER_PATH, {"--listen", "127.0.0.1:0", "--data-dir", data_dir, "--workers", "1"},
      log.path());
  ASSERT_NE(server, nullptr) << log.text();
  auto channel = testing::make_channel(server->address());
  auto stub = luxbound::v1::LightingAnalysis::NewStub(channel);
  Job slow;
  ASSERT_TRUE(
      testing::submit(*stub, api::demo_office_scene(), testing::slow_targets(2), &slow).ok());
  ASSERT_EQ(testing::wait_for_state(*stub, slow.name(), Job::RUNNING).state(), Job::RUNNING);

  ASSERT_TRUE(set_file_size_limit(server->pid(), 0));
  // The next progress write fails: the store is unwritable.
  EXPECT_TRUE(eventually([&] { return testing::health_status(channel) == kNotServing; }))
      << log.text();
  EXPECT_EQ(testing::health_status(channel, "luxbound.v1.LightingAnalysis"), kNotServing);
  Job refused;
  const grpc::Status submit =
      testing::submit(*stub, testing::tiny_scene(), testing::loose_targets(), &refused, "r-full");
  EXPECT_EQ(submit.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_THAT(submit.error_message(), HasSubstr("the job store cannot write ("));
  EXPECT_THAT(submit.error_message(), HasSubstr("retry later with the same request_id"));
  const testing::Watched watched = testing::watch(*stub, slow.name(), 60);
  EXPECT_EQ(watched.status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_THAT(watched.status.error_message(), HasSubstr("watch it again later"));
  // The solve ends (its 2 s budget) and its outcome waits, retried; the job stays RUNNING.
  EXPECT_TRUE(eventually([&] {
    return log.text().find("retrying until the store can write") != std::string::npos;
  })) << log.text();
  EXPECT_EQ(testing::get_job(*stub, slow.name()).state(), Job::RUNNING);

  ASSERT_TRUE(set_file_size_limit(server->pid(), RLIM_INFINITY));  // space returns
  EXPECT_TRUE(eventually([&] { return testing::health_status(channel) == kServing; }))
      << log.text();
  EXPECT_EQ(testing::wait_for_state(*stub, slow.name(), Job::SUCCEEDED).state(), Job::SUCCEEDED)
      << log.text();
  EXPECT_THAT(log.text(), HasSubstr("the job store can write again"));
  EXPECT_THAT(log.text(), HasSubstr(slow.name() + ": outcome stored after"));
  Job accepted;
  ASSERT_TRUE(
      testing::submit(*stub, testing::tiny_scene(), testing::loose_targets(), &accepted, "r-full")
          .ok());
  const testing::Watched done = testing::watch(*stub, accepted.name(), 60);
  ASSERT_TRUE(done.status.ok()) << done.status.error_message();
  EXPECT_EQ(done.events.back().state(), Job::SUCCEEDED);

  server->signal(SIGTERM);
  EXPECT_EQ(server->wait(30), 0);
  // The store passes its start-up checks (quick_check included) and holds both jobs.
  absl::StatusOr<std::unique_ptr<SqliteJobStore>> store = SqliteJobStore::open(data_dir);
  ASSERT_TRUE(store.ok()) << store.status();
  absl::StatusOr<JobPage> page = (*store)->list(ListQuery());
  ASSERT_TRUE(page.ok());
  ASSERT_EQ(page->jobs.size(), 2u);
  for (const JobRecord& job : page->jobs) EXPECT_EQ(job.state, Job::SUCCEEDED) << job.id;
}

}  // namespace
}  // namespace luxbound::service

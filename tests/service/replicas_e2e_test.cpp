// End to end: three luxbound-server replicas on loopback over one PostgreSQL (started by the
// test, postgres_test_server.h). Jobs are submitted through every replica; the replica running
// a job is killed with SIGKILL in the middle of it; its lease expires and another replica
// finishes the job. Every acknowledged job ends exactly once, SUCCEEDED, with the result of
// the in-process solve; a cancel and watches through a replica that does not run the job work
// (one synchronous client and 100 callback streams, each seeing progress and the end).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "server/api/demo_scene.h"
#include "service/async_watch.h"
#include "service/client_load.h"
#include "service/grpc_test_client.h"
#include "service/postgres_test_server.h"
#include "service/server_process.h"
#include "service/temp_dir.h"
#include "service/test_scenes.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using testing::ServerProcess;

constexpr const char* kServer = LUXBOUND_SERVER_PATH;
constexpr int kReplicas = 3;
constexpr int kTinyJobs = 50;
constexpr int kRemoteStreams = 100;         // WatchJob streams on the replica not running the job
constexpr const char* kLeaseSeconds = "2";  // heartbeats every 0.5 s
// The demo office to this many elements: a few seconds, long enough to be killed mid-solve.
constexpr int64_t kLongJobElements = 12000;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

luxbound::v1::SolveResult result_of(testing::Stub& stub, const std::string& name) {
  grpc::ClientContext context;
  context.set_deadline(testing::in_seconds(30));
  luxbound::v1::GetResultRequest request;
  request.set_name(name);
  luxbound::v1::SolveResult result;
  const grpc::Status status = stub.GetResult(&context, request, &result);
  EXPECT_TRUE(status.ok()) << name << ": " << status.error_message();
  testing::clear_run_dependent_stats(&result);
  return result;
}

class ReplicasE2e : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    postgres_ = testing::shared_postgres(&why);
    if (postgres_ == nullptr) {
      if (testing::PostgresTestServer::find_bindir().empty()) GTEST_SKIP() << why;
      FAIL() << why;
    }
    store_ = postgres_->uri(postgres_->new_database());
  }
  void TearDown() override {
    if (HasFailure()) {
      for (int r = 0; r < kReplicas; ++r) {
        std::cout << "replica " << r << " log:\n" << read_file(log_path(r));
      }
    }
  }

  std::unique_ptr<ServerProcess> start(int replica) {
    std::vector<std::string> args = {"--store",
                                     store_,
                                     "--listen",
                                     "127.0.0.1:0",
                                     "--workers",
                                     "1",
                                     "--threads-per-job",
                                     "1",
                                     "--lease-seconds",
                                     kLeaseSeconds,
                                     "--replica-id",
                                     absl::StrCat("replica-", replica),
                                     "--shutdown-grace-seconds",
                                     "1",
                                     "--data-dir",
                                     (dir_.path() / "unused").string()};
    std::unique_ptr<ServerProcess> server = ServerProcess::start(kServer, args, log_path(replica));
    EXPECT_NE(server, nullptr) << "replica " << replica << " did not start:\n"
                               << read_file(log_path(replica));
    return server;
  }
  std::string log_path(int replica) const {
    return (dir_.path() / absl::StrCat("replica-", replica, ".log")).string();
  }
  // The replica whose log shows `name` running last (-1: none): log lines start with their
  // time, which sorts as text.
  int runner_of(const std::string& name) const {
    int runner = -1;
    std::string latest;
    for (int r = 0; r < kReplicas; ++r) {
      const std::string log = read_file(log_path(r));
      const size_t at = log.rfind(name + ": running");
      if (at == std::string::npos) continue;
      const size_t newline = log.rfind('\n', at);
      const std::string stamp = log.substr(newline == std::string::npos ? 0 : newline + 1, 24);
      if (stamp > latest) {
        latest = stamp;
        runner = r;
      }
    }
    return runner;
  }

  testing::TempDir dir_;
  testing::PostgresTestServer* postgres_ = nullptr;
  std::string store_;
};

TEST_F(ReplicasE2e, AKilledReplicasJobIsFinishedByAnotherAndEveryJobEndsOnce) {
  std::vector<std::unique_ptr<ServerProcess>> servers(kReplicas);
  std::vector<std::unique_ptr<testing::Stub>> stubs(kReplicas);
  for (int r = 0; r < kReplicas; ++r) {
    servers[r] = start(r);
    ASSERT_NE(servers[r], nullptr);
    stubs[r] = testing::make_stub(servers[r]->address());
  }
  // A long deterministic job (an element budget, no time budget decides): its replica is
  // busy with it (one worker each) while the tiny jobs run on the other two.
  const luxbound::v1::Scene office = api::demo_office_scene();
  const luxbound::v1::Targets office_targets = testing::demo_targets(kLongJobElements);
  Job killed_job;
  ASSERT_TRUE(testing::submit(*stubs[0], office, office_targets, &killed_job, "long").ok());
  ASSERT_EQ(testing::wait_for_state(*stubs[0], killed_job.name(), Job::RUNNING, 30).state(),
            Job::RUNNING);
  int killed = -1;
  for (int i = 0; i < 100 && killed < 0; ++i) {
    killed = runner_of(killed_job.name());
    if (killed < 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GE(killed, 0);

  // Tiny jobs through every replica in turn, each with its own request_id.
  std::map<std::string, std::string> request_of;  // job name -> request_id
  for (int i = 0; i < kTinyJobs; ++i) {
    Job job;
    const std::string request_id = absl::StrCat("tiny-", i);
    const grpc::Status status = testing::submit(*stubs[i % kReplicas], testing::tiny_scene(),
                                                testing::loose_targets(), &job, request_id);
    ASSERT_TRUE(status.ok()) << request_id << ": " << status.error_message();
    request_of[job.name()] = request_id;
  }
  // Its replica is still in the middle of the long job: kill it.
  const int survivor = (killed + 1) % kReplicas, third = (killed + 2) % kReplicas;
  ASSERT_EQ(testing::get_job(*stubs[survivor], killed_job.name()).state(), Job::RUNNING)
      << "the long job ended before the kill: make kLongJobElements larger";
  servers[killed]->signal(SIGKILL);
  EXPECT_EQ(servers[killed]->wait(), -SIGKILL);
  const auto killed_at = std::chrono::steady_clock::now();

  // Watched through a survivor, the long job ends SUCCEEDED, run again by a survivor.
  const testing::Watched watched = testing::watch(*stubs[survivor], killed_job.name(), 120);
  ASSERT_TRUE(watched.status.ok()) << watched.status.error_message();
  const Job finished = watched.events.back();
  EXPECT_EQ(finished.state(), Job::SUCCEEDED);
  EXPECT_EQ(finished.attempts(), 2);
  const double recovered_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  const int second_runner = runner_of(killed_job.name());
  EXPECT_TRUE(second_runner == survivor || second_runner == third) << second_runner;
  EXPECT_EQ(result_of(*stubs[third], killed_job.name()).SerializeAsString(),
            testing::local_result(office, office_targets).SerializeAsString());

  // Every acknowledged tiny job: exactly one job per request_id, SUCCEEDED once, the local
  // result.
  const std::string tiny_expected =
      testing::local_result(testing::tiny_scene(), testing::loose_targets()).SerializeAsString();
  for (const auto& [name, request_id] : request_of) {
    const Job job = testing::wait_for_state(*stubs[third], name, Job::SUCCEEDED, 60);
    ASSERT_EQ(job.state(), Job::SUCCEEDED) << name;
    EXPECT_EQ(result_of(*stubs[survivor], name).SerializeAsString(), tiny_expected) << name;
  }
  grpc::ClientContext list_context;
  luxbound::v1::ListJobsRequest list;
  list.set_page_size(1000);
  luxbound::v1::ListJobsResponse listed;
  ASSERT_TRUE(stubs[survivor]->ListJobs(&list_context, list, &listed).ok());
  EXPECT_EQ(listed.jobs_size(), kTinyJobs + 1);  // none twice, none lost
  int runs = 0;
  for (const Job& job : listed.jobs()) {
    EXPECT_EQ(job.state(), Job::SUCCEEDED) << job.name();
    runs += job.attempts();
  }
  // The long job ran twice (killed once); a tiny job caught by the kill runs twice too.
  EXPECT_LE(runs, kTinyJobs + 1 + 2);

  // Cancel and watch through the surviving replica that does not run the job.
  Job slow;
  ASSERT_TRUE(
      testing::submit(*stubs[survivor], office, testing::slow_targets(60), &slow, "to-cancel")
          .ok());
  const Job running = testing::wait_for_state(*stubs[survivor], slow.name(), Job::RUNNING, 30);
  ASSERT_EQ(running.state(), Job::RUNNING);
  int runner = -1;
  for (int i = 0; i < 100 && runner < 0; ++i) {
    runner = runner_of(slow.name());
    if (runner < 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(runner == survivor || runner == third) << runner;
  const int other = runner == survivor ? third : survivor;
  std::vector<Job> remote_events;
  std::thread watcher(
      [&] { remote_events = testing::watch(*stubs[other], slow.name(), 60).events; });
  // And many more streams on the callback API, all fed by the other replica's store reads.
  std::vector<std::unique_ptr<testing::AsyncWatch>> remote_streams;
  for (int i = 0; i < kRemoteStreams; ++i) {
    remote_streams.push_back(std::make_unique<testing::AsyncWatch>(*stubs[other], slow.name()));
  }
  // Progress stored by the runner's heartbeats reaches the other replica's GetJob.
  Job remote = testing::get_job(*stubs[other], slow.name());
  for (int i = 0; i < 100 && !remote.has_progress(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    remote = testing::get_job(*stubs[other], slow.name());
  }
  EXPECT_TRUE(remote.has_progress());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // a few heartbeats to watch
  grpc::ClientContext cancel_context;
  luxbound::v1::CancelJobRequest cancel;
  cancel.set_name(slow.name());
  Job after_cancel;
  const auto cancelled_at = std::chrono::steady_clock::now();
  ASSERT_TRUE(stubs[other]->CancelJob(&cancel_context, cancel, &after_cancel).ok());
  const Job cancelled = testing::wait_for_state(*stubs[other], slow.name(), Job::CANCELLED, 20);
  const double cancel_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - cancelled_at).count();
  EXPECT_EQ(cancelled.state(), Job::CANCELLED);
  EXPECT_LT(cancel_seconds, 5.0);
  watcher.join();
  ASSERT_FALSE(remote_events.empty());
  EXPECT_EQ(remote_events.back().state(), Job::CANCELLED);
  std::set<int> rounds;
  for (const Job& event : remote_events) {
    if (event.has_progress()) rounds.insert(event.progress().round());
  }
  EXPECT_GE(rounds.size(), 2u) << "the watch through the other replica saw no progress events";
  for (auto& stream : remote_streams) {
    ASSERT_TRUE(stream->wait_done(30));
    EXPECT_TRUE(stream->status().ok()) << stream->status().error_message();
    const std::vector<Job> events = stream->events();
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().state(), Job::CANCELLED);
    std::set<int> stream_rounds;
    for (const Job& event : events) {
      if (event.has_progress()) stream_rounds.insert(event.progress().round());
    }
    EXPECT_GE(stream_rounds.size(), 2u) << "a callback stream saw no progress from the store";
  }
  std::cout << "the killed replica's job SUCCEEDED " << recovered_seconds
            << " s after the kill (lease " << kLeaseSeconds
            << " s); cancel through the other replica took " << cancel_seconds
            << " s; its watch saw " << remote_events.size() << " events, " << rounds.size()
            << " progress rounds\n";
}

// Not run by ctest (DISABLED_): the throughput table of server/service/README.md. For 1, 2 and
// 3 replicas, each on a fresh database: 12 clients in all, spread evenly over the replicas,
// each submitting 10 tiny jobs through its replica and watching them to their end.
TEST_F(ReplicasE2e, DISABLED_ThroughputWithOneTwoAndThreeReplicas) {
  constexpr int kClients = 12, kJobsPerClient = 10;
  for (int n = 1; n <= kReplicas; ++n) {
    store_ = postgres_->uri(postgres_->new_database());
    std::vector<std::unique_ptr<ServerProcess>> servers;
    for (int r = 0; r < n; ++r) {
      servers.push_back(start(r));
      ASSERT_NE(servers.back(), nullptr);
    }
    std::vector<testing::LoadResult> loads(n);
    std::vector<std::thread> threads;
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < n; ++r) {
      threads.emplace_back([&, r] {
        loads[r] = testing::run_clients(servers[r]->address(), kClients / n, kJobsPerClient,
                                        testing::tiny_scene(), testing::loose_targets());
      });
    }
    for (std::thread& t : threads) t.join();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int succeeded = 0;
    std::vector<double> submits;
    for (const testing::LoadResult& load : loads) {
      EXPECT_TRUE(load.failures.empty());
      succeeded += load.succeeded;
      submits.insert(submits.end(), load.submit_seconds.begin(), load.submit_seconds.end());
    }
    EXPECT_EQ(succeeded, kClients * kJobsPerClient);
    std::printf(
        "replicas %d: %d tiny jobs in %.2f s = %.0f jobs/s; SubmitJob median %.1f ms, p99 %.1f "
        "ms\n",
        n, succeeded, seconds, succeeded / seconds, 1e3 * testing::percentile(submits, 0.5),
        1e3 * testing::percentile(submits, 0.99));
  }
}

}  // namespace
}  // namespace luxbound::service

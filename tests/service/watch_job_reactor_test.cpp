// WatchJob on the callback API, in-process: the service on its own gRPC server over a SQLite
// store with no workers, so that a job stays QUEUED until the test changes it, through the
// broadcast (as a local run does) or through the store alone (as a run on another replica
// does). The streams are the client's callback streams (async_watch.h).
#include "server/service/watch_job_reactor.h"

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "server/service/job_id.h"
#include "server/service/job_proto.h"
#include "server/service/lighting_analysis_service.h"
#include "server/service/logging.h"
#include "server/service/sqlite_job_store.h"
#include "service/async_watch.h"
#include "service/grpc_test_client.h"
#include "service/temp_dir.h"
#include "service/test_scenes.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using testing::AsyncWatch;

constexpr absl::Duration kRemoteRefresh = absl::Milliseconds(100);

class WatchJobReactorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { configure_logging("warn", LogFormat::kText).IgnoreError(); }

  void SetUp() override {
    absl::StatusOr<std::unique_ptr<SqliteJobStore>> store =
        SqliteJobStore::open(dir_.path() / "data");
    ASSERT_TRUE(store.ok()) << store.status();
    store_ = *std::move(store);
    service_ = std::make_unique<LightingAnalysisService>(
        ServiceContext{store_.get(), &events_, &running_, nullptr, TenantQuotas{}, nullptr,
                       kDefaultMaxMessageBytes, kRemoteRefresh},
        [] {});
    grpc::ServerBuilder builder;
    int port = 0;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.RegisterService(service_.get());
    server_ = builder.BuildAndStart();
    ASSERT_NE(server_, nullptr);
    stub_ = testing::make_stub("127.0.0.1:" + std::to_string(port));
  }

  void TearDown() override { shutdown(); }

  // As LuxboundServer::shutdown does: the broadcast closes, then gRPC stops with a grace.
  void shutdown() {
    if (server_ == nullptr) return;
    events_.close();
    server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
    server_->Wait();
    server_.reset();
  }

  Job queued_job() {
    Job job;
    const grpc::Status status =
        testing::submit(*stub_, testing::tiny_scene(), testing::loose_targets(), &job);
    EXPECT_TRUE(status.ok()) << status.error_message();
    EXPECT_EQ(job.state(), Job::QUEUED);
    return job;
  }

  std::string id_of(const Job& job) { return *job_id_from_name(job.name()); }

  // A job claimed by "this server" as a worker would: RUNNING in the store and in running_,
  // so the streams follow its broadcast (and re-read the store only every 5 s).
  struct LocalRun {
    Job job;
    std::string id;
    RunLease lease;
  };
  LocalRun run_here() {
    LocalRun run{queued_job(), "", {}};
    run.id = id_of(run.job);
    absl::StatusOr<std::optional<ClaimedJob>> claimed =
        store_->claim_next(absl::Now(), "this-replica", absl::Now() + absl::Minutes(5));
    EXPECT_TRUE(claimed.ok() && claimed->has_value()) << claimed.status();
    if (claimed.ok() && claimed->has_value()) run.lease = (*claimed)->lease();
    running_.add(run.id, run.lease);
    return run;
  }
  // Stores the run's end CANCELLED and broadcasts it, as a worker would.
  void end_here(const LocalRun& run) {
    JobOutcome outcome;
    outcome.state = Job::CANCELLED;
    outcome.end_time = absl::Now();
    ASSERT_TRUE(store_->finish(run.id, run.lease, outcome).ok());
    running_.remove(run.id);
    absl::StatusOr<JobRecord> record = store_->get(run.id);
    ASSERT_TRUE(record.ok()) << record.status();
    events_.publish(run.id, to_job(*record));
  }

  grpc::Status cancel(const std::string& name) {
    grpc::ClientContext context;
    context.set_deadline(testing::in_seconds(10));
    luxbound::v1::CancelJobRequest request;
    request.set_name(name);
    Job job;
    return stub_->CancelJob(&context, request, &job);
  }

  // Waits up to `seconds` for the server's count of open streams to become `count`.
  bool open_streams_become(size_t count, double seconds) {
    const absl::Time end = absl::Now() + absl::Seconds(seconds);
    while (service_->open_watch_streams() != count && absl::Now() < end) {
      absl::SleepFor(absl::Milliseconds(20));
    }
    return service_->open_watch_streams() == count;
  }

  testing::TempDir dir_;
  std::unique_ptr<SqliteJobStore> store_;
  JobEvents events_;
  RunningJobs running_;
  std::unique_ptr<LightingAnalysisService> service_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<testing::Stub> stub_;
};

TEST_F(WatchJobReactorTest, SendsTheSnapshotThenEachBroadcastThenTheFinalState) {
  const LocalRun run = run_here();
  AsyncWatch watch(*stub_, run.job.name());
  ASSERT_TRUE(watch.wait_for_events(1, 10));
  EXPECT_EQ(watch.events()[0].state(), Job::RUNNING);

  // As a runner would: progress twice, then the same state again (not sent twice).
  Job running = watch.events()[0];
  for (int round = 1; round <= 2; ++round) {
    running.mutable_progress()->set_round(round);
    events_.publish(run.id, running);
    ASSERT_TRUE(watch.wait_for_events(1 + round, 10)) << "round " << round;
  }
  events_.publish(run.id, running);
  end_here(run);
  ASSERT_TRUE(watch.wait_done(10));
  EXPECT_TRUE(watch.status().ok()) << watch.status().error_message();
  const std::vector<Job> events = watch.events();
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[1].progress().round(), 1);
  EXPECT_EQ(events[2].progress().round(), 2);
  EXPECT_EQ(events[3].state(), Job::CANCELLED);
  EXPECT_TRUE(open_streams_become(0, 2));
}

TEST_F(WatchJobReactorTest, AFinishedJobGetsItsSnapshotAndEndsAtOnce) {
  const Job job = queued_job();
  ASSERT_TRUE(cancel(job.name()).ok());
  AsyncWatch watch(*stub_, job.name());
  ASSERT_TRUE(watch.wait_done(10));
  EXPECT_TRUE(watch.status().ok()) << watch.status().error_message();
  ASSERT_EQ(watch.events().size(), 1u);
  EXPECT_EQ(watch.events()[0].state(), Job::CANCELLED);
}

TEST_F(WatchJobReactorTest, BadNamesAndUnknownJobsEndWithTheirErrors) {
  AsyncWatch malformed(*stub_, "jobs/not-hex");
  AsyncWatch unknown(*stub_, "jobs/0123456789abcdef");
  ASSERT_TRUE(malformed.wait_done(10));
  ASSERT_TRUE(unknown.wait_done(10));
  EXPECT_EQ(malformed.status().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(unknown.status().error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_TRUE(malformed.events().empty());
  EXPECT_TRUE(unknown.events().empty());
}

// No broadcast at all: the job runs "on another replica" (claimed under a lease this server
// does not hold, renewed with progress, finished), and the streams see it through the store.
TEST_F(WatchJobReactorTest, FollowsARunOnAnotherReplicaThroughTheStore) {
  const Job job = queued_job();
  const std::string id = id_of(job);
  absl::StatusOr<std::optional<ClaimedJob>> claimed =
      store_->claim_next(absl::Now(), "other-replica", absl::Now() + absl::Minutes(5));
  ASSERT_TRUE(claimed.ok() && claimed->has_value()) << claimed.status();
  ASSERT_EQ((*claimed)->job.id, id);
  const RunLease lease = (*claimed)->lease();

  std::vector<std::unique_ptr<AsyncWatch>> watches;
  for (int i = 0; i < 20; ++i) watches.push_back(std::make_unique<AsyncWatch>(*stub_, job.name()));
  for (auto& watch : watches) {
    ASSERT_TRUE(watch->wait_for_events(1, 10));
    EXPECT_EQ(watch->events()[0].state(), Job::RUNNING);
  }
  luxbound::v1::JobProgress progress;
  progress.set_round(7);
  ASSERT_TRUE(store_->renew_lease(id, lease, absl::Now() + absl::Minutes(5), progress).ok());
  for (auto& watch : watches) {
    // kRemoteRefresh is 0.1 s; the poller's tick 0.2 s.
    ASSERT_TRUE(watch->wait_for_events(2, 5)) << "the stored progress did not reach a watcher";
    EXPECT_EQ(watch->events()[1].progress().round(), 7);
  }
  JobOutcome outcome;
  outcome.state = Job::CANCELLED;
  outcome.end_time = absl::Now();
  ASSERT_TRUE(store_->finish(id, lease, outcome).ok());
  for (auto& watch : watches) {
    ASSERT_TRUE(watch->wait_done(5));
    EXPECT_TRUE(watch->status().ok()) << watch->status().error_message();
    EXPECT_EQ(watch->events().back().state(), Job::CANCELLED);
    EXPECT_EQ(watch->events().size(), 3u);
  }
}

TEST_F(WatchJobReactorTest, HundredsOfStreamsAddNoServerThreadEach) {
  constexpr int kStreams = 300;
  const Job job = queued_job();
  const int threads_before = testing::thread_count();
  std::vector<std::unique_ptr<AsyncWatch>> watches;
  for (int i = 0; i < kStreams; ++i) {
    watches.push_back(std::make_unique<AsyncWatch>(*stub_, job.name()));
  }
  for (auto& watch : watches) ASSERT_TRUE(watch->wait_for_events(1, 30));
  EXPECT_TRUE(open_streams_become(kStreams, 2));
  // Client and server share this process: both together, with 300 streams open, stay well
  // under one thread per stream (the synchronous WatchJob held kStreams server threads).
  const int threads_held = testing::thread_count();
  EXPECT_LT(threads_held - threads_before, kStreams / 10)
      << threads_before << " threads before, " << threads_held << " with the streams open";
  ASSERT_TRUE(cancel(job.name()).ok());
  for (auto& watch : watches) {
    ASSERT_TRUE(watch->wait_done(10));
    EXPECT_TRUE(watch->status().ok()) << watch->status().error_message();
    EXPECT_EQ(watch->events().back().state(), Job::CANCELLED);
  }
  EXPECT_TRUE(open_streams_become(0, 2));
}

TEST_F(WatchJobReactorTest, AClientCancellingEndsOnlyItsOwnStream) {
  const LocalRun run = run_here();
  std::vector<std::unique_ptr<AsyncWatch>> watches;
  for (int i = 0; i < 10; ++i) {
    watches.push_back(std::make_unique<AsyncWatch>(*stub_, run.job.name()));
  }
  for (auto& watch : watches) ASSERT_TRUE(watch->wait_for_events(1, 10));
  for (int i = 0; i < 5; ++i) watches[i]->cancel();
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(watches[i]->wait_done(10));
    EXPECT_EQ(watches[i]->status().error_code(), grpc::StatusCode::CANCELLED);
  }
  EXPECT_TRUE(open_streams_become(5, 2)) << service_->open_watch_streams() << " open";
  // The others go on: a change reaches them, then the final state ends them.
  Job running = watches[9]->events()[0];
  running.mutable_progress()->set_round(1);
  events_.publish(run.id, running);
  for (int i = 5; i < 10; ++i) ASSERT_TRUE(watches[i]->wait_for_events(2, 10));
  end_here(run);
  for (int i = 5; i < 10; ++i) {
    ASSERT_TRUE(watches[i]->wait_done(10));
    EXPECT_TRUE(watches[i]->status().ok()) << watches[i]->status().error_message();
    ASSERT_EQ(watches[i]->events().size(), 3u);
    EXPECT_EQ(watches[i]->events()[1].progress().round(), 1);
    EXPECT_EQ(watches[i]->events()[2].state(), Job::CANCELLED);
  }
  EXPECT_TRUE(open_streams_become(0, 2));
}

TEST_F(WatchJobReactorTest, ADeadlineEndsTheStream) {
  const Job job = queued_job();
  AsyncWatch watch(*stub_, job.name(), 0.5);
  ASSERT_TRUE(watch.wait_done(10));
  EXPECT_EQ(watch.status().error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_EQ(watch.events().size(), 1u);  // the snapshot came first
  EXPECT_TRUE(open_streams_become(0, 2));
}

TEST_F(WatchJobReactorTest, ShutdownEndsOpenStreamsWithUnavailableBeforeTheGrace) {
  const Job job = queued_job();
  std::vector<std::unique_ptr<AsyncWatch>> watches;
  for (int i = 0; i < 50; ++i) watches.push_back(std::make_unique<AsyncWatch>(*stub_, job.name()));
  for (auto& watch : watches) ASSERT_TRUE(watch->wait_for_events(1, 10));
  const absl::Time before = absl::Now();
  shutdown();
  // Ended by the closed broadcast (UNAVAILABLE), not cancelled by gRPC after its 2 s grace.
  EXPECT_LT(absl::Now() - before, absl::Seconds(1.5));
  for (auto& watch : watches) {
    ASSERT_TRUE(watch->wait_done(5));
    EXPECT_EQ(watch->status().error_code(), grpc::StatusCode::UNAVAILABLE)
        << watch->status().error_message();
    EXPECT_NE(watch->status().error_message().find("shutting down"), std::string::npos);
  }
  EXPECT_TRUE(open_streams_become(0, 2));
}

}  // namespace
}  // namespace luxbound::service

// What only the PostgreSQL store does: several stores (replicas) on one database claiming at
// once, the schema version table, its value size limit and a lost connection. The behaviour
// it shares with the SQLite store is in job_store_test.cpp.
#include "server/service/postgres_job_store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <mutex>
#include <pqxx/pqxx>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "service/job_store_backends.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using ::testing::HasSubstr;

const absl::Time kT0 = absl::FromUnixSeconds(1700000000);

NewJob new_job(const std::string& scene) {
  NewJob job;
  job.fingerprint = "fp-" + scene;
  job.scene_name = "scene " + scene;
  job.input = {scene, "targets of " + scene};
  job.create_time = kT0;
  return job;
}

class PostgresJobStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    backend_ = testing::make_postgres_backend(&why);
    if (backend_ == nullptr) {
      if (testing::store_backend_missing("postgresql")) GTEST_SKIP() << why;
      FAIL() << why;
    }
  }

  std::unique_ptr<PostgresJobStore> open_store() {
    absl::StatusOr<std::unique_ptr<PostgresJobStore>> store =
        PostgresJobStore::open(backend_->url());
    EXPECT_TRUE(store.ok()) << store.status();
    return store.ok() ? *std::move(store) : nullptr;
  }

  std::unique_ptr<testing::PostgresBackend> backend_;
};

// Three replicas' stores (three connections) claim from one queue at once: every job is
// claimed exactly once.
TEST_F(PostgresJobStoreTest, ReplicasOnOneDatabaseNeverClaimTheSameJob) {
  constexpr int kReplicas = 3, kJobs = 90;
  std::vector<std::unique_ptr<PostgresJobStore>> stores;
  for (int i = 0; i < kReplicas; ++i) stores.push_back(open_store());
  std::set<std::string> created;
  for (int i = 0; i < kJobs; ++i) {
    absl::StatusOr<CreatedJob> job = stores[i % kReplicas]->create(new_job(absl::StrCat(i)));
    ASSERT_TRUE(job.ok()) << job.status();
    created.insert(job->job.id);
  }
  std::mutex mu;
  std::vector<std::string> claimed;
  std::vector<int> per_replica(kReplicas, 0);
  std::vector<std::thread> threads;
  for (int r = 0; r < kReplicas; ++r) {
    threads.emplace_back([&, r] {
      for (;;) {
        absl::StatusOr<std::optional<ClaimedJob>> c = testing::claim(*stores[r], kT0);
        ASSERT_TRUE(c.ok()) << c.status();
        if (!c->has_value()) return;
        std::lock_guard lock(mu);
        claimed.push_back((*c)->job.id);
        ++per_replica[r];
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(claimed.size(), created.size());
  EXPECT_EQ(std::set<std::string>(claimed.begin(), claimed.end()), created);
  for (int r = 0; r < kReplicas; ++r) EXPECT_GT(per_replica[r], 0) << "replica " << r;
}

// Every replica sweeps expired leases; sweeping at once, they re-queue each job once.
TEST_F(PostgresJobStoreTest, ReplicasSweepingAtOnceRequeueEachExpiredJobOnce) {
  constexpr int kReplicas = 3, kJobs = 30;
  std::vector<std::unique_ptr<PostgresJobStore>> stores;
  for (int i = 0; i < kReplicas; ++i) stores.push_back(open_store());
  for (int i = 0; i < kJobs; ++i) {
    ASSERT_TRUE(stores[0]->create(new_job(absl::StrCat(i))).ok());
    ASSERT_TRUE(stores[0]->claim_next(kT0, "dead", kT0 + absl::Seconds(1)).ok());
  }
  std::vector<Recovery> swept(kReplicas);
  std::vector<std::thread> threads;
  for (int r = 0; r < kReplicas; ++r) {
    threads.emplace_back([&, r] {
      absl::StatusOr<Recovery> recovery = stores[r]->requeue_expired(kT0 + absl::Seconds(2), 3);
      ASSERT_TRUE(recovery.ok()) << recovery.status();
      swept[r] = *recovery;
    });
  }
  for (std::thread& t : threads) t.join();
  std::multiset<std::string> requeued;
  for (const Recovery& r : swept) requeued.insert(r.requeued.begin(), r.requeued.end());
  EXPECT_EQ(requeued.size(), size_t{kJobs});
  EXPECT_EQ(std::set<std::string>(requeued.begin(), requeued.end()).size(), size_t{kJobs});
  ListQuery queued;
  queued.states = {Job::QUEUED};
  queued.limit = 100;
  absl::StatusOr<JobPage> page = stores[1]->list(queued);
  ASSERT_TRUE(page.ok());
  ASSERT_EQ(page->jobs.size(), size_t{kJobs});
  for (const JobRecord& job : page->jobs) EXPECT_EQ(job.crash_requeues, 1) << job.id;
}

TEST_F(PostgresJobStoreTest, TheSchemaVersionIsRecordedAndANewerOneRefused) {
  ASSERT_NE(open_store(), nullptr);
  ASSERT_NE(open_store(), nullptr);  // a second open migrates nothing
  pqxx::connection c(backend_->url());
  {
    pqxx::work w(c);
    EXPECT_EQ(w.exec1("SELECT COUNT(*) FROM luxbound_schema")[0].as<int>(), 1);
    EXPECT_EQ(w.exec1("SELECT version FROM luxbound_schema")[0].as<int>(), 2);
    w.exec("UPDATE luxbound_schema SET version = 99");
    w.commit();
  }
  absl::StatusOr<std::unique_ptr<PostgresJobStore>> store = PostgresJobStore::open(backend_->url());
  ASSERT_FALSE(store.ok());
  EXPECT_EQ(store.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(store.status().message(), HasSubstr("schema version 99 is newer"));
}

// A version 1 database (before leases) gains the lease columns; a job it left RUNNING has no
// lease, so any replica re-queues it at once.
TEST_F(PostgresJobStoreTest, AVersion1DatabaseGainsLeases) {
  std::string id;
  {
    auto store = open_store();
    id = store->create(new_job("a"))->job.id;
    ASSERT_TRUE(testing::claim(*store, kT0).ok());
  }
  {
    pqxx::connection c(backend_->url());
    pqxx::work w(c);
    w.exec("ALTER TABLE luxbound_jobs DROP COLUMN lease_replica, DROP COLUMN lease_expiry_us");
    w.exec("UPDATE luxbound_schema SET version = 1");
    w.commit();
  }
  auto store = open_store();
  absl::StatusOr<JobRecord> job = store->get(id);
  ASSERT_TRUE(job.ok()) << job.status();
  EXPECT_EQ(job->state, Job::RUNNING);
  EXPECT_FALSE(job->lease_expiry.has_value());
  absl::StatusOr<Recovery> recovery = store->requeue_expired(kT0, 3);
  ASSERT_TRUE(recovery.ok()) << recovery.status();
  EXPECT_THAT(recovery->requeued, ::testing::ElementsAre(id));
  pqxx::connection c(backend_->url());
  pqxx::work w(c);
  EXPECT_EQ(w.exec1("SELECT version FROM luxbound_schema")[0].as<int>(), 2);
}

TEST_F(PostgresJobStoreTest, ValuesAboveTheLimitAreRefusedOrFailTheJob) {
  auto store = open_store();
  store->set_max_value_bytes_for_testing(1000);
  NewJob big = new_job("x");
  big.input.scene.assign(1001, 's');
  absl::Status refused = store->create(big).status();
  EXPECT_EQ(refused.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(refused.message(),
              HasSubstr("the scene is 1001 bytes; the PostgreSQL job store keeps at most 1000"));
  big.input.scene.resize(1000);  // at the limit: stored
  const std::string id = store->create(big)->job.id;
  ASSERT_TRUE(testing::claim(*store, kT0).ok());
  JobOutcome outcome;
  outcome.result.assign(1001, 'r');
  outcome.end_time = kT0;
  ASSERT_TRUE(testing::finish_run(*store, id, outcome).ok());
  absl::StatusOr<JobRecord> job = store->get(id);
  ASSERT_TRUE(job.ok());
  EXPECT_EQ(job->state, Job::FAILED);  // not left RUNNING for ever
  EXPECT_EQ(job->error.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(job->error.message(), HasSubstr("the result is 1001 bytes"));
  EXPECT_EQ(store->get_input(id)->scene.size(), 1000u);
}

TEST_F(PostgresJobStoreTest, AnUnreachableServerIsUnavailable) {
  absl::StatusOr<std::unique_ptr<PostgresJobStore>> store =
      PostgresJobStore::open("host=/nonexistent-luxbound-dir dbname=x connect_timeout=2");
  ASSERT_FALSE(store.ok());
  EXPECT_EQ(store.status().code(), absl::StatusCode::kUnavailable) << store.status();
}

// The server ends the store's session (a restart or failover would): that call is
// UNAVAILABLE, the next one reconnects.
TEST_F(PostgresJobStoreTest, ALostConnectionIsUnavailableOnceThenReopened) {
  auto store = open_store();
  const std::string id = store->create(new_job("a"))->job.id;
  {
    pqxx::connection admin(backend_->url());
    pqxx::work w(admin);
    w.exec(
        "SELECT pg_terminate_backend(pid) FROM pg_stat_activity "
        "WHERE datname = current_database() AND pid <> pg_backend_pid()");
    w.commit();
  }
  absl::StatusOr<JobRecord> lost = store->get(id);
  ASSERT_FALSE(lost.ok());
  EXPECT_EQ(lost.status().code(), absl::StatusCode::kUnavailable) << lost.status();
  absl::StatusOr<JobRecord> again = store->get(id);
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(again->state, Job::QUEUED);
}

}  // namespace
}  // namespace luxbound::service

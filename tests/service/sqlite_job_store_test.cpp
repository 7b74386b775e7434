// What only the SQLite store does: the one-server lock on a data directory, and the
// migrations of its earlier schema versions. The behaviour it shares with the PostgreSQL
// store is in job_store_test.cpp.
#include "server/service/sqlite_job_store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "server/service/sqlite_database.h"
#include "service/job_store_backends.h"
#include "service/temp_dir.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const absl::Time kT0 = absl::FromUnixSeconds(1700000000);

NewJob new_job(const std::string& scene, const std::string& request_id = "") {
  NewJob job;
  job.request_id = request_id;
  job.fingerprint = "fp-" + scene;
  job.scene_name = "scene " + scene;
  job.targets_summary.set_max_relative_width(0.1);
  job.input = {scene, "targets of " + scene};
  job.create_time = kT0;
  return job;
}

NewJob tenant_job(const std::string& tenant, const std::string& scene,
                  const std::string& request_id = "") {
  NewJob job = new_job(scene, request_id);
  job.tenant = tenant;
  return job;
}

std::unique_ptr<SqliteJobStore> open_store(const testing::TempDir& dir) {
  absl::StatusOr<std::unique_ptr<SqliteJobStore>> store = SqliteJobStore::open(dir.path());
  EXPECT_TRUE(store.ok()) << store.status();
  return store.ok() ? *std::move(store) : nullptr;
}

std::string create(JobStore& store, const std::string& scene) {
  absl::StatusOr<CreatedJob> created = store.create(new_job(scene));
  EXPECT_TRUE(created.ok()) << created.status();
  return created.ok() ? created->job.id : "";
}

std::vector<std::string> ids(const JobPage& page) {
  std::vector<std::string> out;
  for (const JobRecord& r : page.jobs) out.push_back(r.id);
  return out;
}

TEST(SqliteJobStore, ASecondStoreOnTheSameDirectoryIsRefused) {
  testing::TempDir dir;
  auto first = open_store(dir);
  absl::StatusOr<std::unique_ptr<SqliteJobStore>> second = SqliteJobStore::open(dir.path());
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(second.status().message(), HasSubstr("in use by another luxbound-server"));
}

// The file's exclusive lock proves that whoever held the leases in it is gone: after a
// reopening they are expired at once, without waiting for their expiry.
TEST(SqliteJobStore, ReopeningExpiresTheLeasesOfTheServerBefore) {
  testing::TempDir dir;
  std::string id;
  {
    auto store = open_store(dir);
    id = create(*store, "a");
    ASSERT_TRUE(store->claim_next(kT0, "dead", kT0 + absl::Hours(1)).ok());
    EXPECT_TRUE(store->requeue_expired(kT0, 3)->requeued.empty());  // still leased
  }
  auto store = open_store(dir);
  absl::StatusOr<Recovery> recovery = store->requeue_expired(kT0, 3);
  ASSERT_TRUE(recovery.ok()) << recovery.status();
  EXPECT_THAT(recovery->requeued, ElementsAre(id));
}

// A version 1 database (before job_data.solution) keeps working: the column is added, and
// the jobs that finished before have no solution.
TEST(SqliteJobStore, AVersion1DatabaseGainsTheSolutionColumn) {
  testing::TempDir dir;
  std::string old_job, new_job_id;
  {
    auto store = open_store(dir);
    old_job = create(*store, "a");
    new_job_id = create(*store, "b");
    ASSERT_TRUE(testing::claim(*store, kT0).ok());
    JobOutcome outcome;
    outcome.result = "result a";
    outcome.solution = "solution a";
    outcome.end_time = kT0;
    ASSERT_TRUE(testing::finish_run(*store, old_job, outcome).ok());
    absl::StatusOr<std::string> solution = store->get_solution(old_job);
    ASSERT_TRUE(solution.ok()) << solution.status();
    EXPECT_EQ(*solution, "solution a");
  }
  {
    absl::StatusOr<SqliteDatabase> db =
        SqliteDatabase::open((dir.path() / "jobs.sqlite3").string());
    ASSERT_TRUE(db.ok()) << db.status();
    ASSERT_TRUE(db->exec("ALTER TABLE job_data DROP COLUMN solution").ok());
    ASSERT_TRUE(db->exec("PRAGMA user_version = 1").ok());
  }
  auto store = open_store(dir);
  absl::StatusOr<std::string> result = store->get_result(old_job);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(*result, "result a");
  EXPECT_EQ(store->get_solution(old_job).status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(store->get_solution(new_job_id).status().code(),
            absl::StatusCode::kFailedPrecondition);  // still QUEUED
  ASSERT_TRUE(testing::claim(*store, kT0).ok());
  JobOutcome outcome;
  outcome.solution = "solution b";
  outcome.end_time = kT0;
  ASSERT_TRUE(testing::finish_run(*store, new_job_id, outcome).ok());
  absl::StatusOr<std::string> solution = store->get_solution(new_job_id);
  ASSERT_TRUE(solution.ok()) << solution.status();
  EXPECT_EQ(*solution, "solution b");
}

// A version 2 database (before tenants, request_id unique across everyone) is rebuilt at
// start-up: its jobs keep everything and belong to the single tenant "", request_ids are
// then per tenant, and the stored bytes are counted from job_data.
TEST(SqliteJobStore, AVersion2DatabaseIsMigratedToTenants) {
  testing::TempDir dir;
  {
    absl::StatusOr<SqliteDatabase> db =
        SqliteDatabase::open((dir.path() / "jobs.sqlite3").string());
    ASSERT_TRUE(db.ok()) << db.status();
    // The version 2 schema, as released.
    ASSERT_TRUE(db->exec(R"sql(
PRAGMA auto_vacuum = INCREMENTAL;
CREATE TABLE jobs (
  seq INTEGER PRIMARY KEY AUTOINCREMENT,
  id TEXT NOT NULL UNIQUE,
  state TEXT NOT NULL CHECK (state IN ('QUEUED', 'RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  request_id TEXT UNIQUE,
  fingerprint TEXT NOT NULL,
  scene_name TEXT NOT NULL,
  targets_summary BLOB NOT NULL,
  progress BLOB,
  error_code INTEGER NOT NULL DEFAULT 0,
  error_message TEXT NOT NULL DEFAULT '',
  create_us INTEGER NOT NULL,
  start_us INTEGER,
  end_us INTEGER,
  attempts INTEGER NOT NULL DEFAULT 0,
  crash_requeues INTEGER NOT NULL DEFAULT 0,
  cancel_requested INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX jobs_by_state ON jobs (state, seq);
CREATE INDEX jobs_by_end ON jobs (end_us) WHERE end_us IS NOT NULL;
CREATE TABLE job_data (
  seq INTEGER PRIMARY KEY REFERENCES jobs (seq) ON DELETE CASCADE,
  scene BLOB NOT NULL,
  targets BLOB NOT NULL,
  result BLOB,
  solution BLOB
);
INSERT INTO jobs (seq, id, state, request_id, fingerprint, scene_name, targets_summary,
                  create_us, end_us, attempts)
  VALUES (7, '00000000000000aa', 'SUCCEEDED', 'r1', 'fp-a', 'old scene', x'', 1, 2, 1);
INSERT INTO job_data (seq, scene, targets, result, solution)
  VALUES (7, 'sceneAAAAA', 'tgt', 'result-bytes', 'solution');
INSERT INTO jobs (seq, id, state, fingerprint, scene_name, targets_summary, create_us)
  VALUES (8, '00000000000000bb', 'QUEUED', 'fp-b', 'queued scene', x'', 3);
INSERT INTO job_data (seq, scene, targets) VALUES (8, 'sceneB', 'tgtB');
PRAGMA user_version = 2;
)sql")
                    .ok());
  }
  auto store = open_store(dir);
  ASSERT_NE(store, nullptr);
  absl::StatusOr<JobRecord> old = store->get("00000000000000aa");
  ASSERT_TRUE(old.ok()) << old.status();
  EXPECT_EQ(old->tenant, "");
  EXPECT_EQ(old->state, Job::SUCCEEDED);
  EXPECT_EQ(old->request_id, "r1");
  EXPECT_EQ(old->scene_name, "old scene");
  EXPECT_EQ(old->position, 7);
  absl::StatusOr<std::string> result = store->get_result(old->id);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(*result, "result-bytes");
  EXPECT_EQ(*store->get_solution(old->id), "solution");
  EXPECT_THAT(ids(*store->list(ListQuery())), ElementsAre(old->id, "00000000000000bb"));

  // The old request_id still deduplicates for its tenant, and is free for another one.
  NewJob retry = new_job("a", "r1");
  absl::StatusOr<CreatedJob> same = store->create(retry);
  ASSERT_TRUE(same.ok()) << same.status();
  EXPECT_FALSE(same->created);
  EXPECT_EQ(same->job.id, old->id);
  absl::StatusOr<CreatedJob> other = store->create(tenant_job("acme", "a", "r1"));
  ASSERT_TRUE(other.ok()) << other.status();
  EXPECT_TRUE(other->created);
  EXPECT_GT(other->job.position, 8);  // AUTOINCREMENT kept its counter

  // Stored bytes came from job_data: 10 + 3 + 12 + 8 for the old job, 6 + 4 for the queued.
  NewJob sized = new_job("x");  // 1 + 12 bytes
  sized.admission.max_stored_bytes = 43 + 13 - 1;
  EXPECT_EQ(store->create(sized).status().code(), absl::StatusCode::kResourceExhausted);
  sized.admission.max_stored_bytes = 43 + 13;
  EXPECT_TRUE(store->create(sized).ok());

  // Deleting still cascades to job_data (the foreign key survived the rebuild).
  ASSERT_TRUE(store->remove(old->id).ok());
  EXPECT_EQ(store->get(old->id).status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace luxbound::service

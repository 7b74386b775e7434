// The job stores the shared store tests run against, by name: "sqlite" (a temporary data
// directory) and "postgresql" (a fresh database on the test process's own PostgreSQL server,
// postgres_test_server.h). Each backend keeps its data for its lifetime, so open() again is a
// reopening.
#pragma once

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "server/service/job_store.h"
#include "server/service/postgres_job_store.h"
#include "server/service/sqlite_job_store.h"
#include "service/postgres_test_server.h"
#include "service/temp_dir.h"

namespace luxbound::service::testing {

class StoreBackend {
 public:
  virtual ~StoreBackend() = default;
  virtual absl::StatusOr<std::unique_ptr<JobStore>> open() = 0;
};

class SqliteBackend final : public StoreBackend {
 public:
  absl::StatusOr<std::unique_ptr<JobStore>> open() override {
    absl::StatusOr<std::unique_ptr<SqliteJobStore>> store = SqliteJobStore::open(dir_.path());
    if (!store.ok()) return store.status();
    return std::unique_ptr<JobStore>(*std::move(store));
  }
  const TempDir& dir() const { return dir_; }

 private:
  TempDir dir_;
};

class PostgresBackend final : public StoreBackend {
 public:
  explicit PostgresBackend(std::string url) : url_(std::move(url)) {}
  absl::StatusOr<std::unique_ptr<JobStore>> open() override {
    absl::StatusOr<std::unique_ptr<PostgresJobStore>> store = PostgresJobStore::open(url_);
    if (!store.ok()) return store.status();
    return std::unique_ptr<JobStore>(*std::move(store));
  }
  const std::string& url() const { return url_; }

 private:
  std::string url_;
};

// Claims, heartbeats and outcomes as a test's replica: leases of kTestLease.
inline constexpr absl::Duration kTestLease = absl::Seconds(30);

inline absl::StatusOr<std::optional<ClaimedJob>> claim(JobStore& store, absl::Time now,
                                                       const std::string& replica = "replica-a") {
  return store.claim_next(now, replica, now + kTestLease);
}

// The lease the job is RUNNING under now (none if it is not RUNNING).
inline RunLease current_lease(JobStore& store, const std::string& id) {
  absl::StatusOr<JobRecord> job = store.get(id);
  if (!job.ok() || job->state != luxbound::v1::Job::RUNNING) return {};
  return {job->lease_replica, job->attempts};
}

// finish, requeue and a heartbeat with progress by the run that holds the job now.
inline absl::Status finish_run(JobStore& store, const std::string& id, const JobOutcome& outcome) {
  return store.finish(id, current_lease(store, id), outcome);
}
inline absl::Status requeue_run(JobStore& store, const std::string& id) {
  return store.requeue(id, current_lease(store, id));
}
inline absl::Status renew(JobStore& store, const std::string& id,
                          const luxbound::v1::JobProgress& progress, absl::Time now) {
  return store.renew_lease(id, current_lease(store, id), now + kTestLease, progress).status();
}

// A fresh PostgreSQL database on the shared test server; null with `why` if none starts.
inline std::unique_ptr<PostgresBackend> make_postgres_backend(std::string* why) {
  PostgresTestServer* server = shared_postgres(why);
  if (server == nullptr) return nullptr;
  try {
    return std::make_unique<PostgresBackend>(server->create_database());
  } catch (const std::exception& e) {
    *why = std::string("cannot create a test database: ") + e.what();
    return nullptr;
  }
}

// Null with `why` if the backend cannot be made.
inline std::unique_ptr<StoreBackend> make_store_backend(const std::string& name, std::string* why) {
  if (name == "sqlite") return std::make_unique<SqliteBackend>();
  if (name == "postgresql") return make_postgres_backend(why);
  *why = "unknown store backend " + name;
  return nullptr;
}

// Whether `name` cannot run here because its server is not installed (a skip, not a failure).
inline bool store_backend_missing(const std::string& name) {
  return name == "postgresql" && PostgresTestServer::find_bindir().empty();
}

}  // namespace luxbound::service::testing

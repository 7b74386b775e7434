// The scale-out job store: PostgreSQL over libpqxx, shared by several luxbound-server
// replicas. Every method is one transaction (READ COMMITTED); claims take the oldest QUEUED
// job with SELECT ... FOR UPDATE SKIP LOCKED, so two replicas never claim the same job and a
// claim never waits for another replica's. Tables luxbound_jobs, luxbound_job_data and
// luxbound_schema (the schema version), created and migrated at open under an advisory lock.
// Durability is the server's (synchronous_commit as configured there).
//
// Scenes, targets, results and stored solutions are bytea values of at most
// kMaxPostgresValueBytes each: libpqxx 6 reads bytea hex-encoded (twice the size), and
// PostgreSQL returns no field over 1 GiB.
//
// One connection, serialised by a mutex; a broken one is reopened at the next call (the call
// that met the break returns UNAVAILABLE).
#pragma once

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "server/service/job_store.h"

namespace luxbound::service {

// 500 MiB: hex-encoded 1000 MiB + 2, within PostgreSQL's 1 GiB field limit.
inline constexpr int64_t kMaxPostgresValueBytes = int64_t{500} << 20;

class PostgresJobStore final : public JobStore {
 public:
  // Connects with the libpq connection string or URL `url` (postgresql://host/db; a password
  // comes from PGPASSWORD or the password file, never from `url`: database_url.h), creates
  // or migrates the schema. UNAVAILABLE if the server cannot be reached, FAILED_PRECONDITION
  // if the schema is newer than this build's.
  static absl::StatusOr<std::unique_ptr<PostgresJobStore>> open(const std::string& url);
  ~PostgresJobStore() override;

  absl::StatusOr<CreatedJob> create(const NewJob& job) override;
  absl::StatusOr<JobRecord> get(std::string_view id) override;
  absl::StatusOr<JobInput> get_input(std::string_view id) override;
  absl::StatusOr<std::string> get_result(std::string_view id) override;
  absl::StatusOr<std::string> get_solution(std::string_view id) override;
  absl::StatusOr<JobPage> list(const ListQuery& query) override;
  absl::StatusOr<std::optional<ClaimedJob>> claim_next(absl::Time now, std::string_view replica,
                                                       absl::Time lease_expiry) override;
  absl::StatusOr<LeaseRenewal> renew_lease(
      std::string_view id, const RunLease& run, absl::Time lease_expiry,
      const std::optional<luxbound::v1::JobProgress>& progress) override;
  absl::Status finish(std::string_view id, const RunLease& run, const JobOutcome& outcome) override;
  absl::Status requeue(std::string_view id, const RunLease& run) override;
  absl::StatusOr<JobRecord> request_cancel(std::string_view id, absl::Time now) override;
  absl::Status remove(std::string_view id) override;
  absl::StatusOr<int64_t> remove_finished_before(absl::Time cutoff) override;
  absl::StatusOr<Recovery> requeue_expired(absl::Time now, int max_crash_requeues) override;
  absl::Status probe_write() override;

  // For tests: a smaller limit than kMaxPostgresValueBytes (not above it).
  void set_max_value_bytes_for_testing(int64_t bytes) {
    max_value_bytes_ = std::min(bytes, kMaxPostgresValueBytes);
  }

 private:
  explicit PostgresJobStore(std::string url);

  struct Connection;  // a pqxx::connection (an alias in libpqxx 6, so not forward-declarable)

  // The open connection, reconnecting if the last one broke. Callers hold mu_; throws what
  // libpqxx throws.
  Connection& connection_locked();
  // `e` as a status; forgets a broken connection. Callers hold mu_.
  absl::Status failure_locked(const std::exception& e);
  absl::StatusOr<std::optional<std::string>> succeeded_job_data(std::string_view id,
                                                                std::string_view column,
                                                                std::string_view why);

  const std::string url_;
  std::atomic<int64_t> max_value_bytes_{kMaxPostgresValueBytes};
  std::mutex mu_;
  std::unique_ptr<Connection> connection_;  // guarded by mu_; null after a break
};

}  // namespace luxbound::service

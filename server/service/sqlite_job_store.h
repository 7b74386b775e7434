// The embedded job store: SQLite in the data directory (jobs.sqlite3) in WAL mode. Changes
// that someone is told about (a stored submission, an outcome, a cancel, a delete) commit
// with synchronous=FULL: on disk before the call returns, safe against kill -9 and power
// loss. Claims and progress commit with synchronous=NORMAL (no fsync of their own; safe
// against kill -9, and after a power loss at worst a claimed job is QUEUED again or shows an
// older progress). One connection, serialised by a mutex, holding the database file's exclusive
// lock for its lifetime: a second server on the same data directory cannot open it.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "server/service/job_store.h"
#include "server/service/sqlite_database.h"

namespace luxbound::service {

class SqliteJobStore final : public JobStore {
 public:
  // Creates `data_dir` if needed and opens (or creates) its jobs.sqlite3. FAILED_PRECONDITION
  // if another process holds the database, the schema is newer than this build's, or the
  // file is empty, not SQLite or not a luxbound store; DATA_LOSS if it is damaged
  // (store_integrity.h). Every message names the file.
  static absl::StatusOr<std::unique_ptr<SqliteJobStore>> open(
      const std::filesystem::path& data_dir);
  ~SqliteJobStore() override;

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

  // Fault injection for tests: the database may grow by at most `pages` more pages (new
  // pages fail with SQLITE_FULL, as on a full disk); nullopt lifts the limit.
  absl::Status limit_growth_for_testing(std::optional<int64_t> pages);

 private:
  explicit SqliteJobStore(SqliteDatabase db) : db_(std::move(db)) {}

  // A job_data column of a SUCCEEDED job (nullopt where NULL); `why` explains other states.
  absl::StatusOr<std::optional<std::string>> succeeded_job_data(std::string_view id,
                                                                std::string_view column,
                                                                std::string_view why);
  // Callers hold mu_.
  absl::StatusOr<JobRecord> get_locked(std::string_view id);
  // RESOURCE_EXHAUSTED if one more job of `new_bytes` would exceed `admission`.
  absl::Status admit_locked(std::string_view tenant, const Admission& admission, int64_t new_bytes);
  // Sets PRAGMA synchronous (FULL or NORMAL) for the next transactions.
  absl::Status durable_locked(bool full);

  std::mutex mu_;
  SqliteDatabase db_;
  bool full_sync_ = true;  // the connection's PRAGMA synchronous, guarded by mu_
};

}  // namespace luxbound::service

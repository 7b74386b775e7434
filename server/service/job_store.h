// The durable record of every job: the interface the service runs on, implemented by the
// embedded SQLite store and by the PostgreSQL store that several replicas share. Every method
// is atomic and durable when it returns OK; the store is the source of truth for job states.
// Implementations are thread-safe.
//
// Leases: a claim leases the job to one run (replica id + attempt) until an expiry that the
// run's heartbeats push forward. Only that run may renew it, store the outcome or give the job
// back; a job whose lease expired (its replica died or lost the store) is re-queued by any
// replica (requeue_expired). Times are the callers' clocks: replicas' clocks must agree to
// well within a lease.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "luxbound/v1/service.pb.h"

namespace luxbound::service {

using JobState = luxbound::v1::Job::State;

// One job as stored, without its (possibly large) scene, targets and result.
struct JobRecord {
  std::string id;        // 16 lowercase hex digits; the API name is "jobs/" + id
  std::string tenant;    // who submitted it; empty in single-tenant mode (no --tokens)
  int64_t position = 0;  // submission order, increasing; the paging cursor
  JobState state = luxbound::v1::Job::QUEUED;
  std::string request_id;   // empty: none
  std::string fingerprint;  // of the submitted scene and targets (request_fingerprint.h)
  std::string scene_name;
  luxbound::v1::TargetsSummary targets_summary;
  std::optional<luxbound::v1::JobProgress> progress;  // latest stored, if any
  absl::Status error;                                 // FAILED only
  absl::Time create_time = absl::UnixEpoch();
  std::optional<absl::Time> start_time, end_time;
  int attempts = 0;        // runs started
  int crash_requeues = 0;  // re-queued after the lease of a run expired (its server died)
  bool cancel_requested = false;
  std::string lease_replica;               // RUNNING: the replica running it
  std::optional<absl::Time> lease_expiry;  // RUNNING: re-queued by any replica after this
};

// One run of a job: the replica that claimed it and the attempt number of that claim.
struct RunLease {
  std::string replica;
  int attempt = 0;
};

// What a heartbeat learned.
struct LeaseRenewal {
  bool held = false;              // false: the run lost its lease (re-queued, or ended)
  bool cancel_requested = false;  // CancelJob asked to stop it (on any replica)
};

// The submitted scene and targets, serialized luxbound.v1.Scene and luxbound.v1.Targets.
struct JobInput {
  std::string scene;
  std::string targets;
};

// Per-tenant limits that create() checks in the same transaction as the insert; 0: none.
struct Admission {
  int64_t max_active_jobs = 0;   // QUEUED + RUNNING jobs of the tenant
  int64_t max_stored_bytes = 0;  // scenes, targets, results and solutions of the tenant
};

struct NewJob {
  std::string tenant;      // the owner; request_id deduplication is per tenant
  std::string request_id;  // empty: no deduplication
  std::string fingerprint;
  std::string scene_name;
  luxbound::v1::TargetsSummary targets_summary;
  JobInput input;
  absl::Time create_time;
  Admission admission;
};

struct CreatedJob {
  JobRecord job;
  bool created = false;  // false: request_id was known and `job` is the earlier one
};

struct ClaimedJob {
  JobRecord job;  // now RUNNING, attempts counted, start_time and the lease set
  JobInput input;
  RunLease lease() const { return {job.lease_replica, job.attempts}; }
};

struct ListQuery {
  std::string tenant;            // only this tenant's jobs
  std::vector<JobState> states;  // empty: every state
  int64_t after_position = 0;    // only jobs with a greater position
  int limit = 50;                // >= 1
};

struct JobPage {
  std::vector<JobRecord> jobs;           // by position, ascending
  std::optional<int64_t> next_position;  // set when more jobs follow
};

// How a run ended. `result` is a serialized luxbound.v1.SolveResult and `solution` a
// serialized luxbound.v1.StoredSolution (SUCCEEDED only), `error` the failure (FAILED only).
struct JobOutcome {
  JobState state = luxbound::v1::Job::SUCCEEDED;  // SUCCEEDED, FAILED or CANCELLED
  std::string result;
  absl::Status error;
  std::optional<luxbound::v1::JobProgress> progress;  // the final progress, if any
  absl::Time end_time;
  std::string solution;  // last, so that existing aggregate initialisers stay valid
};

// What requeue_expired did with the jobs whose lease had expired.
struct Recovery {
  std::vector<std::string> requeued, cancelled, failed;  // job ids
};

class JobStore {
 public:
  virtual ~JobStore() = default;

  // Stores a QUEUED job with a fresh id. With a request_id that the same tenant already
  // stored, stores nothing and returns the earlier job (created = false), or ALREADY_EXISTS
  // if that job's fingerprint differs. RESOURCE_EXHAUSTED, naming the limit and its value,
  // if a new job would exceed `job.admission`.
  virtual absl::StatusOr<CreatedJob> create(const NewJob& job) = 0;

  // NOT_FOUND for an unknown id.
  virtual absl::StatusOr<JobRecord> get(std::string_view id) = 0;
  virtual absl::StatusOr<JobInput> get_input(std::string_view id) = 0;
  // The serialized SolveResult; FAILED_PRECONDITION unless the job SUCCEEDED.
  virtual absl::StatusOr<std::string> get_result(std::string_view id) = 0;
  // The serialized StoredSolution; FAILED_PRECONDITION unless the job SUCCEEDED with one
  // (jobs finished by a server before maps existed have none).
  virtual absl::StatusOr<std::string> get_solution(std::string_view id) = 0;

  virtual absl::StatusOr<JobPage> list(const ListQuery& query) = 0;

  // Moves the oldest QUEUED job to RUNNING (start_time = now, attempts + 1), leased to
  // `replica` until `lease_expiry`, and returns it with its input; nullopt when none is queued.
  virtual absl::StatusOr<std::optional<ClaimedJob>> claim_next(absl::Time now,
                                                               std::string_view replica,
                                                               absl::Time lease_expiry) = 0;

  // The heartbeat of a run: while `run` holds the lease, moves its expiry to `lease_expiry`
  // and stores `progress` (if any). Says whether the lease is still held and whether a cancel
  // was requested; changes nothing when it is not held.
  virtual absl::StatusOr<LeaseRenewal> renew_lease(
      std::string_view id, const RunLease& run, absl::Time lease_expiry,
      const std::optional<luxbound::v1::JobProgress>& progress) = 0;

  // Ends the run `run` of a RUNNING job. FAILED_PRECONDITION if the job is not RUNNING under
  // that lease (it expired and the job was re-queued, or it ended).
  virtual absl::Status finish(std::string_view id, const RunLease& run,
                              const JobOutcome& outcome) = 0;

  // Puts a job RUNNING under `run` back to QUEUED (its run was stopped for a shutdown; not a
  // crash). FAILED_PRECONDITION if it is not RUNNING under that lease.
  virtual absl::Status requeue(std::string_view id, const RunLease& run) = 0;

  // CancelJob: a QUEUED job becomes CANCELLED (end_time = now); a RUNNING one gets
  // cancel_requested; a CANCELLED one is left as it is; SUCCEEDED or FAILED is
  // FAILED_PRECONDITION. Returns the job afterwards.
  virtual absl::StatusOr<JobRecord> request_cancel(std::string_view id, absl::Time now) = 0;

  // Deletes a terminal job with its input and result; FAILED_PRECONDITION otherwise.
  virtual absl::Status remove(std::string_view id) = 0;

  // Deletes every terminal job that ended before `cutoff`; returns how many.
  virtual absl::StatusOr<int64_t> remove_finished_before(absl::Time cutoff) = 0;

  // Every RUNNING job whose lease expired before `now` (its replica died, hung or lost the
  // store) becomes CANCELLED if cancel_requested, FAILED (ABORTED) if it was already re-queued
  // this way `max_crash_requeues` times, and QUEUED otherwise (crash_requeues + 1). Any
  // replica may call it at any time; concurrent calls handle each job once.
  virtual absl::StatusOr<Recovery> requeue_expired(absl::Time now, int max_crash_requeues) = 0;

  // A small durable write that changes nothing visible: whether the store can write now
  // (UNAVAILABLE when it cannot, e.g. the disk is full).
  virtual absl::Status probe_write() = 0;
};

inline bool is_terminal(JobState state) {
  return state == luxbound::v1::Job::SUCCEEDED || state == luxbound::v1::Job::FAILED ||
         state == luxbound::v1::Job::CANCELLED;
}

}  // namespace luxbound::service

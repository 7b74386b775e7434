#include "server/service/postgres_job_store.h"

#include <pqxx/pqxx>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "server/service/job_id.h"
#include "server/service/job_store_status.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;

// Advisory lock keys (pg_advisory_xact_lock): schema changes, and one retention sweep at a
// time across the replicas. "LUXB" in the high half.
constexpr int64_t kSchemaLock = 0x4c55584200000001;
constexpr int64_t kRetentionLock = 0x4c55584200000002;

// Migration N (1-based) brings a version N-1 schema to version N; each runs in the open's
// transaction, so a replica never sees half a migration.
const std::vector<std::string>& migrations() {
  static const std::vector<std::string> steps = {
      // 1: the tables. The metadata lives in luxbound_jobs; the large values in
      // luxbound_job_data, so that listing and polling never read them.
      R"sql(
CREATE TABLE luxbound_jobs (
  seq bigint GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
  id text NOT NULL UNIQUE,
  tenant text NOT NULL DEFAULT '',
  state text NOT NULL CHECK (state IN ('QUEUED', 'RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  request_id text,
  fingerprint text NOT NULL,
  scene_name text NOT NULL,
  targets_summary bytea NOT NULL,
  progress bytea,
  error_code integer NOT NULL DEFAULT 0,
  error_message text NOT NULL DEFAULT '',
  create_us bigint NOT NULL,
  start_us bigint,
  end_us bigint,
  attempts integer NOT NULL DEFAULT 0,
  crash_requeues integer NOT NULL DEFAULT 0,
  cancel_requested boolean NOT NULL DEFAULT false,
  stored_bytes bigint NOT NULL DEFAULT 0,
  UNIQUE (tenant, request_id)
);
CREATE INDEX luxbound_jobs_by_state ON luxbound_jobs (state, seq);
CREATE INDEX luxbound_jobs_by_end ON luxbound_jobs (end_us) WHERE end_us IS NOT NULL;
CREATE INDEX luxbound_jobs_by_tenant ON luxbound_jobs (tenant, state, seq);
CREATE TABLE luxbound_job_data (
  seq bigint PRIMARY KEY REFERENCES luxbound_jobs (seq) ON DELETE CASCADE,
  scene bytea NOT NULL,
  targets bytea NOT NULL,
  result bytea,
  solution bytea
);
)sql",
      // 2: the lease of a RUNNING job (the replica running it and until when).
      R"sql(
ALTER TABLE luxbound_jobs ADD COLUMN lease_replica text, ADD COLUMN lease_expiry_us bigint;
CREATE INDEX luxbound_jobs_by_lease ON luxbound_jobs (lease_expiry_us) WHERE state = 'RUNNING';
)sql",
  };
  return steps;
}

constexpr const char* kColumns =
    "seq, id, state, request_id, fingerprint, scene_name, targets_summary, progress, "
    "error_code, error_message, create_us, start_us, end_us, attempts, crash_requeues, "
    "cancel_requested, tenant, lease_replica, lease_expiry_us";

constexpr const char* kTerminalStates = "('SUCCEEDED', 'FAILED', 'CANCELLED')";

std::string state_text(JobState state) { return Job::State_Name(state); }

pqxx::binarystring bytes(const std::string& value) {
  return pqxx::binarystring(value.data(), value.size());
}

std::string bytes_of(const pqxx::field& field) { return pqxx::binarystring(field).str(); }

std::optional<absl::Time> optional_time(const pqxx::field& field) {
  if (field.is_null()) return std::nullopt;
  return absl::FromUnixMicros(field.as<int64_t>());
}

// A row selected with kColumns.
absl::StatusOr<JobRecord> read_record(const pqxx::row& row) {
  JobRecord r;
  r.position = row[0].as<int64_t>();
  r.id = row[1].c_str();
  if (!Job::State_Parse(row[2].c_str(), &r.state)) {
    return absl::InternalError(absl::StrCat("job store: job ", r.id, " has an unknown state"));
  }
  if (!row[3].is_null()) r.request_id = row[3].c_str();
  r.fingerprint = row[4].c_str();
  r.scene_name = row[5].c_str();
  if (!r.targets_summary.ParseFromString(bytes_of(row[6]))) {
    return absl::InternalError(absl::StrCat("job store: job ", r.id, " has a corrupt summary"));
  }
  if (!row[7].is_null()) {
    r.progress.emplace();
    if (!r.progress->ParseFromString(bytes_of(row[7]))) {
      return absl::InternalError(absl::StrCat("job store: job ", r.id, " has corrupt progress"));
    }
  }
  const auto code = static_cast<absl::StatusCode>(row[8].as<int>());
  if (code != absl::StatusCode::kOk) r.error = absl::Status(code, row[9].c_str());
  r.create_time = absl::FromUnixMicros(row[10].as<int64_t>());
  r.start_time = optional_time(row[11]);
  r.end_time = optional_time(row[12]);
  r.attempts = row[13].as<int>();
  r.crash_requeues = row[14].as<int>();
  r.cancel_requested = row[15].as<bool>();
  r.tenant = row[16].c_str();
  if (!row[17].is_null()) r.lease_replica = row[17].c_str();
  r.lease_expiry = optional_time(row[18]);
  return r;
}

absl::StatusOr<JobRecord> get_in(pqxx::work& w, const std::string& id) {
  const pqxx::result r =
      w.exec_params(absl::StrCat("SELECT ", kColumns, " FROM luxbound_jobs WHERE id = $1"), id);
  if (r.empty()) return job_not_found(id);
  return read_record(r[0]);
}

absl::Status too_large(std::string_view what, size_t size, int64_t limit) {
  return absl::ResourceExhaustedError(
      absl::StrCat(std::string(what), " is ", static_cast<uint64_t>(size),
                   " bytes; the PostgreSQL job store keeps at most ", limit, " bytes per value"));
}

// RESOURCE_EXHAUSTED if one more job of `new_bytes` would exceed `admission`.
absl::Status admit(pqxx::work& w, const std::string& tenant, const Admission& admission,
                   int64_t new_bytes) {
  if (admission.max_active_jobs > 0) {
    const int64_t active = w.exec_params1(
                                "SELECT COUNT(*) FROM luxbound_jobs WHERE tenant = $1 AND state IN "
                                "('QUEUED', 'RUNNING')",
                                tenant)[0]
                               .as<int64_t>();
    if (active >= admission.max_active_jobs) {
      return absl::ResourceExhaustedError(absl::StrCat(
          "quota tenant-max-active-jobs = ", admission.max_active_jobs, " reached: ", active,
          " jobs are QUEUED or RUNNING; wait for them to finish or cancel some"));
    }
  }
  if (admission.max_stored_bytes > 0) {
    const int64_t stored =
        w.exec_params1(
             "SELECT COALESCE(SUM(stored_bytes), 0)::bigint FROM luxbound_jobs WHERE tenant = $1",
             tenant)[0]
            .as<int64_t>();
    if (stored + new_bytes > admission.max_stored_bytes) {
      return absl::ResourceExhaustedError(absl::StrCat(
          "quota tenant-max-stored-bytes = ", admission.max_stored_bytes, " reached: ", stored,
          " bytes are stored and this job needs ", new_bytes, "; delete finished jobs"));
    }
  }
  return absl::OkStatus();
}

// Creates or migrates the schema; FAILED_PRECONDITION if it is newer than this build's.
absl::Status migrate(pqxx::connection& c) {
  pqxx::work w(c);
  w.exec_params("SELECT pg_advisory_xact_lock($1)", kSchemaLock);
  w.exec("CREATE TABLE IF NOT EXISTS luxbound_schema (version integer NOT NULL)");
  pqxx::result v = w.exec("SELECT version FROM luxbound_schema");
  int version = 0;
  if (v.empty()) {
    w.exec("INSERT INTO luxbound_schema (version) VALUES (0)");
  } else {
    version = v[0][0].as<int>();
  }
  const int latest = static_cast<int>(migrations().size());
  if (version > latest) {
    return absl::FailedPreconditionError(absl::StrCat("job store schema version ", version,
                                                      " is newer than this server's ", latest));
  }
  for (int step = version; step < latest; ++step) w.exec(migrations()[step]);
  w.exec_params("UPDATE luxbound_schema SET version = $1", latest);
  w.commit();
  return absl::OkStatus();
}

}  // namespace

struct PostgresJobStore::Connection : pqxx::connection {
  using pqxx::connection::connection;
};

PostgresJobStore::PostgresJobStore(std::string url) : url_(std::move(url)) {}
PostgresJobStore::~PostgresJobStore() = default;

absl::StatusOr<std::unique_ptr<PostgresJobStore>> PostgresJobStore::open(const std::string& url) {
  std::unique_ptr<PostgresJobStore> store(new PostgresJobStore(url));
  std::lock_guard lock(store->mu_);
  try {
    if (absl::Status s = migrate(store->connection_locked()); !s.ok()) return s;
  } catch (const std::exception& e) {
    return store->failure_locked(e);
  }
  return store;
}

PostgresJobStore::Connection& PostgresJobStore::connection_locked() {
  if (connection_ == nullptr) connection_ = std::make_unique<Connection>(url_);
  return *connection_;
}

absl::Status PostgresJobStore::failure_locked(const std::exception& e) {
  if (dynamic_cast<const pqxx::broken_connection*>(&e) != nullptr ||
      (connection_ != nullptr && !connection_->is_open())) {
    connection_.reset();
    return absl::UnavailableError(
        absl::StrCat("job store: PostgreSQL connection lost: ", e.what()));
  }
  if (dynamic_cast<const pqxx::in_doubt_error*>(&e) != nullptr) {
    connection_.reset();
    return absl::UnavailableError(
        absl::StrCat("job store: PostgreSQL commit outcome unknown: ", e.what()));
  }
  if (const auto* sql = dynamic_cast<const pqxx::sql_error*>(&e)) {
    const std::string& state = sql->sqlstate();
    // 53xxx: insufficient resources (disk full, out of memory, too many connections); 57P0x:
    // the server is shutting down or restarting; 08xxx: connection exceptions.
    if (state.rfind("53", 0) == 0 || state.rfind("57P0", 0) == 0 || state.rfind("08", 0) == 0) {
      return absl::UnavailableError(absl::StrCat("job store: PostgreSQL: ", e.what()));
    }
    if (state == "23505") return absl::AlreadyExistsError(e.what());
  }
  return absl::InternalError(absl::StrCat("job store: PostgreSQL: ", e.what()));
}

absl::StatusOr<CreatedJob> PostgresJobStore::create(const NewJob& job) {
  const int64_t limit = max_value_bytes_.load();
  if (static_cast<int64_t>(job.input.scene.size()) > limit) {
    return too_large("the scene", job.input.scene.size(), limit);
  }
  if (static_cast<int64_t>(job.input.targets.size()) > limit) {
    return too_large("the targets", job.input.targets.size(), limit);
  }
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    // One submission of a tenant at a time (across replicas): the quota count, the request_id
    // lookup and the insert decide together.
    w.exec_params("SELECT pg_advisory_xact_lock(hashtextextended($1, 0))", job.tenant);
    if (!job.request_id.empty()) {
      const pqxx::result found =
          w.exec_params(absl::StrCat("SELECT ", kColumns,
                                     " FROM luxbound_jobs WHERE tenant = $1 AND request_id = $2"),
                        job.tenant, job.request_id);
      if (!found.empty()) {
        absl::StatusOr<JobRecord> earlier = read_record(found[0]);
        if (!earlier.ok()) return earlier.status();
        if (earlier->fingerprint != job.fingerprint) {
          return absl::AlreadyExistsError(absl::StrCat("request_id \"", job.request_id,
                                                       "\" was used for ", job_name(earlier->id),
                                                       " with a different scene or targets"));
        }
        return CreatedJob{*std::move(earlier), false};
      }
    }
    const int64_t input_bytes =
        static_cast<int64_t>(job.input.scene.size() + job.input.targets.size());
    if (absl::Status s = admit(w, job.tenant, job.admission, input_bytes); !s.ok()) return s;
    std::string summary;
    job.targets_summary.SerializeToString(&summary);
    JobRecord record;
    // A 64-bit id collides ~never; ON CONFLICT (id) leaves the transaction usable for a retry.
    for (int attempt = 0; attempt < 8 && record.position == 0; ++attempt) {
      record.id = new_job_id();
      const pqxx::result inserted = w.exec_params(
          "INSERT INTO luxbound_jobs (id, state, request_id, fingerprint, scene_name, "
          "targets_summary, create_us, tenant, stored_bytes) "
          "VALUES ($1, 'QUEUED', NULLIF($2, ''), $3, $4, $5, $6, $7, $8) "
          "ON CONFLICT (id) DO NOTHING RETURNING seq",
          record.id, job.request_id, job.fingerprint, job.scene_name, bytes(summary),
          absl::ToUnixMicros(job.create_time), job.tenant, input_bytes);
      if (!inserted.empty()) record.position = inserted[0][0].as<int64_t>();
    }
    if (record.position == 0) return absl::InternalError("job store: no job id left to try");
    w.exec_params("INSERT INTO luxbound_job_data (seq, scene, targets) VALUES ($1, $2, $3)",
                  record.position, bytes(job.input.scene), bytes(job.input.targets));
    w.commit();
    record.state = Job::QUEUED;
    record.tenant = job.tenant;
    record.request_id = job.request_id;
    record.fingerprint = job.fingerprint;
    record.scene_name = job.scene_name;
    record.targets_summary = job.targets_summary;
    record.create_time = absl::FromUnixMicros(absl::ToUnixMicros(job.create_time));  // as stored
    return CreatedJob{std::move(record), true};
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::StatusOr<JobRecord> PostgresJobStore::get(std::string_view id) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    return get_in(w, std::string(id));
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::StatusOr<JobInput> PostgresJobStore::get_input(std::string_view id) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    const pqxx::result r = w.exec_params(
        "SELECT d.scene, d.targets FROM luxbound_jobs j JOIN luxbound_job_data d ON d.seq = j.seq "
        "WHERE j.id = $1",
        std::string(id));
    if (r.empty()) return job_not_found(id);
    return JobInput{bytes_of(r[0][0]), bytes_of(r[0][1])};
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::StatusOr<std::optional<std::string>> PostgresJobStore::succeeded_job_data(
    std::string_view id, std::string_view column, std::string_view why) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    const pqxx::result r = w.exec_params(
        absl::StrCat("SELECT j.state, d.", std::string(column),
                     " FROM luxbound_jobs j JOIN luxbound_job_data d ON d.seq = j.seq "
                     "WHERE j.id = $1"),
        std::string(id));
    if (r.empty()) return job_not_found(id);
    JobState state = Job::STATE_UNSPECIFIED;
    Job::State_Parse(r[0][0].c_str(), &state);
    if (state != Job::SUCCEEDED) return wrong_state(id, state, why);
    if (r[0][1].is_null()) return std::nullopt;
    return bytes_of(r[0][1]);
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::StatusOr<std::string> PostgresJobStore::get_result(std::string_view id) {
  return result_of(succeeded_job_data(id, "result", "a result exists once it has SUCCEEDED"));
}

absl::StatusOr<std::string> PostgresJobStore::get_solution(std::string_view id) {
  return solution_of(id, succeeded_job_data(id, "solution", "maps exist once it has SUCCEEDED"));
}

absl::StatusOr<JobPage> PostgresJobStore::list(const ListQuery& query) {
  std::vector<std::string> states;
  for (JobState state : query.states) states.push_back(state_text(state));
  // The states as a text array literal: the names are fixed identifiers, no quoting needed.
  const std::string state_array = absl::StrCat("{", absl::StrJoin(states, ","), "}");
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    const pqxx::result r =
        w.exec_params(absl::StrCat("SELECT ", kColumns,
                                   " FROM luxbound_jobs WHERE seq > $1 AND tenant = $3 "
                                   "AND (cardinality($4::text[]) = 0 OR state = ANY ($4::text[])) "
                                   "ORDER BY seq LIMIT $2"),
                      query.after_position, int64_t{query.limit} + 1, query.tenant, state_array);
    JobPage page;
    for (const pqxx::row& row : r) {
      if (static_cast<int>(page.jobs.size()) == query.limit) {
        page.next_position = page.jobs.back().position;
        break;
      }
      absl::StatusOr<JobRecord> record = read_record(row);
      if (!record.ok()) return record.status();
      page.jobs.push_back(*std::move(record));
    }
    return page;
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::StatusOr<std::optional<ClaimedJob>> PostgresJobStore::claim_next(absl::Time now,
                                                                       std::string_view replica,
                                                                       absl::Time lease_expiry) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    // SKIP LOCKED: a job another replica is claiming right now is passed over, not waited for.
    const pqxx::result r = w.exec_params(
        absl::StrCat("WITH next AS (SELECT seq FROM luxbound_jobs WHERE state = 'QUEUED' "
                     "ORDER BY seq LIMIT 1 FOR UPDATE SKIP LOCKED) "
                     "UPDATE luxbound_jobs j SET state = 'RUNNING', start_us = $1, "
                     "attempts = attempts + 1, lease_replica = $2, lease_expiry_us = $3 "
                     "FROM next WHERE j.seq = next.seq RETURNING ",
                     "j.seq, j.id, j.state, j.request_id, j.fingerprint, j.scene_name, "
                     "j.targets_summary, j.progress, j.error_code, j.error_message, j.create_us, "
                     "j.start_us, j.end_us, j.attempts, j.crash_requeues, j.cancel_requested, "
                     "j.tenant, j.lease_replica, j.lease_expiry_us"),
        absl::ToUnixMicros(now), std::string(replica), absl::ToUnixMicros(lease_expiry));
    if (r.empty()) return std::nullopt;
    absl::StatusOr<JobRecord> job = read_record(r[0]);
    if (!job.ok()) return job.status();
    const pqxx::result data =
        w.exec_params("SELECT scene, targets FROM luxbound_job_data WHERE seq = $1", job->position);
    if (data.empty()) {
      return absl::InternalError(absl::StrCat("job store: ", job_name(job->id), " has no input"));
    }
    ClaimedJob claimed{*std::move(job), JobInput{bytes_of(data[0][0]), bytes_of(data[0][1])}};
    w.commit();
    return claimed;
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::StatusOr<LeaseRenewal> PostgresJobStore::renew_lease(
    std::string_view id, const RunLease& run, absl::Time lease_expiry,
    const std::optional<luxbound::v1::JobProgress>& progress) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    const pqxx::result r = w.exec_params(
        "UPDATE luxbound_jobs SET lease_expiry_us = $1, "
        "progress = CASE WHEN $2 THEN $3 ELSE progress END "
        "WHERE id = $4 AND state = 'RUNNING' AND lease_replica = $5 AND attempts = $6 "
        "RETURNING cancel_requested",
        absl::ToUnixMicros(lease_expiry), progress.has_value(),
        bytes(progress ? progress->SerializeAsString() : std::string()), std::string(id),
        run.replica, run.attempt);
    w.commit();
    if (r.empty()) return LeaseRenewal{};
    return LeaseRenewal{true, r[0][0].as<bool>()};
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::Status PostgresJobStore::finish(std::string_view id, const RunLease& run,
                                      const JobOutcome& given) {
  if (!is_terminal(given.state)) {
    return absl::InvalidArgumentError("job store: finish needs a terminal state");
  }
  // A result or solution the store cannot hold fails the job rather than leave it RUNNING.
  absl::Status fits = absl::OkStatus();
  const int64_t limit = max_value_bytes_.load();
  if (given.state == Job::SUCCEEDED) {
    if (static_cast<int64_t>(given.result.size()) > limit) {
      fits = too_large("the result", given.result.size(), limit);
    } else if (static_cast<int64_t>(given.solution.size()) > limit) {
      fits = too_large("the stored solution (the elements for maps)", given.solution.size(), limit);
    }
  }
  const JobOutcome refused{Job::FAILED, "", fits, given.progress, given.end_time, ""};
  const JobOutcome& outcome = fits.ok() ? given : refused;
  const bool failed = outcome.state == Job::FAILED;
  const bool succeeded = outcome.state == Job::SUCCEEDED;
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    const pqxx::result r = w.exec_params(
        "UPDATE luxbound_jobs SET state = $1, progress = CASE WHEN $2 THEN $3 ELSE progress END, "
        "error_code = $4, error_message = $5, end_us = $6, stored_bytes = stored_bytes + $8, "
        "lease_replica = NULL, lease_expiry_us = NULL "
        "WHERE id = $7 AND state = 'RUNNING' AND lease_replica = $9 AND attempts = $10 "
        "RETURNING seq",
        state_text(outcome.state), outcome.progress.has_value(),
        bytes(outcome.progress ? outcome.progress->SerializeAsString() : std::string()),
        failed ? static_cast<int>(outcome.error.code()) : 0,
        failed ? std::string(outcome.error.message()) : std::string(),
        absl::ToUnixMicros(outcome.end_time), std::string(id),
        succeeded ? static_cast<int64_t>(outcome.result.size() + outcome.solution.size())
                  : int64_t{0},
        run.replica, run.attempt);
    if (r.empty()) {
      absl::StatusOr<JobRecord> job = get_in(w, std::string(id));
      if (!job.ok()) return job.status();
      return lease_lost(*job, run);
    }
    if (succeeded) {
      w.exec_params("UPDATE luxbound_job_data SET result = $1, solution = $2 WHERE seq = $3",
                    bytes(outcome.result), bytes(outcome.solution), r[0][0].as<int64_t>());
    }
    w.commit();
    return absl::OkStatus();
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::Status PostgresJobStore::requeue(std::string_view id, const RunLease& run) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    const pqxx::result r = w.exec_params(
        "UPDATE luxbound_jobs SET state = 'QUEUED', lease_replica = NULL, lease_expiry_us = NULL "
        "WHERE id = $1 AND state = 'RUNNING' AND lease_replica = $2 AND attempts = $3 "
        "RETURNING seq",
        std::string(id), run.replica, run.attempt);
    if (r.empty()) {
      absl::StatusOr<JobRecord> job = get_in(w, std::string(id));
      if (!job.ok()) return job.status();
      return lease_lost(*job, run);
    }
    w.commit();
    return absl::OkStatus();
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::StatusOr<JobRecord> PostgresJobStore::request_cancel(std::string_view id, absl::Time now) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    // FOR UPDATE: a claim or an outcome of another replica waits for this decision.
    const pqxx::result r = w.exec_params(
        absl::StrCat("SELECT ", kColumns, " FROM luxbound_jobs WHERE id = $1 FOR UPDATE"),
        std::string(id));
    if (r.empty()) return job_not_found(id);
    absl::StatusOr<JobRecord> job = read_record(r[0]);
    if (!job.ok()) return job.status();
    switch (job->state) {
      case Job::QUEUED:
        w.exec_params("UPDATE luxbound_jobs SET state = 'CANCELLED', end_us = $1 WHERE id = $2",
                      absl::ToUnixMicros(now), std::string(id));
        break;
      case Job::RUNNING:
        w.exec_params("UPDATE luxbound_jobs SET cancel_requested = true WHERE id = $1",
                      std::string(id));
        break;
      case Job::CANCELLED:
        return job;
      default:
        return wrong_state(id, job->state, "only a QUEUED or RUNNING job can be cancelled");
    }
    absl::StatusOr<JobRecord> after = get_in(w, std::string(id));
    if (!after.ok()) return after.status();
    w.commit();
    return after;
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::Status PostgresJobStore::remove(std::string_view id) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    const pqxx::result r =
        w.exec_params("SELECT state FROM luxbound_jobs WHERE id = $1 FOR UPDATE", std::string(id));
    if (r.empty()) return job_not_found(id);
    JobState state = Job::STATE_UNSPECIFIED;
    Job::State_Parse(r[0][0].c_str(), &state);
    if (!is_terminal(state)) return wrong_state(id, state, "cancel it before deleting it");
    // luxbound_job_data goes with it (ON DELETE CASCADE).
    w.exec_params("DELETE FROM luxbound_jobs WHERE id = $1", std::string(id));
    w.commit();
    return absl::OkStatus();
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::StatusOr<int64_t> PostgresJobStore::remove_finished_before(absl::Time cutoff) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    // One sweeping replica at a time; the others find the lock taken and skip this round.
    if (!w.exec_params1("SELECT pg_try_advisory_xact_lock($1)", kRetentionLock)[0].as<bool>()) {
      return 0;
    }
    const pqxx::result r = w.exec_params(absl::StrCat("DELETE FROM luxbound_jobs WHERE state IN ",
                                                      kTerminalStates, " AND end_us < $1"),
                                         absl::ToUnixMicros(cutoff));
    w.commit();
    return static_cast<int64_t>(r.affected_rows());
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::StatusOr<Recovery> PostgresJobStore::requeue_expired(absl::Time now, int max_crash_requeues) {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    Recovery recovery;
    // SKIP LOCKED: a job another replica is re-queuing (or renewing) now is left to it; the
    // updates below re-check nothing, since the rows are locked from here to the commit.
    const pqxx::result running = w.exec_params(
        "SELECT id, cancel_requested, crash_requeues FROM luxbound_jobs WHERE state = 'RUNNING' "
        "AND (lease_expiry_us IS NULL OR lease_expiry_us < $1) ORDER BY seq "
        "FOR UPDATE SKIP LOCKED",
        absl::ToUnixMicros(now));
    for (const pqxx::row& row : running) {
      const std::string id = row[0].c_str();
      const int crash_requeues = row[2].as<int>();
      if (row[1].as<bool>()) {
        w.exec_params(
            "UPDATE luxbound_jobs SET state = 'CANCELLED', end_us = $1, lease_replica = NULL, "
            "lease_expiry_us = NULL WHERE id = $2",
            absl::ToUnixMicros(now), id);
        recovery.cancelled.push_back(id);
      } else if (crash_requeues >= max_crash_requeues) {
        w.exec_params(
            "UPDATE luxbound_jobs SET state = 'FAILED', end_us = $1, error_code = $3, "
            "error_message = $4, lease_replica = NULL, lease_expiry_us = NULL WHERE id = $2",
            absl::ToUnixMicros(now), id, static_cast<int>(absl::StatusCode::kAborted),
            absl::StrCat("the server running this job stopped (its lease expired) ",
                         crash_requeues + 1, " times; it is not re-queued again"));
        recovery.failed.push_back(id);
      } else {
        w.exec_params(
            "UPDATE luxbound_jobs SET state = 'QUEUED', crash_requeues = crash_requeues + 1, "
            "lease_replica = NULL, lease_expiry_us = NULL WHERE id = $1",
            id);
        recovery.requeued.push_back(id);
      }
    }
    w.commit();
    return recovery;
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

absl::Status PostgresJobStore::probe_write() {
  std::lock_guard lock(mu_);
  try {
    pqxx::work w(connection_locked());
    w.exec("UPDATE luxbound_schema SET version = version");
    w.commit();
    return absl::OkStatus();
  } catch (const std::exception& e) {
    return failure_locked(e);
  }
}

}  // namespace luxbound::service

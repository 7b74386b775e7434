#include "server/service/sqlite_job_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "server/service/job_id.h"
#include "server/service/job_store_status.h"
#include "server/service/store_integrity.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;

// 2 added job_data.solution (the leaf elements for maps); 3 added jobs.tenant (request_id
// unique per tenant) and jobs.stored_bytes (for the per-tenant storage quota); 4 added the
// lease of a RUNNING job (jobs.lease_replica, jobs.lease_expiry_us).
constexpr int kSchemaVersion = 4;

// The jobs table under `name` (the migration builds it beside the old one).
std::string jobs_table(std::string_view name) {
  return absl::StrCat("CREATE TABLE IF NOT EXISTS ", std::string(name), R"sql( (
  seq INTEGER PRIMARY KEY AUTOINCREMENT,
  id TEXT NOT NULL UNIQUE,
  tenant TEXT NOT NULL DEFAULT '',
  state TEXT NOT NULL CHECK (state IN ('QUEUED', 'RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  request_id TEXT,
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
  cancel_requested INTEGER NOT NULL DEFAULT 0,
  stored_bytes INTEGER NOT NULL DEFAULT 0,
  lease_replica TEXT,
  lease_expiry_us INTEGER,
  UNIQUE (tenant, request_id)
);
)sql");
}

// The metadata lives in `jobs`; the large blobs in `job_data`, so that listing and polling
// never read them. auto_vacuum must be set before the first table exists.
constexpr const char* kSchemaRest = R"sql(
CREATE INDEX IF NOT EXISTS jobs_by_state ON jobs (state, seq);
CREATE INDEX IF NOT EXISTS jobs_by_end ON jobs (end_us) WHERE end_us IS NOT NULL;
CREATE INDEX IF NOT EXISTS jobs_by_tenant ON jobs (tenant, state, seq);
CREATE TABLE IF NOT EXISTS job_data (
  seq INTEGER PRIMARY KEY REFERENCES jobs (seq) ON DELETE CASCADE,
  scene BLOB NOT NULL,
  targets BLOB NOT NULL,
  result BLOB,
  solution BLOB
);
)sql";

constexpr const char* kColumns =
    "seq, id, state, request_id, fingerprint, scene_name, targets_summary, progress, "
    "error_code, error_message, create_us, start_us, end_us, attempts, crash_requeues, "
    "cancel_requested, tenant, lease_replica, lease_expiry_us";

constexpr const char* kTerminalStates = "('SUCCEEDED', 'FAILED', 'CANCELLED')";

std::string state_text(JobState state) { return Job::State_Name(state); }

std::optional<absl::Time> optional_time(const SqliteStatement& row, int column) {
  if (row.is_null(column)) return std::nullopt;
  return absl::FromUnixMicros(row.column_int64(column));
}

// A row selected with kColumns.
absl::StatusOr<JobRecord> read_record(const SqliteStatement& row) {
  JobRecord r;
  r.position = row.column_int64(0);
  r.id = row.column_bytes(1);
  if (!Job::State_Parse(row.column_bytes(2), &r.state)) {
    return absl::InternalError(absl::StrCat("job store: job ", r.id, " has an unknown state"));
  }
  r.request_id = row.column_bytes(3);
  r.fingerprint = row.column_bytes(4);
  r.scene_name = row.column_bytes(5);
  if (!r.targets_summary.ParseFromString(row.column_bytes(6))) {
    return absl::InternalError(absl::StrCat("job store: job ", r.id, " has a corrupt summary"));
  }
  if (!row.is_null(7)) {
    r.progress.emplace();
    if (!r.progress->ParseFromString(row.column_bytes(7))) {
      return absl::InternalError(absl::StrCat("job store: job ", r.id, " has corrupt progress"));
    }
  }
  const auto code = static_cast<absl::StatusCode>(row.column_int64(8));
  if (code != absl::StatusCode::kOk) r.error = absl::Status(code, row.column_bytes(9));
  r.create_time = absl::FromUnixMicros(row.column_int64(10));
  r.start_time = optional_time(row, 11);
  r.end_time = optional_time(row, 12);
  r.attempts = static_cast<int>(row.column_int64(13));
  r.crash_requeues = static_cast<int>(row.column_int64(14));
  r.cancel_requested = row.column_int64(15) != 0;
  r.tenant = row.column_bytes(16);
  r.lease_replica = row.column_bytes(17);
  r.lease_expiry = optional_time(row, 18);
  return r;
}

// The one-server guard is the database file's own lock: locking_mode=EXCLUSIVE, taken at
// once by BEGIN EXCLUSIVE and held until the connection closes. SQLite honours it in every
// process (a second server, the sqlite3 shell), it cannot be deleted like a side file, and
// the kernel drops it when the process dies. In WAL mode it also means no -shm file: the
// WAL index lives in this process's heap.
absl::Status hold_exclusive_lock(SqliteDatabase& db, const std::filesystem::path& path) {
  if (absl::Status s = db.exec("PRAGMA locking_mode = EXCLUSIVE"); !s.ok()) return s;
  absl::Status s = db.exec("BEGIN EXCLUSIVE");
  if (s.ok()) return db.exec("COMMIT");
  if (absl::IsUnavailable(s)) {  // SQLITE_BUSY: someone holds a lock on the file
    return absl::FailedPreconditionError(absl::StrCat(path.parent_path().string(),
                                                      " is in use by another luxbound-server (",
                                                      path.string(), " is locked)"));
  }
  return absl::FailedPreconditionError(absl::StrCat(path.string(), ": cannot lock: ", s.message()));
}

// Version 1 databases lack job_data.solution; CREATE TABLE IF NOT EXISTS does not add it.
absl::Status add_solution_column(SqliteDatabase& db) {
  absl::StatusOr<SqliteStatement> columns =
      db.prepare("SELECT 1 FROM pragma_table_info('job_data') WHERE name = 'solution'");
  if (!columns.ok()) return columns.status();
  absl::StatusOr<bool> found = columns->step();
  if (!found.ok()) return found.status();
  if (*found) return absl::OkStatus();
  return db.exec("ALTER TABLE job_data ADD COLUMN solution BLOB");
}

// Version 3 databases have no lease columns.
absl::Status add_lease_columns(SqliteDatabase& db) {
  absl::StatusOr<SqliteStatement> columns =
      db.prepare("SELECT 1 FROM pragma_table_info('jobs') WHERE name = 'lease_replica'");
  if (!columns.ok()) return columns.status();
  absl::StatusOr<bool> found = columns->step();
  if (!found.ok()) return found.status();
  if (*found) return absl::OkStatus();
  for (const char* sql : {"ALTER TABLE jobs ADD COLUMN lease_replica TEXT",
                          "ALTER TABLE jobs ADD COLUMN lease_expiry_us INTEGER"}) {
    if (absl::Status s = db.exec(sql); !s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::StatusOr<int64_t> single_int(SqliteDatabase& db, std::string_view sql) {
  absl::StatusOr<SqliteStatement> stmt = db.prepare(sql);
  if (!stmt.ok()) return stmt.status();
  absl::StatusOr<bool> row = stmt->step();
  if (!row.ok()) return row.status();
  return *row ? stmt->column_int64(0) : 0;
}

// Versions 1 and 2 have request_id UNIQUE across everyone and no tenant: SQLite cannot
// change a constraint in place, so the table is rebuilt (SQLite's documented 12-step
// procedure, with foreign keys off so that dropping the old table keeps job_data). Every
// existing job belongs to the single tenant ''.
absl::Status add_tenants(SqliteDatabase& db) {
  if (absl::Status s = db.exec("PRAGMA foreign_keys = OFF"); !s.ok()) return s;
  absl::StatusOr<SqliteTransaction> txn = SqliteTransaction::begin(db);
  if (!txn.ok()) return txn.status();
  const std::string copy = absl::StrCat(
      "INSERT INTO jobs_v3 (seq, id, tenant, state, request_id, fingerprint, scene_name, "
      "targets_summary, progress, error_code, error_message, create_us, start_us, end_us, "
      "attempts, crash_requeues, cancel_requested, stored_bytes) "
      "SELECT seq, id, '', state, request_id, fingerprint, scene_name, targets_summary, "
      "progress, error_code, error_message, create_us, start_us, end_us, attempts, "
      "crash_requeues, cancel_requested, "
      "COALESCE((SELECT length(scene) + length(targets) + COALESCE(length(result), 0) + "
      "COALESCE(length(solution), 0) FROM job_data d WHERE d.seq = jobs.seq), 0) FROM jobs");
  for (const std::string& sql : {jobs_table("jobs_v3"), copy, std::string("DROP TABLE jobs"),
                                 std::string("ALTER TABLE jobs_v3 RENAME TO jobs")}) {
    if (absl::Status s = db.exec(sql.c_str()); !s.ok()) return s;
  }
  absl::StatusOr<int64_t> broken = single_int(db, "SELECT COUNT(*) FROM pragma_foreign_key_check");
  if (!broken.ok()) return broken.status();
  if (*broken != 0) {
    return absl::InternalError("job store: the tenant migration broke foreign keys; rolled back");
  }
  return txn->commit();
}

absl::Status configure(SqliteDatabase& db) {
  // WAL: readers do not block the writer. synchronous=FULL: a commit is on disk before
  // it returns, so an acknowledged job survives power loss too, not only kill -9.
  for (const char* pragma :
       {"PRAGMA journal_mode = WAL", "PRAGMA synchronous = FULL", "PRAGMA busy_timeout = 10000"}) {
    if (absl::Status s = db.exec(pragma); !s.ok()) return s;
  }
  absl::StatusOr<int64_t> current = single_int(db, "PRAGMA user_version");
  if (!current.ok()) return current.status();
  if (*current > kSchemaVersion) {
    return absl::FailedPreconditionError(absl::StrCat(
        "job store schema version ", *current, " is newer than this server's ", kSchemaVersion));
  }
  // auto_vacuum takes effect only before the first table exists (a no-op later).
  if (absl::Status s = db.exec("PRAGMA auto_vacuum = INCREMENTAL"); !s.ok()) return s;
  if (*current > 0 && *current < 3) {
    if (absl::Status s = add_solution_column(db); !s.ok()) return s;
    if (absl::Status s = add_tenants(db); !s.ok()) return s;
  }
  if (absl::Status s = db.exec(jobs_table("jobs").c_str()); !s.ok()) return s;
  if (absl::Status s = db.exec(kSchemaRest); !s.ok()) return s;
  if (absl::Status s = add_solution_column(db); !s.ok()) return s;
  if (absl::Status s = add_lease_columns(db); !s.ok()) return s;
  if (absl::Status s = db.exec("PRAGMA foreign_keys = ON"); !s.ok()) return s;
  if (absl::Status s =
          db.exec(absl::StrCat("PRAGMA application_id = ", kJobStoreApplicationId).c_str());
      !s.ok()) {
    return s;
  }
  return db.exec(absl::StrCat("PRAGMA user_version = ", kSchemaVersion).c_str());
}

absl::Status fsync_path(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return absl::ErrnoToStatus(errno, absl::StrCat(path.string(), ": cannot open"));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) return absl::ErrnoToStatus(err, absl::StrCat(path.string(), ": cannot fsync"));
  return absl::OkStatus();
}

// A new store is built whole under a temporary name and linked into place, so that a crash
// while creating it never leaves a half-made (or 0-byte) jobs.sqlite3 behind; check_store_file
// can then refuse every empty file. link() does not replace: of two servers starting on an
// empty directory at once, the second one opens the first one's store (and meets its lock).
absl::Status create_store(const std::filesystem::path& path) {
  const std::filesystem::path building =
      path.parent_path() / absl::StrCat(path.filename().string(), ".new-", ::getpid());
  std::error_code ec;
  std::filesystem::remove(building, ec);
  absl::Status s = [&]() -> absl::Status {
    absl::StatusOr<SqliteDatabase> db = SqliteDatabase::open(building.string());
    if (!db.ok()) return db.status();
    return configure(*db);
  }();
  if (s.ok()) s = fsync_path(building, O_RDONLY);
  if (s.ok() && ::link(building.c_str(), path.c_str()) != 0 && errno != EEXIST) {
    s = absl::ErrnoToStatus(errno, absl::StrCat(path.string(), ": cannot create"));
  }
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
    std::filesystem::remove(building.string() + suffix, ec);
  }
  if (s.ok()) s = fsync_path(path.parent_path(), O_RDONLY | O_DIRECTORY);
  return s;
}

}  // namespace

absl::StatusOr<std::unique_ptr<SqliteJobStore>> SqliteJobStore::open(
    const std::filesystem::path& data_dir) {
  std::error_code ec;
  std::filesystem::create_directories(data_dir, ec);
  if (ec) {
    return absl::ErrnoToStatus(ec.value(),
                               absl::StrCat(data_dir.string(), ": cannot create: ", ec.message()));
  }
  const std::filesystem::path path = data_dir / "jobs.sqlite3";
  if (!std::filesystem::exists(path, ec)) {
    if (absl::Status s = create_store(path); !s.ok()) return s;
  }
  if (absl::Status s = check_store_file(path); !s.ok()) return s;
  absl::StatusOr<SqliteDatabase> db = SqliteDatabase::open(path.string());
  if (!db.ok()) return db.status();
  for (auto step : {hold_exclusive_lock, check_store_identity, check_store_integrity}) {
    if (absl::Status s = step(*db, path); !s.ok()) return s;
  }
  if (absl::Status s = configure(*db); !s.ok()) return s;
  if (absl::Status s = check_store_columns(*db, path); !s.ok()) return s;
  // We hold the file's exclusive lock, so whoever held the leases in it is gone: expire them
  // all, and the first requeue_expired re-queues those jobs at once (no wait for the expiry).
  if (absl::Status s = db->exec("UPDATE jobs SET lease_expiry_us = NULL WHERE state = 'RUNNING'");
      !s.ok()) {
    return s;
  }
  return std::unique_ptr<SqliteJobStore>(new SqliteJobStore(*std::move(db)));
}

SqliteJobStore::~SqliteJobStore() = default;

absl::StatusOr<JobRecord> SqliteJobStore::get_locked(std::string_view id) {
  absl::StatusOr<SqliteStatement> stmt =
      db_.prepare(absl::StrCat("SELECT ", kColumns, " FROM jobs WHERE id = ?1"));
  if (!stmt.ok()) return stmt.status();
  stmt->bind_text(1, id);
  absl::StatusOr<bool> row = stmt->step();
  if (!row.ok()) return row.status();
  if (!*row) return job_not_found(id);
  return read_record(*stmt);
}

absl::Status SqliteJobStore::durable_locked(bool full) {
  if (full == full_sync_) return absl::OkStatus();
  absl::Status s = db_.exec(full ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL");
  if (s.ok()) full_sync_ = full;
  return s;
}

absl::Status SqliteJobStore::admit_locked(std::string_view tenant, const Admission& admission,
                                          int64_t new_bytes) {
  if (admission.max_active_jobs > 0) {
    absl::StatusOr<SqliteStatement> count = db_.prepare(
        "SELECT COUNT(*) FROM jobs WHERE tenant = ?1 AND state IN ('QUEUED', 'RUNNING')");
    if (!count.ok()) return count.status();
    count->bind_text(1, tenant);
    absl::StatusOr<bool> row = count->step();
    if (!row.ok()) return row.status();
    const int64_t active = *row ? count->column_int64(0) : 0;
    if (active >= admission.max_active_jobs) {
      return absl::ResourceExhaustedError(absl::StrCat(
          "quota tenant-max-active-jobs = ", admission.max_active_jobs, " reached: ", active,
          " jobs are QUEUED or RUNNING; wait for them to finish or cancel some"));
    }
  }
  if (admission.max_stored_bytes > 0) {
    absl::StatusOr<SqliteStatement> sum =
        db_.prepare("SELECT COALESCE(SUM(stored_bytes), 0) FROM jobs WHERE tenant = ?1");
    if (!sum.ok()) return sum.status();
    sum->bind_text(1, tenant);
    absl::StatusOr<bool> row = sum->step();
    if (!row.ok()) return row.status();
    const int64_t stored = *row ? sum->column_int64(0) : 0;
    if (stored + new_bytes > admission.max_stored_bytes) {
      return absl::ResourceExhaustedError(absl::StrCat(
          "quota tenant-max-stored-bytes = ", admission.max_stored_bytes, " reached: ", stored,
          " bytes are stored and this job needs ", new_bytes, "; delete finished jobs"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<CreatedJob> SqliteJobStore::create(const NewJob& job) {
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(true); !s.ok()) return s;
  absl::StatusOr<SqliteTransaction> txn = SqliteTransaction::begin(db_);
  if (!txn.ok()) return txn.status();
  if (!job.request_id.empty()) {
    absl::StatusOr<SqliteStatement> find = db_.prepare(
        absl::StrCat("SELECT ", kColumns, " FROM jobs WHERE tenant = ?1 AND request_id = ?2"));
    if (!find.ok()) return find.status();
    find->bind_text(1, job.tenant);
    find->bind_text(2, job.request_id);
    absl::StatusOr<bool> row = find->step();
    if (!row.ok()) return row.status();
    if (*row) {
      absl::StatusOr<JobRecord> earlier = read_record(*find);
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
  if (absl::Status s = admit_locked(job.tenant, job.admission, input_bytes); !s.ok()) return s;
  std::string summary;
  job.targets_summary.SerializeToString(&summary);
  JobRecord record;
  absl::Status inserted = absl::InternalError("job store: no id left to try");
  for (int attempt = 0; attempt < 8; ++attempt) {  // a 64-bit id collides ~never
    record.id = new_job_id();
    absl::StatusOr<SqliteStatement> insert = db_.prepare(
        "INSERT INTO jobs (id, state, request_id, fingerprint, scene_name, targets_summary, "
        "create_us, tenant, stored_bytes) VALUES (?1, 'QUEUED', ?2, ?3, ?4, ?5, ?6, ?7, ?8) "
        "RETURNING seq");
    if (!insert.ok()) return insert.status();
    insert->bind_text(1, record.id);
    insert->bind_text_or_null(2, job.request_id);
    insert->bind_text(3, job.fingerprint);
    insert->bind_text(4, job.scene_name);
    insert->bind_blob(5, summary);
    insert->bind_int64(6, absl::ToUnixMicros(job.create_time));
    insert->bind_text(7, job.tenant);
    insert->bind_int64(8, input_bytes);
    absl::StatusOr<bool> row = insert->step();
    if (row.ok() && *row) {
      record.position = insert->column_int64(0);
      inserted = insert->run();
      break;
    }
    inserted = row.ok() ? absl::InternalError("job store: INSERT returned no row") : row.status();
    if (!absl::IsAlreadyExists(inserted)) break;
  }
  if (!inserted.ok()) return inserted;
  absl::StatusOr<SqliteStatement> data =
      db_.prepare("INSERT INTO job_data (seq, scene, targets) VALUES (?1, ?2, ?3)");
  if (!data.ok()) return data.status();
  data->bind_int64(1, record.position);
  data->bind_blob(2, job.input.scene);
  data->bind_blob(3, job.input.targets);
  if (absl::Status s = data->run(); !s.ok()) return s;
  if (absl::Status s = txn->commit(); !s.ok()) return s;

  record.state = Job::QUEUED;
  record.tenant = job.tenant;
  record.request_id = job.request_id;
  record.fingerprint = job.fingerprint;
  record.scene_name = job.scene_name;
  record.targets_summary = job.targets_summary;
  record.create_time = absl::FromUnixMicros(absl::ToUnixMicros(job.create_time));  // as stored
  return CreatedJob{std::move(record), true};
}

absl::StatusOr<JobRecord> SqliteJobStore::get(std::string_view id) {
  std::lock_guard lock(mu_);
  return get_locked(id);
}

absl::StatusOr<JobInput> SqliteJobStore::get_input(std::string_view id) {
  std::lock_guard lock(mu_);
  absl::StatusOr<SqliteStatement> stmt = db_.prepare(
      "SELECT d.scene, d.targets FROM jobs j JOIN job_data d ON d.seq = j.seq WHERE j.id = ?1");
  if (!stmt.ok()) return stmt.status();
  stmt->bind_text(1, id);
  absl::StatusOr<bool> row = stmt->step();
  if (!row.ok()) return row.status();
  if (!*row) return job_not_found(id);
  return JobInput{stmt->column_bytes(0), stmt->column_bytes(1)};
}

absl::StatusOr<std::optional<std::string>> SqliteJobStore::succeeded_job_data(
    std::string_view id, std::string_view column, std::string_view why) {
  std::lock_guard lock(mu_);
  absl::StatusOr<SqliteStatement> stmt =
      db_.prepare(absl::StrCat("SELECT j.state, d.", std::string(column),
                               " FROM jobs j JOIN job_data d ON d.seq = j.seq WHERE j.id = ?1"));
  if (!stmt.ok()) return stmt.status();
  stmt->bind_text(1, id);
  absl::StatusOr<bool> row = stmt->step();
  if (!row.ok()) return row.status();
  if (!*row) return job_not_found(id);
  JobState state = Job::STATE_UNSPECIFIED;
  Job::State_Parse(stmt->column_bytes(0), &state);
  if (state != Job::SUCCEEDED) return wrong_state(id, state, why);
  if (stmt->is_null(1)) return std::nullopt;
  return stmt->column_bytes(1);
}

absl::StatusOr<std::string> SqliteJobStore::get_result(std::string_view id) {
  return result_of(succeeded_job_data(id, "result", "a result exists once it has SUCCEEDED"));
}

absl::StatusOr<std::string> SqliteJobStore::get_solution(std::string_view id) {
  return solution_of(id, succeeded_job_data(id, "solution", "maps exist once it has SUCCEEDED"));
}

absl::StatusOr<JobPage> SqliteJobStore::list(const ListQuery& query) {
  std::string sql = absl::StrCat("SELECT ", kColumns, " FROM jobs WHERE seq > ?1 AND tenant = ?3");
  if (!query.states.empty()) {
    std::vector<std::string> placeholders;
    for (size_t i = 0; i < query.states.size(); ++i)
      placeholders.push_back(absl::StrCat("?", i + 4));
    absl::StrAppend(&sql, " AND state IN (", absl::StrJoin(placeholders, ", "), ")");
  }
  absl::StrAppend(&sql, " ORDER BY seq LIMIT ?2");
  std::lock_guard lock(mu_);
  absl::StatusOr<SqliteStatement> stmt = db_.prepare(sql);
  if (!stmt.ok()) return stmt.status();
  stmt->bind_int64(1, query.after_position);
  stmt->bind_int64(2, int64_t{query.limit} + 1);  // one more tells whether a next page exists
  stmt->bind_text(3, query.tenant);
  for (size_t i = 0; i < query.states.size(); ++i) {
    stmt->bind_text(static_cast<int>(i) + 4, state_text(query.states[i]));
  }
  JobPage page;
  for (;;) {
    absl::StatusOr<bool> row = stmt->step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    if (static_cast<int>(page.jobs.size()) == query.limit) {
      page.next_position = page.jobs.back().position;
      break;
    }
    absl::StatusOr<JobRecord> record = read_record(*stmt);
    if (!record.ok()) return record.status();
    page.jobs.push_back(*std::move(record));
  }
  return page;
}

absl::StatusOr<std::optional<ClaimedJob>> SqliteJobStore::claim_next(absl::Time now,
                                                                     std::string_view replica,
                                                                     absl::Time lease_expiry) {
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(false); !s.ok()) return s;
  absl::StatusOr<SqliteTransaction> txn = SqliteTransaction::begin(db_);
  if (!txn.ok()) return txn.status();
  absl::StatusOr<SqliteStatement> claim = db_.prepare(
      absl::StrCat("UPDATE jobs SET state = 'RUNNING', start_us = ?1, attempts = attempts + 1, "
                   "lease_replica = ?2, lease_expiry_us = ?3 "
                   "WHERE seq = (SELECT seq FROM jobs WHERE state = 'QUEUED' ORDER BY seq LIMIT 1) "
                   "RETURNING ",
                   kColumns));
  if (!claim.ok()) return claim.status();
  claim->bind_int64(1, absl::ToUnixMicros(now));
  claim->bind_text(2, replica);
  claim->bind_int64(3, absl::ToUnixMicros(lease_expiry));
  absl::StatusOr<bool> row = claim->step();
  if (!row.ok()) return row.status();
  if (!*row) return std::nullopt;  // the transaction rolls back: nothing changed
  absl::StatusOr<JobRecord> job = read_record(*claim);
  if (!job.ok()) return job.status();
  if (absl::Status s = claim->run(); !s.ok()) return s;
  absl::StatusOr<SqliteStatement> data =
      db_.prepare("SELECT scene, targets FROM job_data WHERE seq = ?1");
  if (!data.ok()) return data.status();
  data->bind_int64(1, job->position);
  absl::StatusOr<bool> data_row = data->step();
  if (!data_row.ok()) return data_row.status();
  if (!*data_row) {
    return absl::InternalError(absl::StrCat("job store: ", job_name(job->id), " has no input"));
  }
  ClaimedJob claimed{*std::move(job), JobInput{data->column_bytes(0), data->column_bytes(1)}};
  if (absl::Status s = txn->commit(); !s.ok()) return s;
  return claimed;
}

absl::StatusOr<LeaseRenewal> SqliteJobStore::renew_lease(
    std::string_view id, const RunLease& run, absl::Time lease_expiry,
    const std::optional<luxbound::v1::JobProgress>& progress) {
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(false); !s.ok()) return s;
  absl::StatusOr<SqliteStatement> stmt = db_.prepare(
      "UPDATE jobs SET lease_expiry_us = ?1, progress = COALESCE(?2, progress) "
      "WHERE id = ?3 AND state = 'RUNNING' AND lease_replica = ?4 AND attempts = ?5 "
      "RETURNING cancel_requested");
  if (!stmt.ok()) return stmt.status();
  stmt->bind_int64(1, absl::ToUnixMicros(lease_expiry));
  if (progress) {
    stmt->bind_blob(2, progress->SerializeAsString());
  } else {
    stmt->bind_null(2);
  }
  stmt->bind_text(3, id);
  stmt->bind_text(4, run.replica);
  stmt->bind_int64(5, run.attempt);
  absl::StatusOr<bool> row = stmt->step();
  if (!row.ok()) return row.status();
  if (!*row) return LeaseRenewal{};
  LeaseRenewal renewal{true, stmt->column_int64(0) != 0};
  if (absl::Status s = stmt->run(); !s.ok()) return s;
  return renewal;
}

absl::Status SqliteJobStore::finish(std::string_view id, const RunLease& run,
                                    const JobOutcome& outcome) {
  if (!is_terminal(outcome.state)) {
    return absl::InvalidArgumentError("job store: finish needs a terminal state");
  }
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(true); !s.ok()) return s;
  absl::StatusOr<SqliteTransaction> txn = SqliteTransaction::begin(db_);
  if (!txn.ok()) return txn.status();
  absl::StatusOr<SqliteStatement> stmt = db_.prepare(
      "UPDATE jobs SET state = ?1, progress = COALESCE(?2, progress), error_code = ?3, "
      "error_message = ?4, end_us = ?5, stored_bytes = stored_bytes + ?7, "
      "lease_replica = NULL, lease_expiry_us = NULL "
      "WHERE id = ?6 AND state = 'RUNNING' AND lease_replica = ?8 AND attempts = ?9 "
      "RETURNING seq");
  if (!stmt.ok()) return stmt.status();
  stmt->bind_text(1, state_text(outcome.state));
  if (outcome.progress) {
    stmt->bind_blob(2, outcome.progress->SerializeAsString());
  } else {
    stmt->bind_null(2);
  }
  const bool failed = outcome.state == Job::FAILED;
  stmt->bind_int64(3, failed ? static_cast<int64_t>(outcome.error.code()) : 0);
  stmt->bind_text(4, failed ? std::string(outcome.error.message()) : std::string());
  stmt->bind_int64(5, absl::ToUnixMicros(outcome.end_time));
  stmt->bind_text(6, id);
  stmt->bind_int64(7, outcome.state == Job::SUCCEEDED
                          ? static_cast<int64_t>(outcome.result.size() + outcome.solution.size())
                          : 0);
  stmt->bind_text(8, run.replica);
  stmt->bind_int64(9, run.attempt);
  absl::StatusOr<bool> row = stmt->step();
  if (!row.ok()) return row.status();
  if (!*row) {
    absl::StatusOr<JobRecord> job = get_locked(id);
    if (!job.ok()) return job.status();
    return lease_lost(*job, run);
  }
  const int64_t seq = stmt->column_int64(0);
  if (absl::Status s = stmt->run(); !s.ok()) return s;
  if (outcome.state == Job::SUCCEEDED) {
    absl::StatusOr<SqliteStatement> result =
        db_.prepare("UPDATE job_data SET result = ?1, solution = ?2 WHERE seq = ?3");
    if (!result.ok()) return result.status();
    result->bind_blob(1, outcome.result);
    result->bind_blob(2, outcome.solution);
    result->bind_int64(3, seq);
    if (absl::Status s = result->run(); !s.ok()) return s;
  }
  return txn->commit();
}

absl::Status SqliteJobStore::requeue(std::string_view id, const RunLease& run) {
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(true); !s.ok()) return s;
  absl::StatusOr<SqliteStatement> stmt = db_.prepare(
      "UPDATE jobs SET state = 'QUEUED', lease_replica = NULL, lease_expiry_us = NULL "
      "WHERE id = ?1 AND state = 'RUNNING' AND lease_replica = ?2 AND attempts = ?3");
  if (!stmt.ok()) return stmt.status();
  stmt->bind_text(1, id);
  stmt->bind_text(2, run.replica);
  stmt->bind_int64(3, run.attempt);
  if (absl::Status s = stmt->run(); !s.ok()) return s;
  if (db_.changes() == 1) return absl::OkStatus();
  absl::StatusOr<JobRecord> job = get_locked(id);
  if (!job.ok()) return job.status();
  return lease_lost(*job, run);
}

absl::StatusOr<JobRecord> SqliteJobStore::request_cancel(std::string_view id, absl::Time now) {
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(true); !s.ok()) return s;
  absl::StatusOr<SqliteTransaction> txn = SqliteTransaction::begin(db_);
  if (!txn.ok()) return txn.status();
  absl::StatusOr<JobRecord> job = get_locked(id);
  if (!job.ok()) return job.status();
  const char* sql = nullptr;
  switch (job->state) {
    case Job::QUEUED:
      sql = "UPDATE jobs SET state = 'CANCELLED', end_us = ?1 WHERE id = ?2";
      break;
    case Job::RUNNING:
      sql = "UPDATE jobs SET cancel_requested = 1 WHERE id = ?2";
      break;
    case Job::CANCELLED:
      return job;
    default:
      return wrong_state(id, job->state, "only a QUEUED or RUNNING job can be cancelled");
  }
  absl::StatusOr<SqliteStatement> stmt = db_.prepare(sql);
  if (!stmt.ok()) return stmt.status();
  stmt->bind_int64(1, absl::ToUnixMicros(now));
  stmt->bind_text(2, id);
  if (absl::Status s = stmt->run(); !s.ok()) return s;
  absl::StatusOr<JobRecord> after = get_locked(id);
  if (!after.ok()) return after.status();
  if (absl::Status s = txn->commit(); !s.ok()) return s;
  return after;
}

absl::Status SqliteJobStore::remove(std::string_view id) {
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(true); !s.ok()) return s;
  absl::StatusOr<SqliteTransaction> txn = SqliteTransaction::begin(db_);
  if (!txn.ok()) return txn.status();
  absl::StatusOr<JobRecord> job = get_locked(id);
  if (!job.ok()) return job.status();
  if (!is_terminal(job->state)) {
    return wrong_state(id, job->state, "cancel it before deleting it");
  }
  for (const char* sql :
       {"DELETE FROM job_data WHERE seq = ?1", "DELETE FROM jobs WHERE seq = ?1"}) {
    absl::StatusOr<SqliteStatement> stmt = db_.prepare(sql);
    if (!stmt.ok()) return stmt.status();
    stmt->bind_int64(1, job->position);
    if (absl::Status s = stmt->run(); !s.ok()) return s;
  }
  return txn->commit();
}

absl::StatusOr<int64_t> SqliteJobStore::remove_finished_before(absl::Time cutoff) {
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(true); !s.ok()) return s;
  int64_t removed = 0;
  {
    absl::StatusOr<SqliteTransaction> txn = SqliteTransaction::begin(db_);
    if (!txn.ok()) return txn.status();
    const std::string old_jobs =
        absl::StrCat("SELECT seq FROM jobs WHERE state IN ", kTerminalStates, " AND end_us < ?1");
    for (const std::string& sql :
         {absl::StrCat("DELETE FROM job_data WHERE seq IN (", old_jobs, ")"),
          absl::StrCat("DELETE FROM jobs WHERE seq IN (", old_jobs, ")")}) {
      absl::StatusOr<SqliteStatement> stmt = db_.prepare(sql);
      if (!stmt.ok()) return stmt.status();
      stmt->bind_int64(1, absl::ToUnixMicros(cutoff));
      if (absl::Status s = stmt->run(); !s.ok()) return s;
      removed = db_.changes();
    }
    if (absl::Status s = txn->commit(); !s.ok()) return s;
  }
  // Give the freed pages of deleted scenes and results back to the file system.
  if (removed > 0) {
    if (absl::Status s = db_.exec("PRAGMA incremental_vacuum"); !s.ok()) return s;
  }
  return removed;
}

absl::StatusOr<Recovery> SqliteJobStore::requeue_expired(absl::Time now, int max_crash_requeues) {
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(true); !s.ok()) return s;
  absl::StatusOr<SqliteTransaction> txn = SqliteTransaction::begin(db_);
  if (!txn.ok()) return txn.status();
  absl::StatusOr<SqliteStatement> running = db_.prepare(
      "SELECT id, cancel_requested, crash_requeues FROM jobs WHERE state = 'RUNNING' "
      "AND (lease_expiry_us IS NULL OR lease_expiry_us < ?1) ORDER BY seq");
  if (!running.ok()) return running.status();
  running->bind_int64(1, absl::ToUnixMicros(now));
  struct Found {
    std::string id;
    bool cancel_requested;
    int64_t crash_requeues;
  };
  std::vector<Found> found;
  for (;;) {
    absl::StatusOr<bool> row = running->step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    found.push_back(
        {running->column_bytes(0), running->column_int64(1) != 0, running->column_int64(2)});
  }
  Recovery recovery;
  for (const Found& job : found) {
    absl::StatusOr<SqliteStatement> stmt = absl::InternalError("unset");
    if (job.cancel_requested) {
      stmt = db_.prepare(
          "UPDATE jobs SET state = 'CANCELLED', end_us = ?1, lease_replica = NULL, "
          "lease_expiry_us = NULL WHERE id = ?2");
      recovery.cancelled.push_back(job.id);
    } else if (job.crash_requeues >= max_crash_requeues) {
      stmt = db_.prepare(
          "UPDATE jobs SET state = 'FAILED', end_us = ?1, error_code = ?3, error_message = ?4, "
          "lease_replica = NULL, lease_expiry_us = NULL WHERE id = ?2");
      recovery.failed.push_back(job.id);
    } else {
      stmt = db_.prepare(
          "UPDATE jobs SET state = 'QUEUED', crash_requeues = crash_requeues + 1, "
          "lease_replica = NULL, lease_expiry_us = NULL WHERE id = ?2");
      recovery.requeued.push_back(job.id);
    }
    if (!stmt.ok()) return stmt.status();
    stmt->bind_int64(1, absl::ToUnixMicros(now));
    stmt->bind_text(2, job.id);
    if (job.crash_requeues >= max_crash_requeues && !job.cancel_requested) {
      stmt->bind_int64(3, static_cast<int64_t>(absl::StatusCode::kAborted));
      stmt->bind_text(4, absl::StrCat("the server running this job stopped (its lease expired) ",
                                      job.crash_requeues + 1, " times; it is not re-queued again"));
    }
    if (absl::Status s = stmt->run(); !s.ok()) return s;
  }
  if (absl::Status s = txn->commit(); !s.ok()) return s;
  return recovery;
}

absl::Status SqliteJobStore::probe_write() {
  std::lock_guard lock(mu_);
  if (absl::Status s = durable_locked(true); !s.ok()) return s;
  // Rewrites the header page with the same version: one WAL frame and an fsync.
  absl::StatusOr<SqliteTransaction> txn = SqliteTransaction::begin(db_);
  if (!txn.ok()) return txn.status();
  if (absl::Status s = db_.exec(absl::StrCat("PRAGMA user_version = ", kSchemaVersion).c_str());
      !s.ok()) {
    return s;
  }
  return txn->commit();
}

absl::Status SqliteJobStore::limit_growth_for_testing(std::optional<int64_t> pages) {
  std::lock_guard lock(mu_);
  absl::StatusOr<int64_t> count = single_int(db_, "PRAGMA page_count");
  if (!count.ok()) return count.status();
  const int64_t limit = pages ? *count + *pages : int64_t{4294967294};  // SQLite's largest
  return db_.exec(absl::StrCat("PRAGMA max_page_count = ", limit).c_str());
}

}  // namespace luxbound::service

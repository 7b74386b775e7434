#include "server/service/sqlite_database.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace luxbound::service {

absl::Status sqlite_status(int code, std::string_view message) {
  const std::string text = std::string(message);
  switch (code & 0xff) {  // the primary code of an extended one
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return absl::UnavailableError(text);
    case SQLITE_CONSTRAINT:
      return absl::AlreadyExistsError(text);
    case SQLITE_FULL:   // no space left (ENOSPC) or max_page_count reached
    case SQLITE_IOERR:  // a failed read, write or fsync (EFBIG, EIO, ...)
      return absl::UnavailableError(text);
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
      return absl::DataLossError(text);
    default:
      return absl::InternalError(text);
  }
}

void SqliteStatement::bind_int64(int index, int64_t value) {
  sqlite3_bind_int64(stmt_.get(), index, value);
}

void SqliteStatement::bind_text_or_null(int index, std::string_view value) {
  if (value.empty()) {
    bind_null(index);
  } else {
    bind_text(index, value);
  }
}

void SqliteStatement::bind_text(int index, std::string_view value) {
  sqlite3_bind_text64(stmt_.get(), index, value.data(), value.size(), SQLITE_TRANSIENT,
                      SQLITE_UTF8);
}

void SqliteStatement::bind_blob(int index, std::string_view value) {
  // A zero-length blob with a null pointer would bind NULL; "" keeps it a blob.
  sqlite3_bind_blob64(stmt_.get(), index, value.empty() ? "" : value.data(), value.size(),
                      SQLITE_TRANSIENT);
}

void SqliteStatement::bind_null(int index) { sqlite3_bind_null(stmt_.get(), index); }

absl::StatusOr<bool> SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3* db = sqlite3_db_handle(stmt_.get());
  return sqlite_status(rc, absl::StrCat("sqlite: ", sqlite3_errmsg(db)));
}

absl::Status SqliteStatement::run() {
  for (;;) {
    absl::StatusOr<bool> row = step();
    if (!row.ok()) return row.status();
    if (!*row) return absl::OkStatus();
  }
}

bool SqliteStatement::is_null(int column) const {
  return sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL;
}

int64_t SqliteStatement::column_int64(int column) const {
  return sqlite3_column_int64(stmt_.get(), column);
}

std::string SqliteStatement::column_bytes(int column) const {
  const void* data = sqlite3_column_blob(stmt_.get(), column);
  const int size = sqlite3_column_bytes(stmt_.get(), column);
  if (data == nullptr || size <= 0) return {};
  return std::string(static_cast<const char*>(data), static_cast<size_t>(size));
}

absl::StatusOr<SqliteDatabase> SqliteDatabase::open(const std::string& path) {
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  SqliteDatabase db(raw);  // closes `raw` on every path, even when open failed
  if (rc != SQLITE_OK) {
    return sqlite_status(
        rc, absl::StrCat(path, ": cannot open: ", raw ? sqlite3_errmsg(raw) : sqlite3_errstr(rc)));
  }
  sqlite3_extended_result_codes(raw, 1);
  return db;
}

absl::Status SqliteDatabase::exec(const char* sql) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_.get(), sql, nullptr, nullptr, &message);
  if (rc == SQLITE_OK) return absl::OkStatus();
  absl::Status status =
      sqlite_status(rc, absl::StrCat("sqlite: ", message ? message : sqlite3_errstr(rc)));
  sqlite3_free(message);
  return status;
}

absl::StatusOr<SqliteStatement> SqliteDatabase::prepare(std::string_view sql) {
  sqlite3_stmt* stmt = nullptr;
  const int rc =
      sqlite3_prepare_v2(db_.get(), sql.data(), static_cast<int>(sql.size()), &stmt, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(stmt);
    return sqlite_status(
        rc, absl::StrCat("sqlite: ", sqlite3_errmsg(db_.get()), " in \"", std::string(sql), "\""));
  }
  return SqliteStatement(stmt);
}

int64_t SqliteDatabase::changes() const { return sqlite3_changes64(db_.get()); }

absl::StatusOr<SqliteTransaction> SqliteTransaction::begin(SqliteDatabase& db) {
  if (absl::Status s = db.exec("BEGIN IMMEDIATE"); !s.ok()) return s;
  return SqliteTransaction(&db);
}

SqliteTransaction::SqliteTransaction(SqliteTransaction&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)) {}

SqliteTransaction::~SqliteTransaction() {
  if (db_ != nullptr) db_->exec("ROLLBACK").IgnoreError();
}

absl::Status SqliteTransaction::commit() {
  absl::Status s = db_->exec("COMMIT");
  if (s.ok()) db_ = nullptr;
  return s;
}

}  // namespace luxbound::service

// A thin RAII layer over the SQLite C API: a connection, prepared statements and
// transactions, with errors as absl::Status. Not thread-safe: the owner serialises access.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace luxbound::service {

// A prepared statement. Bind indices and column indices as SQLite counts them (bind from
// 1, columns from 0).
class SqliteStatement {
 public:
  explicit SqliteStatement(sqlite3_stmt* stmt) : stmt_(stmt) {}

  void bind_int64(int index, int64_t value);
  // Binds SQL NULL for an empty `value`.
  void bind_text_or_null(int index, std::string_view value);
  void bind_text(int index, std::string_view value);
  void bind_blob(int index, std::string_view value);
  void bind_null(int index);

  // One step: true if it produced a row, false when done.
  absl::StatusOr<bool> step();
  // Steps to the end, ignoring rows.
  absl::Status run();

  bool is_null(int column) const;
  int64_t column_int64(int column) const;
  // TEXT or BLOB content as bytes (empty for NULL).
  std::string column_bytes(int column) const;

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* stmt) const { sqlite3_finalize(stmt); }
  };
  std::unique_ptr<sqlite3_stmt, Finalizer> stmt_;
};

class SqliteDatabase {
 public:
  // Opens (creating if missing) the database file.
  static absl::StatusOr<SqliteDatabase> open(const std::string& path);

  absl::Status exec(const char* sql);
  absl::StatusOr<SqliteStatement> prepare(std::string_view sql);
  // Rows changed by the last INSERT, UPDATE or DELETE.
  int64_t changes() const;

 private:
  struct Closer {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
  };
  explicit SqliteDatabase(sqlite3* db) : db_(db) {}
  std::unique_ptr<sqlite3, Closer> db_;
};

// BEGIN IMMEDIATE on construction (taking the write lock at once, so that concurrent
// writers wait in the busy handler rather than fail on upgrade); ROLLBACK on destruction
// unless commit() succeeded.
class SqliteTransaction {
 public:
  static absl::StatusOr<SqliteTransaction> begin(SqliteDatabase& db);
  SqliteTransaction(SqliteTransaction&& other) noexcept;
  SqliteTransaction& operator=(SqliteTransaction&&) = delete;
  ~SqliteTransaction();

  absl::Status commit();

 private:
  explicit SqliteTransaction(SqliteDatabase* db) : db_(db) {}
  SqliteDatabase* db_;  // null once committed or moved from
};

// A status for a SQLite result code: BUSY, LOCKED, FULL and IOERR are UNAVAILABLE
// (retryable: a lock, a full disk, a failed write), CONSTRAINT is ALREADY_EXISTS, CORRUPT and
// NOTADB are DATA_LOSS, anything else INTERNAL.
absl::Status sqlite_status(int code, std::string_view message);

}  // namespace luxbound::service

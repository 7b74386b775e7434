#include "server/service/store_integrity.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace luxbound::service {
namespace {

constexpr std::string_view kSqliteMagic("SQLite format 3\0", 16);

constexpr const char* kWhatToDo =
    "luxbound-server does not start on it; restore it from a backup, or move it (with any "
    "-wal file beside it) out of the data directory to start with an empty store";

absl::Status refuse(const std::filesystem::path& path, std::string_view problem) {
  return absl::FailedPreconditionError(
      absl::StrCat(path.string(), ": ", std::string(problem), "; ", kWhatToDo));
}

absl::StatusOr<std::vector<std::string>> text_rows(SqliteDatabase& db, std::string_view sql) {
  absl::StatusOr<SqliteStatement> stmt = db.prepare(sql);
  if (!stmt.ok()) return stmt.status();
  std::vector<std::string> rows;
  for (;;) {
    absl::StatusOr<bool> row = stmt->step();
    if (!row.ok()) return row.status();
    if (!*row) return rows;
    rows.push_back(stmt->column_bytes(0));
  }
}

absl::StatusOr<int64_t> pragma_int(SqliteDatabase& db, std::string_view pragma) {
  absl::StatusOr<std::vector<std::string>> rows =
      text_rows(db, absl::StrCat("PRAGMA ", std::string(pragma)));
  if (!rows.ok()) return rows.status();
  if (rows->empty()) return 0;
  return std::stoll(rows->front());
}

// Damage found while reading: SQLite's own words, and what to do.
absl::Status damaged(const std::filesystem::path& path, const absl::Status& status) {
  return absl::DataLossError(absl::StrCat(path.string(), ": the job store is damaged (",
                                          status.message(), "); ", kWhatToDo));
}

}  // namespace

absl::Status check_store_file(const std::filesystem::path& path) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return absl::FailedPreconditionError(absl::StrCat(path.string(), ": ", ec.message()));
  if (size == 0) {
    return refuse(path,
                  "the file is empty (0 bytes); a luxbound store is never empty, so it was "
                  "truncated or made by something else");
  }
  std::ifstream in(path, std::ios::binary);
  std::array<char, 16> head{};
  in.read(head.data(), head.size());
  if (in.gcount() != static_cast<std::streamsize>(head.size()) ||
      std::string_view(head.data(), head.size()) != kSqliteMagic) {
    return refuse(path, "not an SQLite database (its first 16 bytes are not the SQLite header)");
  }
  return absl::OkStatus();
}

absl::Status check_store_identity(SqliteDatabase& db, const std::filesystem::path& path) {
  absl::StatusOr<int64_t> application_id = pragma_int(db, "application_id");
  if (!application_id.ok()) return damaged(path, application_id.status());
  if (*application_id == kJobStoreApplicationId) return absl::OkStatus();
  if (*application_id != 0) {
    return refuse(path, absl::StrFormat("an SQLite database of another application "
                                        "(application_id 0x%08x, luxbound's is 0x%08x)",
                                        static_cast<uint32_t>(*application_id),
                                        static_cast<uint32_t>(kJobStoreApplicationId)));
  }
  // Application id 0: a store from before it was set, if it has the tables and a version.
  absl::StatusOr<std::vector<std::string>> tables = text_rows(
      db, "SELECT name FROM sqlite_schema WHERE type = 'table' AND name IN ('jobs', 'job_data')");
  if (!tables.ok()) return damaged(path, tables.status());
  absl::StatusOr<int64_t> version = pragma_int(db, "user_version");
  if (!version.ok()) return damaged(path, version.status());
  if (tables->size() != 2 || *version < 1) {
    return refuse(path,
                  "an SQLite database but not a luxbound job store (no luxbound "
                  "application_id, no jobs and job_data tables with a schema version)");
  }
  return absl::OkStatus();
}

absl::Status check_store_integrity(SqliteDatabase& db, const std::filesystem::path& path) {
  // quick_check: every b-tree page, cell and overflow chain, O(file size), without the
  // index-against-table comparison of integrity_check.
  absl::StatusOr<std::vector<std::string>> rows = text_rows(db, "PRAGMA quick_check(5)");
  if (!rows.ok()) return damaged(path, rows.status());
  if (rows->size() == 1 && rows->front() == "ok") return absl::OkStatus();
  return damaged(
      path, absl::InternalError(absl::StrCat("PRAGMA quick_check: ", absl::StrJoin(*rows, "; "))));
}

absl::Status check_store_columns(SqliteDatabase& db, const std::filesystem::path& path) {
  struct Table {
    const char* name;
    std::vector<std::string> columns;
  };
  const std::vector<Table> tables = {
      {"jobs",
       {"seq", "id", "tenant", "state", "request_id", "fingerprint", "scene_name",
        "targets_summary", "progress", "error_code", "error_message", "create_us", "start_us",
        "end_us", "attempts", "crash_requeues", "cancel_requested", "stored_bytes",
        "lease_replica", "lease_expiry_us"}},
      {"job_data", {"seq", "scene", "targets", "result", "solution"}},
  };
  for (const Table& table : tables) {
    absl::StatusOr<std::vector<std::string>> present =
        text_rows(db, absl::StrCat("SELECT name FROM pragma_table_info('", table.name, "')"));
    if (!present.ok()) return damaged(path, present.status());
    for (const std::string& column : table.columns) {
      if (std::find(present->begin(), present->end(), column) == present->end()) {
        return refuse(path, absl::StrCat("table ", table.name, " has no column ", column,
                                         "; it is not a luxbound job store of a known version"));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace luxbound::service

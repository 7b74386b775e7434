// Start-up checks of the job store's file, so that a server never serves a store it cannot
// trust: a file that is empty, not SQLite, another application's SQLite database, or damaged
// (PRAGMA quick_check) stops the start with a message naming the file and the problem.
#pragma once

#include <filesystem>
#include <string>

#include "absl/status/status.h"
#include "server/service/sqlite_database.h"

namespace luxbound::service {

// PRAGMA application_id of a luxbound job store: "LUXB". Stores made before it existed
// (schema versions 1-3) have 0 and are recognised by their tables.
inline constexpr int32_t kJobStoreApplicationId = 0x4C555842;

// The raw file, before SQLite opens it: FAILED_PRECONDITION if it is empty (a store is never
// 0 bytes: new ones are created whole and renamed into place) or does not start with the
// SQLite header.
absl::Status check_store_file(const std::filesystem::path& path);

// The opened database: FAILED_PRECONDITION if it belongs to another application or is an
// SQLite database without luxbound's tables; DATA_LOSS if PRAGMA quick_check finds damage.
absl::Status check_store_identity(SqliteDatabase& db, const std::filesystem::path& path);
absl::Status check_store_integrity(SqliteDatabase& db, const std::filesystem::path& path);

// After the schema is brought up to date: every column the store reads is there.
absl::Status check_store_columns(SqliteDatabase& db, const std::filesystem::path& path);

}  // namespace luxbound::service

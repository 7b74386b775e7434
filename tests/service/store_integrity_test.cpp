// The job store's start-up checks (server/service/store_integrity.h): an empty, non-SQLite,
// foreign or damaged jobs.sqlite3 is refused with a message naming the file and the problem,
// and the one-server guard is the database's own lock, not a side file.
#include "server/service/store_integrity.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "server/service/sqlite_database.h"
#include "server/service/sqlite_job_store.h"
#include "service/temp_dir.h"

namespace luxbound::service {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;

std::filesystem::path store_file(const testing::TempDir& dir) {
  return dir.path() / "jobs.sqlite3";
}

absl::Status open_status(const testing::TempDir& dir) {
  return SqliteJobStore::open(dir.path()).status();
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_all(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// A closed store with a few jobs, some finished with results that overflow a page.
std::string sample_store(const testing::TempDir& dir) {
  {
    absl::StatusOr<std::unique_ptr<SqliteJobStore>> store = SqliteJobStore::open(dir.path());
    EXPECT_TRUE(store.ok()) << store.status();
    for (int i = 0; i < 6; ++i) {
      NewJob job;
      job.request_id = "r" + std::to_string(i);
      job.fingerprint = "fp";
      job.scene_name = "scene";
      job.input = {std::string(3000, 's'), "targets"};
      job.create_time = absl::Now();
      EXPECT_TRUE((*store)->create(job).ok());
    }
    for (int i = 0; i < 3; ++i) {
      absl::StatusOr<std::optional<ClaimedJob>> claimed =
          (*store)->claim_next(absl::Now(), "test", absl::Now() + absl::Seconds(30));
      if (!claimed.ok() || !claimed->has_value()) {
        ADD_FAILURE() << "nothing to claim";
        return "";
      }
      JobOutcome outcome;
      outcome.result = std::string(6000, 'r');
      outcome.end_time = absl::Now();
      EXPECT_TRUE((*store)->finish((*claimed)->job.id, (*claimed)->lease(), outcome).ok());
    }
  }
  return read_all(store_file(dir));
}

TEST(StoreIntegrity, AnEmptyFileIsRefusedNotTakenForANewStore) {
  testing::TempDir dir;
  write_all(store_file(dir), "");
  const absl::Status s = open_status(dir);
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(s.message(), HasSubstr(store_file(dir).string() + ": the file is empty (0 bytes)"));
  EXPECT_THAT(s.message(), HasSubstr("move it"));
}

TEST(StoreIntegrity, ANewStoreIsCreatedWholeWithNothingLeftBeside) {
  testing::TempDir dir;
  ASSERT_TRUE(open_status(dir).ok());
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    names.push_back(entry.path().filename().string());
  }
  EXPECT_THAT(names, ::testing::ElementsAre("jobs.sqlite3"));
  EXPECT_TRUE(check_store_file(store_file(dir)).ok());
}

TEST(StoreIntegrity, AFileThatIsNotSqliteIsRefused) {
  testing::TempDir dir;
  write_all(store_file(dir), "these are my notes, not a database\n");
  const absl::Status s = open_status(dir);
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(s.message(), HasSubstr(store_file(dir).string() + ": not an SQLite database"));
}

TEST(StoreIntegrity, AnotherApplicationsSqliteDatabaseIsRefused) {
  testing::TempDir dir;
  {
    absl::StatusOr<SqliteDatabase> db = SqliteDatabase::open(store_file(dir).string());
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(db->exec("CREATE TABLE photos (id INTEGER PRIMARY KEY, path TEXT)").ok());
  }
  absl::Status s = open_status(dir);
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(s.message(), HasSubstr("an SQLite database but not a luxbound job store"));
  {
    absl::StatusOr<SqliteDatabase> db = SqliteDatabase::open(store_file(dir).string());
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(db->exec("PRAGMA application_id = 1196444237").ok());  // "GPKG"
  }
  s = open_status(dir);
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(s.message(),
              HasSubstr("an SQLite database of another application (application_id 0x4750"));
  // Nothing was changed in it: no luxbound tables were added.
  absl::StatusOr<SqliteDatabase> db = SqliteDatabase::open(store_file(dir).string());
  ASSERT_TRUE(db.ok());
  absl::StatusOr<SqliteStatement> tables = db->prepare("SELECT COUNT(*) FROM sqlite_schema");
  ASSERT_TRUE(tables.ok());
  ASSERT_TRUE(*tables->step());
  EXPECT_EQ(tables->column_int64(0), 1);
}

// Random bytes over any one page of a store, the first included, stop the start.
TEST(StoreIntegrity, RandomBytesOverAnyOnePageAreRefused) {
  testing::TempDir dir;
  const std::string pristine = sample_store(dir);
  constexpr size_t kPage = 4096;
  ASSERT_EQ(pristine.size() % kPage, 0u);
  const size_t pages = pristine.size() / kPage;
  ASSERT_GE(pages, 8u);
  std::mt19937 random(18);
  for (size_t page = 0; page < pages; ++page) {
    std::string damaged = pristine;
    for (size_t i = 0; i < kPage; ++i) damaged[page * kPage + i] = static_cast<char>(random());
    write_all(store_file(dir), damaged);
    const absl::Status s = open_status(dir);
    EXPECT_THAT(s.code(), AnyOf(absl::StatusCode::kDataLoss, absl::StatusCode::kFailedPrecondition))
        << "page " << page + 1 << " of " << pages << ": " << s;
    EXPECT_THAT(s.message(), HasSubstr(store_file(dir).string())) << "page " << page + 1;
  }
  write_all(store_file(dir), pristine);
  EXPECT_TRUE(open_status(dir).ok());
}

TEST(StoreIntegrity, ADamagedPageIsReportedInSqlitesWords) {
  testing::TempDir dir;
  std::string bytes = sample_store(dir);
  for (size_t i = 0; i < 4096; ++i) bytes[2 * 4096 + i] = static_cast<char>(i * 37 + 11);
  write_all(store_file(dir), bytes);
  const absl::Status s = open_status(dir);
  EXPECT_EQ(s.code(), absl::StatusCode::kDataLoss) << s;
  EXPECT_THAT(s.message(), HasSubstr("the job store is damaged"));
}

// The guard is the database file's lock, which SQLite honours in any process: a plain
// connection from another process can neither read nor write, and there is no side file
// whose removal would lift it.
TEST(StoreIntegrity, TheOneServerGuardIsTheDatabasesOwnLock) {
  testing::TempDir dir;
  absl::StatusOr<std::unique_ptr<SqliteJobStore>> store = SqliteJobStore::open(dir.path());
  ASSERT_TRUE(store.ok());
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "jobs.sqlite3.lock"));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Another process: a second store, and a plain connection, are both kept out.
    const absl::Status second = SqliteJobStore::open(dir.path()).status();
    const bool second_refused =
        second.code() == absl::StatusCode::kFailedPrecondition &&
        std::string(second.message()).find("in use by another luxbound-server") !=
            std::string::npos;
    absl::StatusOr<SqliteDatabase> db = SqliteDatabase::open(store_file(dir).string());
    const bool write_refused = db.ok() && !db->exec("DELETE FROM jobs").ok();
    _exit(second_refused && write_refused ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  store->reset();  // closing the store lifts the lock
  EXPECT_TRUE(open_status(dir).ok());
}

}  // namespace
}  // namespace luxbound::service

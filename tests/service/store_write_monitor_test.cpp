// StoreWriteMonitor over the real SQLite store with a fault hook (SQLite's max_page_count, so
// that new pages fail with SQLITE_FULL as on a full disk): a failed write makes the store
// unwritable, listeners hear each change once, reads go on, and a write that succeeds again
// (a probe or a real one) makes it writable.
#include "server/service/store_write_monitor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "server/service/sqlite_job_store.h"
#include "service/temp_dir.h"

namespace luxbound::service {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

NewJob big_job(const std::string& request_id) {
  NewJob job;
  job.request_id = request_id;
  job.fingerprint = "fp-" + request_id;
  job.scene_name = "scene";
  job.input = {std::string(200000, 's'), "targets"};  // needs new pages
  job.create_time = absl::Now();
  return job;
}

std::unique_ptr<SqliteJobStore> open_store(const testing::TempDir& dir) {
  absl::StatusOr<std::unique_ptr<SqliteJobStore>> store = SqliteJobStore::open(dir.path());
  EXPECT_TRUE(store.ok()) << store.status();
  return store.ok() ? *std::move(store) : nullptr;
}

TEST(StoreWriteMonitor, AFullStoreIsUnwritableUntilAWriteSucceedsAgain) {
  testing::TempDir dir;
  auto store = open_store(dir);
  ASSERT_NE(store, nullptr);
  auto monitor = std::make_unique<StoreWriteMonitor>(store.get(), absl::ZeroDuration());
  std::vector<bool> changes;
  monitor->on_change([&](bool writable) { changes.push_back(writable); });
  ASSERT_TRUE(monitor->create(big_job("before")).ok());
  EXPECT_TRUE(monitor->writable());

  ASSERT_TRUE(store->limit_growth_for_testing(0).ok());
  absl::StatusOr<CreatedJob> refused = monitor->create(big_job("during"));
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kUnavailable) << refused.status();
  EXPECT_FALSE(monitor->writable());
  EXPECT_THAT(monitor->write_status().message(), HasSubstr("full"));
  EXPECT_THAT(store_unwritable_message(monitor->write_status()),
              HasSubstr("the job store cannot write ("));
  EXPECT_FALSE(monitor->create(big_job("during, again")).ok());
  EXPECT_THAT(changes, ElementsAre(false));                   // told once
  absl::StatusOr<JobPage> page = monitor->list(ListQuery());  // reads go on
  ASSERT_TRUE(page.ok()) << page.status();
  EXPECT_EQ(page->jobs.size(), 1u);

  ASSERT_TRUE(store->limit_growth_for_testing(std::nullopt).ok());
  EXPECT_TRUE(monitor->probe().ok());
  EXPECT_TRUE(monitor->writable());
  EXPECT_THAT(changes, ElementsAre(false, true));
  absl::StatusOr<CreatedJob> after = monitor->create(big_job("after"));
  ASSERT_TRUE(after.ok()) << after.status();

  // Nothing half-written: the refused jobs are not there, and the store reopens whole.
  monitor.reset();
  store.reset();
  store = open_store(dir);
  ASSERT_NE(store, nullptr);
  page = store->list(ListQuery());
  ASSERT_TRUE(page.ok());
  ASSERT_EQ(page->jobs.size(), 2u);
  EXPECT_EQ(page->jobs[0].request_id, "before");
  EXPECT_EQ(page->jobs[1].request_id, "after");
}

TEST(StoreWriteMonitor, ErrorsOtherThanUnavailableSayNothingAboutTheDisk) {
  testing::TempDir dir;
  auto store = open_store(dir);
  ASSERT_NE(store, nullptr);
  StoreWriteMonitor monitor(store.get(), absl::ZeroDuration());
  JobOutcome outcome;
  outcome.end_time = absl::Now();
  EXPECT_EQ(monitor.finish("0123456789abcdef", RunLease{"r", 1}, outcome).code(),
            absl::StatusCode::kNotFound);
  EXPECT_TRUE(monitor.writable());
}

// The heartbeat thread sweeps expired leases every second and renews leases that may be
// lost: a sweep that finds nothing and a renewal of a lease not held write nothing, so on a
// full disk they must not make the store look writable again.
TEST(StoreWriteMonitor, SweepsAndRenewalsThatWriteNothingSayNothingAboutTheDisk) {
  testing::TempDir dir;
  auto store = open_store(dir);
  ASSERT_NE(store, nullptr);
  StoreWriteMonitor monitor(store.get(), absl::ZeroDuration());
  ASSERT_TRUE(store->limit_growth_for_testing(0).ok());
  EXPECT_FALSE(monitor.create(big_job("during")).ok());
  ASSERT_FALSE(monitor.writable());
  absl::StatusOr<Recovery> swept = monitor.requeue_expired(absl::Now(), 3);
  ASSERT_TRUE(swept.ok()) << swept.status();
  absl::StatusOr<LeaseRenewal> renewal =
      monitor.renew_lease("0123456789abcdef", RunLease{"r", 1}, absl::Now(), std::nullopt);
  ASSERT_TRUE(renewal.ok()) << renewal.status();
  EXPECT_FALSE(renewal->held);
  EXPECT_FALSE(monitor.writable());
}

// With a probe interval the monitor notices by itself that space came back.
TEST(StoreWriteMonitor, TheProberNoticesThatTheStoreCanWriteAgain) {
  testing::TempDir dir;
  auto store = open_store(dir);
  ASSERT_NE(store, nullptr);
  StoreWriteMonitor monitor(store.get(), absl::Milliseconds(10));
  ASSERT_TRUE(store->limit_growth_for_testing(0).ok());
  ASSERT_FALSE(monitor.create(big_job("during")).ok());
  ASSERT_FALSE(monitor.writable());
  ASSERT_TRUE(store->limit_growth_for_testing(std::nullopt).ok());
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!monitor.writable() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(monitor.writable());
}

}  // namespace
}  // namespace luxbound::service

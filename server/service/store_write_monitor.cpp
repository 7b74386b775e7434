#include "server/service/store_write_monitor.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "spdlog/spdlog.h"

namespace luxbound::service {

std::string store_unwritable_message(const absl::Status& failure) {
  return absl::StrCat("the job store cannot write (", failure.message(), "): the disk may be full");
}

StoreWriteMonitor::StoreWriteMonitor(JobStore* store, absl::Duration probe_interval)
    : store_(store) {
  if (probe_interval > absl::ZeroDuration()) {
    prober_ = std::thread([this, probe_interval] { probe_loop(probe_interval); });
  }
}

StoreWriteMonitor::~StoreWriteMonitor() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (prober_.joinable()) prober_.join();
}

absl::Status StoreWriteMonitor::write_status() const {
  std::lock_guard lock(mu_);
  return failure_;
}

void StoreWriteMonitor::on_change(std::function<void(bool)> listener) {
  std::lock_guard lock(mu_);
  listeners_.push_back(std::move(listener));
}

void StoreWriteMonitor::record(const absl::Status& status) {
  if (!status.ok() && !absl::IsUnavailable(status)) return;
  std::vector<std::function<void(bool)>> listeners;
  bool writable = false;
  {
    std::lock_guard lock(mu_);
    if (status.ok() == failure_.ok()) {
      if (!status.ok()) failure_ = status;  // the latest reason
      return;
    }
    failure_ = status;
    writable = status.ok();
    listeners = listeners_;
  }
  if (writable) {
    spdlog::warn("the job store can write again");
  } else {
    spdlog::error("{}; not serving until it can (a write is retried every second)",
                  store_unwritable_message(status));
    wake_.notify_all();
  }
  for (const auto& listener : listeners) listener(writable);
}

absl::Status StoreWriteMonitor::probe() {
  absl::Status s = store_->probe_write();
  record(s);
  return s;
}

void StoreWriteMonitor::probe_loop(absl::Duration interval) {
  std::unique_lock lock(mu_);
  while (!stopping_) {
    if (failure_.ok()) {
      wake_.wait(lock, [this] { return stopping_ || !failure_.ok(); });
      continue;
    }
    wake_.wait_for(lock, absl::ToChronoMicroseconds(interval), [this] { return stopping_; });
    if (stopping_ || failure_.ok()) continue;
    lock.unlock();
    probe().IgnoreError();  // recorded
    lock.lock();
  }
}

absl::StatusOr<CreatedJob> StoreWriteMonitor::create(const NewJob& job) {
  absl::StatusOr<CreatedJob> created = store_->create(job);
  record(created.status());
  return created;
}

absl::StatusOr<std::optional<ClaimedJob>> StoreWriteMonitor::claim_next(absl::Time now,
                                                                        std::string_view replica,
                                                                        absl::Time lease_expiry) {
  absl::StatusOr<std::optional<ClaimedJob>> claimed =
      store_->claim_next(now, replica, lease_expiry);
  // A claim that found nothing wrote nothing: it proves nothing about the disk.
  if (!claimed.ok() || claimed->has_value()) record(claimed.status());
  return claimed;
}

absl::StatusOr<LeaseRenewal> StoreWriteMonitor::renew_lease(
    std::string_view id, const RunLease& run, absl::Time lease_expiry,
    const std::optional<luxbound::v1::JobProgress>& progress) {
  absl::StatusOr<LeaseRenewal> renewal = store_->renew_lease(id, run, lease_expiry, progress);
  // A lease no longer held changed nothing: it proves nothing about the disk.
  if (!renewal.ok() || renewal->held) record(renewal.status());
  return renewal;
}

absl::Status StoreWriteMonitor::finish(std::string_view id, const RunLease& run,
                                       const JobOutcome& outcome) {
  absl::Status s = store_->finish(id, run, outcome);
  record(s);
  return s;
}

absl::Status StoreWriteMonitor::requeue(std::string_view id, const RunLease& run) {
  absl::Status s = store_->requeue(id, run);
  record(s);
  return s;
}

absl::StatusOr<JobRecord> StoreWriteMonitor::request_cancel(std::string_view id, absl::Time now) {
  absl::StatusOr<JobRecord> record_after = store_->request_cancel(id, now);
  record(record_after.status());
  return record_after;
}

absl::Status StoreWriteMonitor::remove(std::string_view id) {
  absl::Status s = store_->remove(id);
  record(s);
  return s;
}

absl::StatusOr<int64_t> StoreWriteMonitor::remove_finished_before(absl::Time cutoff) {
  absl::StatusOr<int64_t> removed = store_->remove_finished_before(cutoff);
  record(removed.status());
  return removed;
}

absl::StatusOr<Recovery> StoreWriteMonitor::requeue_expired(absl::Time now,
                                                            int max_crash_requeues) {
  absl::StatusOr<Recovery> recovery = store_->requeue_expired(now, max_crash_requeues);
  // A sweep that found nothing wrote nothing (it runs every heartbeat, also on a full disk).
  if (!recovery.ok() || !recovery->requeued.empty() || !recovery->cancelled.empty() ||
      !recovery->failed.empty()) {
    record(recovery.status());
  }
  return recovery;
}

}  // namespace luxbound::service

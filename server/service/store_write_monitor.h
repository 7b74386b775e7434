// A JobStore that knows whether its store can write: every write's outcome is recorded, an
// UNAVAILABLE one (a full disk, a failed write or fsync) marks the store unwritable until a
// later write succeeds, and while it is unwritable a small write is tried every
// `probe_interval`, so that the server notices when space returns even with no job running.
// Listeners hear every change (health NOT_SERVING / SERVING).
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "server/service/job_store.h"

namespace luxbound::service {

class StoreWriteMonitor final : public JobStore {
 public:
  // `probe_interval` zero: no probing thread (tests call probe() themselves).
  StoreWriteMonitor(JobStore* store, absl::Duration probe_interval);
  ~StoreWriteMonitor() override;  // stops the probing thread

  // OK while the store can write; otherwise the UNAVAILABLE of the last failed write.
  absl::Status write_status() const;
  bool writable() const { return write_status().ok(); }
  // Called with the new state at every change, outside the monitor's lock.
  void on_change(std::function<void(bool writable)> listener);
  // One probe write now; returns its status.
  absl::Status probe();

  absl::StatusOr<CreatedJob> create(const NewJob& job) override;
  absl::StatusOr<JobRecord> get(std::string_view id) override { return store_->get(id); }
  absl::StatusOr<JobInput> get_input(std::string_view id) override { return store_->get_input(id); }
  absl::StatusOr<std::string> get_result(std::string_view id) override {
    return store_->get_result(id);
  }
  absl::StatusOr<std::string> get_solution(std::string_view id) override {
    return store_->get_solution(id);
  }
  absl::StatusOr<JobPage> list(const ListQuery& query) override { return store_->list(query); }
  absl::StatusOr<std::optional<ClaimedJob>> claim_next(absl::Time now, std::string_view replica,
                                                       absl::Time lease_expiry) override;
  absl::StatusOr<LeaseRenewal> renew_lease(
      std::string_view id, const RunLease& run, absl::Time lease_expiry,
      const std::optional<luxbound::v1::JobProgress>& progress) override;
  absl::Status finish(std::string_view id, const RunLease& run, const JobOutcome& outcome) override;
  absl::Status requeue(std::string_view id, const RunLease& run) override;
  absl::StatusOr<JobRecord> request_cancel(std::string_view id, absl::Time now) override;
  absl::Status remove(std::string_view id) override;
  absl::StatusOr<int64_t> remove_finished_before(absl::Time cutoff) override;
  absl::StatusOr<Recovery> requeue_expired(absl::Time now, int max_crash_requeues) override;
  absl::Status probe_write() override { return probe(); }

 private:
  // Records a write's outcome: UNAVAILABLE marks the store unwritable, OK writable again,
  // other errors (a wrong state, an unknown job) say nothing about the disk.
  void record(const absl::Status& status);
  void probe_loop(absl::Duration interval);

  JobStore* store_;
  mutable std::mutex mu_;
  std::condition_variable wake_;
  absl::Status failure_;                              // guarded by mu_; OK while writable
  bool stopping_ = false;                             // guarded by mu_
  std::vector<std::function<void(bool)>> listeners_;  // guarded by mu_
  std::thread prober_;
};

// "the job store cannot write (REASON)": what clients are told while it cannot.
std::string store_unwritable_message(const absl::Status& failure);

}  // namespace luxbound::service

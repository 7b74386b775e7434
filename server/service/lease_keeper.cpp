#include "server/service/lease_keeper.h"

#include <utility>

#include "server/service/logging.h"
#include "server/service/service_limits.h"
#include "spdlog/spdlog.h"

namespace luxbound::service {

void log_requeued(const Recovery& recovery) {
  for (const std::string& id : recovery.requeued) {
    job_logger(id)->warn("its run's lease expired (the server running it stopped): re-queued");
  }
  for (const std::string& id : recovery.cancelled) {
    job_logger(id)->warn("its run's lease expired with a cancel request: cancelled");
  }
  for (const std::string& id : recovery.failed) {
    job_logger(id)->error(
        "its runs' leases expired {} times in a row (the servers running it stopped): failed "
        "(ABORTED) rather than re-queued again",
        kMaxCrashRequeues + 1);
  }
}

LeaseKeeper::LeaseKeeper(JobStore* store, RunningJobs* running, LeaseTerms terms,
                         std::function<void()> on_requeued)
    : store_(store),
      running_(running),
      terms_(std::move(terms)),
      on_requeued_(std::move(on_requeued)),
      thread_([this] { loop(); }) {}

LeaseKeeper::~LeaseKeeper() { stop(); }

void LeaseKeeper::stop() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void LeaseKeeper::loop() {
  std::unique_lock lock(mu_);
  while (!stopping_) {
    lock.unlock();
    beat();
    lock.lock();
    wake_.wait_for(lock, absl::ToChronoMicroseconds(terms_.heartbeat()),
                   [this] { return stopping_; });
  }
}

void LeaseKeeper::beat() {
  for (const auto& [id, entry] : running_->snapshot()) {
    std::optional<luxbound::v1::JobProgress> progress;
    {
      std::lock_guard lock(entry->mu);
      progress = entry->progress;
    }
    const absl::StatusOr<LeaseRenewal> renewal =
        store_->renew_lease(id, entry->lease, absl::Now() + terms_.lease, progress);
    if (!renewal.ok()) {
      // An unwritable store is logged once, by the store's monitor; the lease may run out.
      job_logger(id)->log(
          absl::IsUnavailable(renewal.status()) ? spdlog::level::debug : spdlog::level::warn,
          "lease not renewed: {}", renewal.status().ToString());
      continue;
    }
    if (!renewal->held) {
      if (!entry->lease_lost.exchange(true)) {
        job_logger(id)->warn(
            "lost its lease (it expired and the job was re-queued): stopping this run; its "
            "outcome will not be stored");
      }
      entry->cancel = true;
    } else if (renewal->cancel_requested && !entry->cancel_by_user) {
      job_logger(id)->info("cancel requested (seen in the store)");
      entry->cancel_by_user = true;  // before `cancel`, which the runner may act on at once
      entry->cancel = true;
    }
  }
  const absl::StatusOr<Recovery> requeued = store_->requeue_expired(absl::Now(), kMaxCrashRequeues);
  if (!requeued.ok()) {
    spdlog::log(absl::IsUnavailable(requeued.status()) ? spdlog::level::debug : spdlog::level::warn,
                "cannot re-queue expired jobs: {}", requeued.status().ToString());
    return;
  }
  log_requeued(*requeued);
  if (!requeued->requeued.empty() && on_requeued_) on_requeued_();
}

}  // namespace luxbound::service

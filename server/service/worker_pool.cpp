#include "server/service/worker_pool.h"

#include <utility>

#include "server/service/service_limits.h"
#include "spdlog/spdlog.h"

namespace luxbound::service {

WorkerPool::WorkerPool(const JobRunnerContext& context, int workers) : context_(context) {
  threads_.reserve(workers);
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() { drain(absl::Now()); }

void WorkerPool::notify() {
  {
    std::lock_guard lock(mu_);
    ++notifications_;
  }
  wake_.notify_one();
}

void WorkerPool::drain(absl::Time deadline) {
  std::unique_lock lock(mu_);
  if (threads_.empty()) return;
  stopping_ = true;
  wake_.notify_all();
  const bool finished = idle_.wait_for(lock, absl::ToChronoMicroseconds(deadline - absl::Now()),
                                       [this] { return busy_ == 0; });
  if (!finished) {
    spdlog::info("{} job(s) still running at the end of the shutdown grace: stopping them", busy_);
    context_.running->cancel_all();  // they end at their next round and are re-queued
  }
  lock.unlock();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
}

void WorkerPool::work() {
  uint64_t seen = 0;
  for (;;) {
    {
      // Busy from before the claim, so that drain() cannot miss a job claimed meanwhile.
      std::lock_guard lock(mu_);
      if (stopping_) return;
      seen = notifications_;
      ++busy_;
    }
    const absl::Time now = absl::Now();
    absl::StatusOr<std::optional<ClaimedJob>> claimed =
        context_.store->claim_next(now, context_.lease.replica, now + context_.lease.lease);
    const bool ran = claimed.ok() && claimed->has_value();
    if (!claimed.ok()) {
      // An unwritable store (a full disk) is logged once, by the store's monitor.
      spdlog::log(absl::IsUnavailable(claimed.status()) ? spdlog::level::debug : spdlog::level::err,
                  "cannot claim a job: {}", claimed.status().ToString());
    } else if (ran) {
      run_job(**std::move(claimed), context_);
    }
    {
      std::lock_guard lock(mu_);
      --busy_;
    }
    idle_.notify_all();
    if (ran) continue;  // there may be more
    std::unique_lock lock(mu_);
    wake_.wait_for(lock, absl::ToChronoMicroseconds(kWorkerPollInterval),
                   [&] { return stopping_ || notifications_ != seen; });
  }
}

}  // namespace luxbound::service

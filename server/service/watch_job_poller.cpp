#include "server/service/watch_job_poller.h"

#include <pthread.h>

#include <chrono>
#include <map>
#include <utility>

#include "server/service/service_limits.h"

namespace luxbound::service {
namespace {

using Clock = std::chrono::steady_clock;

Clock::duration wake_interval() {
  return std::chrono::duration_cast<Clock::duration>(absl::ToChronoNanoseconds(kWatchWakeInterval));
}

// The store reads of the last kWatchWakeInterval, by job: what many watchers of one job share.
class RecentReads final : public StoreReads {
 public:
  RecentReads(JobStore* store, const StoreWriteMonitor* write_monitor)
      : store_(store), write_monitor_(write_monitor) {}

  absl::StatusOr<JobRecord> get(const std::string& id, SteadyTime after) override {
    auto it = reads_.find(id);
    if (it != reads_.end() && it->second.started > after) return it->second.record;
    const SteadyTime started = Clock::now();
    absl::StatusOr<JobRecord> record = store_->get(id);
    reads_.insert_or_assign(id, Read{started, record});
    return record;
  }

  const absl::Status& write_status() const override { return write_status_; }

  // A new pass: reads older than `oldest` are forgotten, the write status is read again.
  void start_pass(SteadyTime oldest) {
    std::erase_if(reads_, [&](const auto& entry) { return entry.second.started < oldest; });
    write_status_ = write_monitor_ == nullptr ? absl::OkStatus() : write_monitor_->write_status();
  }

 private:
  struct Read {
    SteadyTime started;
    absl::StatusOr<JobRecord> record;
  };
  JobStore* store_;
  const StoreWriteMonitor* write_monitor_;
  std::map<std::string, Read, std::less<>> reads_;
  absl::Status write_status_;
};

}  // namespace

WatchJobPoller::WatchJobPoller(JobEvents* events, JobStore* store,
                               const StoreWriteMonitor* write_monitor)
    : events_(events),
      store_(store),
      write_monitor_(write_monitor),
      wakeup_(std::make_shared<Wakeup>()) {
  events_->set_listener([wakeup = wakeup_](std::string_view id) {
    {
      std::lock_guard lock(wakeup->mu);
      if (id.empty()) {
        wakeup->all_changed = true;
      } else {
        wakeup->changed_jobs.emplace(id);
      }
    }
    wakeup->changed.notify_one();
  });
  thread_ = std::thread([this] { run(); });
  // Named so that its CPU time can be told apart (/proc/PID/task/*/comm; bench/load).
  pthread_setname_np(thread_.native_handle(), kWatchPollerThreadName);
}

WatchJobPoller::~WatchJobPoller() { stop(); }

void WatchJobPoller::add(std::shared_ptr<WatchJobReactor> stream) {
  {
    std::lock_guard lock(wakeup_->mu);
    wakeup_->added.push_back(std::move(stream));
  }
  ++open_streams_;
  wakeup_->changed.notify_one();
}

void WatchJobPoller::stop() {
  if (!thread_.joinable()) return;
  events_->set_listener(nullptr);
  {
    std::lock_guard lock(wakeup_->mu);
    wakeup_->stopping = true;
  }
  wakeup_->changed.notify_one();
  thread_.join();
}

void WatchJobPoller::run() {
  std::vector<std::shared_ptr<WatchJobReactor>> streams;
  RecentReads reads(store_, write_monitor_);
  SteadyTime next_tick = Clock::now();
  for (;;) {
    std::vector<std::shared_ptr<WatchJobReactor>> added;
    std::set<std::string, std::less<>> changed_jobs;
    bool all_changed = false;
    {
      std::unique_lock lock(wakeup_->mu);
      wakeup_->changed.wait_until(lock, next_tick, [&] {
        return wakeup_->stopping || wakeup_->all_changed || !wakeup_->changed_jobs.empty() ||
               !wakeup_->added.empty();
      });
      if (wakeup_->stopping) break;
      added.swap(wakeup_->added);
      changed_jobs.swap(wakeup_->changed_jobs);
      all_changed = std::exchange(wakeup_->all_changed, false);
    }
    const SteadyTime now = Clock::now();
    const bool tick = now >= next_tick;
    if (tick) next_tick = now + wake_interval();
    reads.start_pass(now - wake_interval());

    const size_t first_added = streams.size();
    streams.insert(streams.end(), std::make_move_iterator(added.begin()),
                   std::make_move_iterator(added.end()));
    for (size_t i = 0; i < streams.size(); ++i) {
      WatchJobReactor& stream = *streams[i];
      if (tick || all_changed || i >= first_added || changed_jobs.contains(stream.job_id())) {
        stream.poll(reads);
      }
    }
    if (tick) {
      const size_t before = streams.size();
      std::erase_if(streams, [](const auto& stream) { return stream->done(); });
      open_streams_ -= before - streams.size();
    }
  }
}

}  // namespace luxbound::service

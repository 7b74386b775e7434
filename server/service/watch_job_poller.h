// The one thread behind every WatchJob stream (watch_job_reactor.h): it polls the streams of
// a job as soon as the job's broadcast changes (JobEvents' listener), every stream each
// kWatchWakeInterval (the store's health, the re-reads of the store for a job on another
// replica or a change that was not broadcast), and a new stream at once (its snapshot). A
// stream thus costs a reactor and its messages, not a thread, and the store reads of one
// job's many watchers are shared: at most one per kWatchWakeInterval per job, besides each
// stream's snapshot.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "server/service/job_events.h"
#include "server/service/job_store.h"
#include "server/service/store_write_monitor.h"
#include "server/service/watch_job_reactor.h"

namespace luxbound::service {

// The poller thread's name (15 characters at most).
inline constexpr char kWatchPollerThreadName[] = "watch-poller";

class WatchJobPoller {
 public:
  // Listens to `events` until stopped; reads `store`. `write_monitor` null: the store is
  // taken to be writable.
  WatchJobPoller(JobEvents* events, JobStore* store, const StoreWriteMonitor* write_monitor);
  ~WatchJobPoller();  // stop()

  // Polls `stream` from now on, first at once; forgets it once gRPC is done with it.
  void add(std::shared_ptr<WatchJobReactor> stream);

  // Streams added and not yet done (as of the last pass: a stream that ended is counted
  // until the next pass, at most kWatchWakeInterval later).
  size_t open_streams() const { return open_streams_.load(); }

  // Stops the thread (the server has stopped: gRPC ended every stream first).
  void stop();

 private:
  // What wakes the thread; shared with the JobEvents listener, which may outlive this.
  struct Wakeup {
    std::mutex mu;
    std::condition_variable changed;
    std::vector<std::shared_ptr<WatchJobReactor>> added;
    std::set<std::string, std::less<>> changed_jobs;
    bool all_changed = false;  // JobEvents closed
    bool stopping = false;
  };

  void run();

  JobEvents* events_;
  JobStore* store_;
  const StoreWriteMonitor* write_monitor_;
  std::shared_ptr<Wakeup> wakeup_;
  std::atomic<size_t> open_streams_{0};
  std::thread thread_;
};

}  // namespace luxbound::service

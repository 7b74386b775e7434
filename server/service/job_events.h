// The per-job broadcast behind WatchJob: whoever changes a job publishes its new state here,
// and every watcher of that job wakes up with the latest one. Watchers that fall behind get
// the latest state only (each event is a complete Job, so nothing is lost but intermediate
// progress). close() wakes every watcher for a shutdown. A listener (the WatchJob poller,
// watch_job_poller.h) hears of every publication, so that watchers without a thread of their
// own can poll their subscriptions when something changed instead of on a timer.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "absl/time/time.h"
#include "luxbound/v1/service.pb.h"

namespace luxbound::service {

class JobEvents {
 public:
  class Subscription;

  // Starts listening to the job with `id`; publications from now on are seen.
  Subscription subscribe(std::string_view id);

  // Hands `job` (with name "jobs/{id}") to the job's current subscribers, if any.
  void publish(std::string_view id, const luxbound::v1::Job& job);

  // Ends every subscription, present and future: wait() returns kClosed.
  void close();

  // Called after every publish (with the job's id) and after close() (with ""), outside
  // every lock here; it must be quick and not call back into this. Null: no listener.
  using Listener = std::function<void(std::string_view id)>;
  void set_listener(Listener listener);

 private:
  struct Channel {
    std::mutex mu;
    std::condition_variable changed;
    uint64_t version = 0;  // publications so far
    luxbound::v1::Job latest;
    bool closed = false;
  };

  std::mutex mu_;
  std::map<std::string, std::weak_ptr<Channel>, std::less<>> channels_;
  bool closed_ = false;
  std::shared_ptr<const Listener> listener_;  // guarded by mu_; copied out to be called
};

class JobEvents::Subscription {
 public:
  enum class Wait { kEvent, kTimeout, kClosed };

  // Waits up to `timeout` for a publication newer than the last one returned; on kEvent
  // `job` is the latest state.
  Wait wait(absl::Duration timeout, luxbound::v1::Job* job);
  // The same without waiting (no condition-variable wait, no system call): kTimeout when
  // nothing is new.
  Wait poll(luxbound::v1::Job* job);

 private:
  friend class JobEvents;
  Subscription(std::shared_ptr<Channel> channel, uint64_t seen)
      : channel_(std::move(channel)), seen_(seen) {}

  std::shared_ptr<Channel> channel_;
  uint64_t seen_;
};

}  // namespace luxbound::service

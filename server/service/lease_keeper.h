// The heartbeats of this replica's running jobs, and the re-queuing of other replicas' dead
// ones. Every `interval` a thread renews the lease of each job running here (storing its
// latest progress with it) and learns from the store whether someone asked to cancel it (a
// CancelJob on another replica) or whether its lease was lost (it expired, and the job was
// re-queued elsewhere); then it re-queues every job whose lease expired (requeue_expired).
// A thread apart from the solve, so that a refinement round longer than a lease does not
// lose it.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "absl/time/time.h"
#include "server/service/job_store.h"
#include "server/service/running_jobs.h"

namespace luxbound::service {

struct LeaseTerms {
  std::string replica;                       // this server's replica id
  absl::Duration lease = absl::Seconds(15);  // how long a claim or a heartbeat holds a job
  // Heartbeats this often: a quarter of the lease, at most a second (the pace of cross-replica
  // cancels and progress).
  absl::Duration heartbeat() const { return std::min(lease / 4, absl::Seconds(1)); }
};

// Logs what requeue_expired did.
void log_requeued(const Recovery& recovery);

class LeaseKeeper {
 public:
  // Starts the thread. `on_requeued` is called after expired jobs were queued again (it wakes
  // a worker).
  LeaseKeeper(JobStore* store, RunningJobs* running, LeaseTerms terms,
              std::function<void()> on_requeued);
  ~LeaseKeeper();  // stop()
  LeaseKeeper(const LeaseKeeper&) = delete;
  LeaseKeeper& operator=(const LeaseKeeper&) = delete;

  // One round now (tests; the thread does the same every heartbeat).
  void beat();
  // Stops the thread; call after the workers drained (their jobs need heartbeats until then).
  void stop();

 private:
  void loop();

  JobStore* store_;
  RunningJobs* running_;
  const LeaseTerms terms_;
  std::function<void()> on_requeued_;
  std::mutex mu_;
  std::condition_variable wake_;
  bool stopping_ = false;  // guarded by mu_
  std::thread thread_;
};

}  // namespace luxbound::service

// The jobs this server is solving right now: their leases, their cancel flags (read by the
// engine between rounds) and their freshest progress (the store's copy comes with each
// heartbeat, lease_keeper.h).
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "luxbound/v1/service.pb.h"
#include "server/service/job_store.h"

namespace luxbound::service {

class RunningJobs {
 public:
  struct Entry {
    RunLease lease;                           // this run's, as claimed
    std::atomic<bool> cancel{false};          // SolveOptions.cancel
    std::atomic<bool> cancel_by_user{false};  // CancelJob (else: a shutdown or a lost lease)
    std::atomic<bool> lease_lost{false};      // re-queued after it expired: drop the outcome
    std::mutex mu;
    std::optional<luxbound::v1::JobProgress> progress;  // guarded by mu
  };

  std::shared_ptr<Entry> add(std::string_view id, RunLease lease);
  void remove(std::string_view id);

  // CancelJob: false if the job is not running here.
  bool cancel_by_user(std::string_view id);
  // Shutdown: stops every running solve, and any added later; their jobs are re-queued.
  void cancel_all();

  std::optional<luxbound::v1::JobProgress> progress(std::string_view id);
  bool contains(std::string_view id);
  // Every running job now, for the heartbeats.
  std::vector<std::pair<std::string, std::shared_ptr<Entry>>> snapshot();

 private:
  std::mutex mu_;
  std::map<std::string, std::shared_ptr<Entry>, std::less<>> entries_;
  bool stopping_ = false;  // after cancel_all
};

}  // namespace luxbound::service

// One WatchJob stream on gRPC's callback API: a reactor instead of a server thread. It owns
// the stream's state (the job's subscription, what was sent, the write in flight) and is
// driven by the shared WatchJobPoller (watch_job_poller.h), which calls poll() when the job's
// broadcast changed and on every tick; gRPC calls OnWriteDone, OnCancel and OnDone.
//
// The stream says what the synchronous WatchJob said: the job's snapshot first, every change
// after it (the latest state only for a watcher that falls behind), the final state and OK;
// NOT_FOUND for another tenant's job; UNAVAILABLE when the store cannot write or the server
// shuts down; CANCELLED when the client goes away.
#pragma once

#include <grpcpp/support/server_callback.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "luxbound/v1/service.pb.h"
#include "server/service/job_events.h"
#include "server/service/job_store.h"
#include "server/service/running_jobs.h"

namespace luxbound::service {

using SteadyTime = std::chrono::steady_clock::time_point;

// What the streams read besides the store (StoreReads).
struct WatchSources {
  RunningJobs* running;
  // The store is re-read this often for a job running on another replica.
  absl::Duration remote_refresh;
};

// The store as the streams of one poller pass see it, shared: many watchers of one job cost
// one read. get() answers with a read that started after `after`, reading again if none
// did; write_status() is OK while the store can write, read once a pass.
class StoreReads {
 public:
  virtual ~StoreReads() = default;
  virtual absl::StatusOr<JobRecord> get(const std::string& id, SteadyTime after) = 0;
  virtual const absl::Status& write_status() const = 0;
};

class WatchJobReactor final : public grpc::ServerWriteReactor<luxbound::v1::WatchJobResponse> {
 public:
  // `subscription` was made before this, so that the snapshot the first poll reads misses
  // nothing published meanwhile. `tenant` must own the job, else the stream is NOT_FOUND.
  WatchJobReactor(const WatchSources& sources, std::string tenant, std::string id,
                  JobEvents::Subscription subscription);

  // Keeps this alive until gRPC is done with the stream (OnDone), however the poller lets go.
  void hold_until_done(std::shared_ptr<WatchJobReactor> self);

  const std::string& job_id() const { return id_; }
  // The first call reads and sends the snapshot; later ones send what changed, or end the
  // stream. Never blocks on the client; may read the store through `reads`.
  void poll(StoreReads& reads);
  // gRPC called OnDone: the poller forgets this stream.
  bool done() const;

  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override;

 private:
  // What to do once the lock is released (gRPC is never called with mu_ held).
  struct Step {
    const luxbound::v1::WatchJobResponse* write = nullptr;
    std::optional<grpc::Status> finish;
  };
  void perform(const Step& step);
  // Sends `job` if it differs from the last job queued; the caller holds mu_.
  Step offer(luxbound::v1::Job job);
  // Ends the stream with `status`, now or after the write in flight; the caller holds mu_.
  Step end(grpc::Status status);
  // The stored job with the live progress of a running one.
  luxbound::v1::Job view(const JobRecord& record) const;

  const WatchSources sources_;
  const std::string tenant_;
  const std::string id_;
  const SteadyTime subscribed_at_;

  mutable std::mutex mu_;
  JobEvents::Subscription subscription_;
  bool started_ = false;          // the snapshot was read
  bool write_in_flight_ = false;  // in_flight_ belongs to gRPC until OnWriteDone
  bool finishing_ = false;        // Finish was called, or waits for the write
  std::optional<grpc::Status> finish_after_write_;
  bool done_ = false;
  luxbound::v1::WatchJobResponse in_flight_;
  std::optional<luxbound::v1::WatchJobResponse> pending_;  // the latest change not yet sent
  std::string last_queued_;                                // serialized Job last sent or pending
  bool terminal_queued_ = false;  // the job's final state is sent or pending
  SteadyTime last_store_read_;
  std::shared_ptr<WatchJobReactor> self_;  // released in OnDone
};

// A stream that ends at once with `status` (a bad name, an unknown caller).
grpc::ServerWriteReactor<luxbound::v1::WatchJobResponse>* finished_watch(grpc::Status status);

}  // namespace luxbound::service

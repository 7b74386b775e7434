#include "server/service/watch_job_reactor.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "server/service/grpc_status.h"
#include "server/service/job_id.h"
#include "server/service/live_job.h"
#include "server/service/service_limits.h"
#include "server/service/store_write_monitor.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using luxbound::v1::WatchJobResponse;

SteadyTime steady_now() { return std::chrono::steady_clock::now(); }

std::chrono::steady_clock::duration chrono(absl::Duration d) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      absl::ToChronoNanoseconds(d));
}

class FinishedWatch final : public grpc::ServerWriteReactor<WatchJobResponse> {
 public:
  explicit FinishedWatch(grpc::Status status) { Finish(std::move(status)); }
  void OnDone() override { delete this; }
};

}  // namespace

grpc::ServerWriteReactor<WatchJobResponse>* finished_watch(grpc::Status status) {
  return new FinishedWatch(std::move(status));
}

WatchJobReactor::WatchJobReactor(const WatchSources& sources, std::string tenant, std::string id,
                                 JobEvents::Subscription subscription)
    : sources_(sources),
      tenant_(std::move(tenant)),
      id_(std::move(id)),
      subscribed_at_(steady_now()),
      subscription_(std::move(subscription)) {}

void WatchJobReactor::hold_until_done(std::shared_ptr<WatchJobReactor> self) {
  std::lock_guard lock(mu_);
  self_ = std::move(self);
}

bool WatchJobReactor::done() const {
  std::lock_guard lock(mu_);
  return done_;
}

Job WatchJobReactor::view(const JobRecord& record) const {
  return live_job(record, *sources_.running);
}

void WatchJobReactor::poll(StoreReads& reads) {
  // Only the poller calls this, so started_ and last_store_read_ are its own; mu_ guards
  // what the gRPC reactions share, and is released around the store read.
  std::optional<SteadyTime> read_after;
  Step step;
  {
    std::lock_guard lock(mu_);
    if (finishing_ || done_ || terminal_queued_) return;
    if (!started_) {
      read_after = subscribed_at_;  // the snapshot: read after subscribing
    } else if (const absl::Status& unwritable = reads.write_status(); !unwritable.ok()) {
      // The job's progress and outcome cannot be stored now: say so rather than go quiet.
      step = end(to_grpc_status(absl::UnavailableError(absl::StrCat(
          store_unwritable_message(unwritable), "; ", job_name(id_),
          " keeps its place and its outcome is stored once the store can write; watch it "
          "again later"))));
    } else {
      Job job;
      switch (subscription_.poll(&job)) {
        case JobEvents::Subscription::Wait::kClosed:
          step = end(to_grpc_status(
              absl::UnavailableError("the server is shutting down; the job stays in the store; "
                                     "watch it again after the restart")));
          break;
        case JobEvents::Subscription::Wait::kEvent:
          step = offer(std::move(job));
          break;
        case JobEvents::Subscription::Wait::kTimeout: {
          // Normally every change is broadcast; the store catches anything that was not. A
          // job running on another replica is followed through the store, at its heartbeats'
          // pace.
          const absl::Duration refresh =
              sources_.running->contains(id_) ? kWatchStoreRefresh : sources_.remote_refresh;
          const SteadyTime now = steady_now();
          if (now - last_store_read_ >= chrono(refresh)) {
            last_store_read_ = now;
            read_after = now - chrono(kWatchWakeInterval);  // another stream's fresh read will do
          }
          break;
        }
      }
    }
  }
  if (read_after) {
    absl::StatusOr<JobRecord> record = reads.get(id_, *read_after);
    std::lock_guard lock(mu_);
    if (finishing_ || done_) return;
    if (!started_) {
      started_ = true;
      last_store_read_ = steady_now();
      if (record.ok() && record->tenant != tenant_) record = job_not_found(id_);
    }
    step = record.ok() ? offer(view(*record)) : end(to_grpc_status(record.status()));
  }
  perform(step);
}

WatchJobReactor::Step WatchJobReactor::offer(Job job) {
  std::string bytes = job.SerializeAsString();
  if (bytes == last_queued_) return {};
  last_queued_ = std::move(bytes);
  terminal_queued_ = is_terminal(job.state());
  WatchJobResponse response;
  *response.mutable_job() = std::move(job);
  if (write_in_flight_) {
    pending_ = std::move(response);  // replaces an older change not yet sent
    return {};
  }
  write_in_flight_ = true;
  in_flight_ = std::move(response);
  Step step;
  step.write = &in_flight_;
  return step;
}

WatchJobReactor::Step WatchJobReactor::end(grpc::Status status) {
  if (finishing_) return {};
  finishing_ = true;
  if (write_in_flight_) {
    finish_after_write_ = std::move(status);
    return {};
  }
  Step step;
  step.finish = std::move(status);
  return step;
}

void WatchJobReactor::perform(const Step& step) {
  if (step.write != nullptr) StartWrite(step.write);
  if (step.finish) Finish(*step.finish);
}

void WatchJobReactor::OnWriteDone(bool ok) {
  Step step;
  {
    std::lock_guard lock(mu_);
    write_in_flight_ = false;
    if (finish_after_write_) {
      step.finish = *std::exchange(finish_after_write_, std::nullopt);
    } else if (!ok) {
      step = end(grpc::Status(grpc::StatusCode::CANCELLED, "the client went away"));
    } else if (pending_) {
      in_flight_ = *std::exchange(pending_, std::nullopt);
      write_in_flight_ = true;
      step.write = &in_flight_;
    } else if (terminal_queued_) {
      step = end(grpc::Status::OK);
    }
  }
  perform(step);
}

void WatchJobReactor::OnCancel() {
  Step step;
  {
    std::lock_guard lock(mu_);
    step = end(
        grpc::Status(grpc::StatusCode::CANCELLED, "the client went away or its deadline passed"));
  }
  perform(step);
}

void WatchJobReactor::OnDone() {
  std::shared_ptr<WatchJobReactor> last_reference;
  {
    std::lock_guard lock(mu_);
    done_ = true;
    last_reference = std::move(self_);
  }
  // `last_reference` may delete this on return: nothing may follow.
}

}  // namespace luxbound::service

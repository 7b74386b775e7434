#include "load/stream_hold.h"

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "server/service/watch_job_poller.h"
#include "service/grpc_test_client.h"

namespace luxbound::load {
namespace {

namespace t = luxbound::service::testing;
using luxbound::v1::Job;
using Clock = std::chrono::steady_clock;

// A channel with a connection of its own: channels with equal arguments share one otherwise.
std::shared_ptr<grpc::Channel> own_connection(const std::string& address) {
  grpc::ChannelArguments args;
  args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
}

constexpr size_t kErrorsKept = 5;

// What the streams report, shared by all of them (their reactions run on gRPC's threads).
struct Tally {
  std::mutex mu;
  std::condition_variable changed;
  int held = 0;
  int ended = 0;
  int cancelled = 0;  // ended OK with the job CANCELLED
  int error_count = 0;
  std::vector<std::string> errors;
};

// One WatchJob stream on the client's callback API: no thread of its own, so that the
// generator can hold as many streams as the server (its own threads would limit it first).
class HeldStream final : public grpc::ClientReadReactor<luxbound::v1::WatchJobResponse> {
 public:
  HeldStream(t::Stub& stub, const std::string& job_name, double deadline_seconds, int index,
             Tally* tally)
      : index_(index), tally_(tally) {
    context_.set_deadline(t::in_seconds(deadline_seconds));
    request_.set_name(job_name);
    stub.async()->WatchJob(&context_, &request_, this);
    StartRead(&response_);
    StartCall();
  }

  void OnReadDone(bool ok) override {
    if (!ok) return;  // the stream ends: OnDone follows
    if (last_ == Job::STATE_UNSPECIFIED) {
      std::lock_guard lock(tally_->mu);
      ++tally_->held;
      tally_->changed.notify_all();
    }
    last_ = response_.job().state();
    StartRead(&response_);
  }

  void OnDone(const grpc::Status& status) override {
    std::lock_guard lock(tally_->mu);
    ++tally_->ended;
    if (status.ok() && last_ == Job::CANCELLED) {
      ++tally_->cancelled;
    } else {
      ++tally_->error_count;
      if (tally_->errors.size() < kErrorsKept) {
        tally_->errors.push_back("stream " + std::to_string(index_) + ": " +
                                 std::to_string(status.error_code()) + " " +
                                 status.error_message() + ", last state " + Job::State_Name(last_));
      }
    }
    tally_->changed.notify_all();
  }

 private:
  const int index_;
  Tally* tally_;
  grpc::ClientContext context_;
  luxbound::v1::WatchJobRequest request_;
  luxbound::v1::WatchJobResponse response_;
  Job::State last_ = Job::STATE_UNSPECIFIED;  // OnReadDone's only
};

}  // namespace

StreamHold hold_streams(const std::string& address, pid_t server_pid, const std::string& job_name,
                        int streams, double wait_seconds) {
  StreamHold hold;
  hold.requested = streams;
  Tally tally;
  std::vector<std::unique_ptr<t::Stub>> stubs;
  for (int i = 0; i < streams; i += kStreamsPerConnection) {
    stubs.push_back(luxbound::v1::LightingAnalysis::NewStub(own_connection(address)));
  }
  const auto start = Clock::now();
  const auto wait = std::chrono::milliseconds(static_cast<int64_t>(1e3 * wait_seconds));
  std::vector<std::unique_ptr<HeldStream>> held_streams;
  held_streams.reserve(streams);
  for (int i = 0; i < streams; ++i) {
    held_streams.push_back(std::make_unique<HeldStream>(*stubs[i / kStreamsPerConnection], job_name,
                                                        3 * wait_seconds, i, &tally));
  }
  {
    std::unique_lock lock(tally.mu);
    tally.changed.wait_until(lock, start + wait,
                             [&] { return tally.held + tally.ended >= streams; });
    hold.held = tally.held;
  }
  hold.seconds_to_hold = std::chrono::duration<double>(Clock::now() - start).count();
  hold.server_while_held = read_proc_status(server_pid);
  // What keeping them costs the poller (its tick polls every stream) while nothing changes
  // but the job's progress.
  const double poller_before = thread_cpu_seconds(server_pid, service::kWatchPollerThreadName);
  if (poller_before >= 0) {
    std::this_thread::sleep_for(
        std::chrono::milliseconds(static_cast<int64_t>(1e3 * kIdleHoldSeconds)));
    const double poller_after = thread_cpu_seconds(server_pid, service::kWatchPollerThreadName);
    if (poller_after >= 0)
      hold.poller_cpu_share = (poller_after - poller_before) / kIdleHoldSeconds;
  }

  auto stub = t::make_stub(address);
  grpc::ClientContext context;
  context.set_deadline(t::in_seconds(wait_seconds));
  luxbound::v1::CancelJobRequest cancel;
  cancel.set_name(job_name);
  Job job;
  const grpc::Status cancel_status = stub->CancelJob(&context, cancel, &job);
  std::unique_lock lock(tally.mu);
  if (!cancel_status.ok()) tally.errors.push_back("CancelJob: " + cancel_status.error_message());
  // Each stream ends by its deadline at the latest.
  tally.changed.wait(lock, [&] { return tally.ended == streams; });
  hold.ended_cancelled = tally.cancelled;
  hold.error_count = tally.error_count;
  hold.errors = tally.errors;
  return hold;
}

}  // namespace luxbound::load

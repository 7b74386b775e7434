#include "load/stream_hold.h"

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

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

}  // namespace

StreamHold hold_streams(const std::string& address, pid_t server_pid, const std::string& job_name,
                        int streams, double wait_seconds) {
  StreamHold hold;
  hold.requested = streams;
  std::atomic<int> held{0}, cancelled{0};
  std::mutex mu;
  std::vector<std::unique_ptr<t::Stub>> stubs;
  for (int i = 0; i < streams; i += kStreamsPerConnection) {
    stubs.push_back(luxbound::v1::LightingAnalysis::NewStub(own_connection(address)));
  }
  const auto start = Clock::now();
  std::vector<std::thread> threads;
  threads.reserve(streams);
  for (int i = 0; i < streams; ++i) {
    threads.emplace_back([&, i] {
      grpc::ClientContext context;
      context.set_deadline(t::in_seconds(3 * wait_seconds));
      luxbound::v1::WatchJobRequest request;
      request.set_name(job_name);
      auto reader = stubs[i / kStreamsPerConnection]->WatchJob(&context, request);
      luxbound::v1::WatchJobResponse response;
      bool first = true;
      Job::State last = Job::STATE_UNSPECIFIED;
      while (reader->Read(&response)) {
        if (first) ++held;
        first = false;
        last = response.job().state();
      }
      const grpc::Status status = reader->Finish();
      if (status.ok() && last == Job::CANCELLED) {
        ++cancelled;
        return;
      }
      std::lock_guard lock(mu);
      ++hold.error_count;
      if (hold.errors.size() < kErrorsKept) {
        hold.errors.push_back("stream " + std::to_string(i) + ": " +
                              std::to_string(status.error_code()) + " " + status.error_message() +
                              ", last state " + Job::State_Name(last));
      }
    });
  }
  const auto hold_end = start + std::chrono::milliseconds(static_cast<int64_t>(1e3 * wait_seconds));
  while (held < streams && Clock::now() < hold_end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  hold.seconds_to_hold = std::chrono::duration<double>(Clock::now() - start).count();
  hold.held = held;
  hold.server_while_held = read_proc_status(server_pid);

  auto stub = t::make_stub(address);
  grpc::ClientContext context;
  context.set_deadline(t::in_seconds(wait_seconds));
  luxbound::v1::CancelJobRequest cancel;
  cancel.set_name(job_name);
  Job job;
  const grpc::Status cancel_status = stub->CancelJob(&context, cancel, &job);
  if (!cancel_status.ok()) {
    std::lock_guard lock(mu);
    hold.errors.push_back("CancelJob: " + cancel_status.error_message());
  }
  for (std::thread& thread : threads) thread.join();  // each ends by its deadline at the latest
  hold.ended_cancelled = cancelled;
  return hold;
}

}  // namespace luxbound::load

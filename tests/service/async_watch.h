// WatchJob streams on the gRPC client's callback API, for tests that open hundreds of them:
// no client thread per stream, so that the test's own threads do not hide the server's.
#pragma once

#include <dirent.h>
#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "luxbound/v1/service.grpc.pb.h"

namespace luxbound::service::testing {

class AsyncWatch final : public grpc::ClientReadReactor<luxbound::v1::WatchJobResponse> {
 public:
  // Opens the stream at once; `deadline_seconds` bounds it.
  AsyncWatch(luxbound::v1::LightingAnalysis::Stub& stub, const std::string& job_name,
             double deadline_seconds = 60) {
    context_.set_deadline(std::chrono::system_clock::now() +
                          std::chrono::milliseconds(static_cast<int64_t>(1e3 * deadline_seconds)));
    request_.set_name(job_name);
    stub.async()->WatchJob(&context_, &request_, this);
    StartRead(&response_);
    StartCall();
  }

  void cancel() { context_.TryCancel(); }

  // Waits until at least `count` messages arrived or the stream ended; says whether they did.
  bool wait_for_events(size_t count, double seconds) {
    std::unique_lock lock(mu_);
    changed_.wait_for(lock, std::chrono::milliseconds(static_cast<int64_t>(1e3 * seconds)),
                      [&] { return events_.size() >= count || done_; });
    return events_.size() >= count;
  }
  // Waits for the end; says whether it came.
  bool wait_done(double seconds) {
    std::unique_lock lock(mu_);
    return changed_.wait_for(lock, std::chrono::milliseconds(static_cast<int64_t>(1e3 * seconds)),
                             [&] { return done_; });
  }
  std::vector<luxbound::v1::Job> events() const {
    std::lock_guard lock(mu_);
    return events_;
  }
  grpc::Status status() const {  // after wait_done()
    std::lock_guard lock(mu_);
    return status_;
  }

  void OnReadDone(bool ok) override {
    if (!ok) return;  // OnDone follows
    {
      std::lock_guard lock(mu_);
      events_.push_back(response_.job());
    }
    changed_.notify_all();
    StartRead(&response_);
  }
  void OnDone(const grpc::Status& status) override {
    // Notified under the lock: a waiter may destroy this as soon as it sees done_.
    std::lock_guard lock(mu_);
    status_ = status;
    done_ = true;
    changed_.notify_all();
  }

 private:
  grpc::ClientContext context_;
  luxbound::v1::WatchJobRequest request_;
  luxbound::v1::WatchJobResponse response_;
  mutable std::mutex mu_;
  std::condition_variable changed_;
  std::vector<luxbound::v1::Job> events_;
  grpc::Status status_;
  bool done_ = false;
};

// The number of threads of process `pid` ("self" for this one), from /proc/PID/task.
inline int thread_count(const std::string& pid = "self") {
  DIR* dir = opendir(("/proc/" + pid + "/task").c_str());
  if (dir == nullptr) return -1;
  int threads = 0;
  while (const dirent* entry = readdir(dir)) {
    if (entry->d_name[0] != '.') ++threads;
  }
  closedir(dir);
  return threads;
}

}  // namespace luxbound::service::testing

// Samples a process's /proc status on a thread of its own every few milliseconds, keeping the
// peaks, until it is destroyed.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <thread>

#include "load/proc_status.h"

namespace luxbound::load {

class ServerSampler {
 public:
  explicit ServerSampler(pid_t pid, std::chrono::milliseconds every = std::chrono::milliseconds(50));
  ~ServerSampler();
  ServerSampler(const ServerSampler&) = delete;
  ServerSampler& operator=(const ServerSampler&) = delete;

  int64_t peak_rss_bytes() const { return peak_rss_.load(); }
  int peak_threads() const { return peak_threads_.load(); }
  // True once a sample found the process gone.
  bool saw_exit() const { return saw_exit_.load(); }

 private:
  void run(pid_t pid, std::chrono::milliseconds every);

  std::atomic<int64_t> peak_rss_{0};
  std::atomic<int> peak_threads_{0};
  std::atomic<bool> saw_exit_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace luxbound::load

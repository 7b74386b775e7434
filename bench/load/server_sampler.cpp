#include "load/server_sampler.h"

#include <algorithm>

namespace luxbound::load {

ServerSampler::ServerSampler(pid_t pid, std::chrono::milliseconds every)
    : thread_([this, pid, every] { run(pid, every); }) {}

ServerSampler::~ServerSampler() {
  stop_ = true;
  thread_.join();
}

void ServerSampler::run(pid_t pid, std::chrono::milliseconds every) {
  while (!stop_) {
    const ProcStatus status = read_proc_status(pid);
    if (!status.alive) {
      saw_exit_ = true;
    } else {
      peak_rss_ = std::max(peak_rss_.load(), status.rss_bytes);
      peak_threads_ = std::max(peak_threads_.load(), status.threads);
    }
    std::this_thread::sleep_for(every);
  }
}

}  // namespace luxbound::load

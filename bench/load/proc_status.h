// A process's resident memory and thread count from /proc/PID/status (Linux).
#pragma once

#include <sys/types.h>

#include <cstdint>

namespace luxbound::load {

struct ProcStatus {
  int64_t rss_bytes = 0;  // VmRSS
  int threads = 0;        // Threads
  bool alive = false;     // the file could be read
};

ProcStatus read_proc_status(pid_t pid);

}  // namespace luxbound::load

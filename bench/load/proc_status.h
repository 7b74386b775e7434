// A process's resident memory and thread count from /proc/PID/status, and one of its threads'
// CPU time from /proc/PID/task (Linux).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace luxbound::load {

struct ProcStatus {
  int64_t rss_bytes = 0;  // VmRSS
  int threads = 0;        // Threads
  bool alive = false;     // the file could be read
};

ProcStatus read_proc_status(pid_t pid);

// The CPU time (user + system) of the thread of `pid` named `name` (/proc/PID/task/*/comm),
// in seconds; -1 if there is none.
double thread_cpu_seconds(pid_t pid, const std::string& name);

}  // namespace luxbound::load

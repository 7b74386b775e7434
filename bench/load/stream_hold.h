// How many WatchJob streams a server holds at once: `streams` clients (callback streams of
// the gRPC client, no thread each, spread over connections of kStreamsPerConnection) watch one
// RUNNING job; a stream is held
// once its first message (the job's snapshot) arrives. Then the job is cancelled, and every
// held stream should end with the CANCELLED job and an OK status.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "load/proc_status.h"

namespace luxbound::load {

inline constexpr int kStreamsPerConnection = 100;

struct StreamHold {
  int requested = 0;
  int held = 0;                     // got their snapshot within the wait
  int ended_cancelled = 0;          // ended OK with the job CANCELLED after the cancel
  std::vector<std::string> errors;  // the first few streams that ended otherwise
  int error_count = 0;
  double seconds_to_hold = 0;    // first stream opened to the last snapshot (or the wait's end)
  ProcStatus server_while_held;  // sampled with every stream held
  // The share of a core the server's WatchJob poller thread used over kIdleHoldSeconds with
  // every stream held; -1 without such a thread (the synchronous WatchJob).
  double poller_cpu_share = -1;
};

inline constexpr double kIdleHoldSeconds = 5;

// `job_name` must be RUNNING and stay so until this cancels it; `wait_seconds` bounds each
// phase (holding, ending).
StreamHold hold_streams(const std::string& address, pid_t server_pid, const std::string& job_name,
                        int streams, double wait_seconds);

}  // namespace luxbound::load

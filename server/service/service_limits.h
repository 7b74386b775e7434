// The service's fixed limits and intervals, in one place so that the proto comments, the
// README and the code agree.
#pragma once

#include <cstddef>
#include <cstdint>

#include "absl/time/time.h"

namespace luxbound::service {

// Largest request or response message by default (--max-message-bytes): a scene of 1 M
// triangles is about 100 MiB as polygons and about 30 MiB as a mesh.
inline constexpr int64_t kDefaultMaxMessageBytes = int64_t{256} << 20;

// ListJobs page sizes (AIP-158): 0 asks for the default; more than the maximum is coerced.
inline constexpr int kDefaultPageSize = 50;
inline constexpr int kMaxPageSize = 1000;

// SubmitJobRequest.request_id: 1 to this many printable ASCII characters, no spaces.
inline constexpr int kMaxRequestIdLength = 128;

// Job.scene_name keeps at most this many bytes of Scene.name (cut at a UTF-8 boundary): the
// name is free text of any length, the job's metadata is read by every ListJobs.
inline constexpr size_t kMaxSceneNameBytes = 1024;

// Log lines quote at most this many bytes of a scene name.
inline constexpr size_t kMaxLoggedNameBytes = 80;

// A job whose run's lease expired this many times in a row (the server running it died each
// time) fails with ABORTED instead of being re-queued again: it may be what kills the server.
inline constexpr int kMaxCrashRequeues = 3;

// An outcome the store could not write (a full disk) is retried after this pause, doubling
// up to the maximum, until it is stored or the server stops.
inline constexpr absl::Duration kOutcomeRetryFirstPause = absl::Milliseconds(100);
inline constexpr absl::Duration kOutcomeRetryMaxPause = absl::Seconds(5);

// While the job store cannot write, a small write is tried this often to notice that it can
// again (health back to SERVING) even when no outcome is waiting.
inline constexpr absl::Duration kStoreProbeInterval = absl::Seconds(1);

// --lease-seconds: at least a heartbeat's worth of slack (heartbeats come every quarter of
// it), at most an hour.
inline constexpr absl::Duration kMinLease = absl::Milliseconds(500);
inline constexpr absl::Duration kMaxLease = absl::Hours(1);

// Idle workers look for queued jobs at least this often (besides being woken on submit).
inline constexpr absl::Duration kWorkerPollInterval = absl::Seconds(1);

// The WatchJob poller (watch_job_poller.h) polls every stream this often: the store's write
// status, and whether its re-read of the store is due; a stream re-reads the store this
// often in case a change was not broadcast (for a job running on another replica: at the
// heartbeat's pace, LeaseTerms::heartbeat). Reads of one job younger than the interval are
// shared by its streams.
inline constexpr absl::Duration kWatchWakeInterval = absl::Milliseconds(200);
inline constexpr absl::Duration kWatchStoreRefresh = absl::Seconds(5);

// Finished jobs past the retention are deleted by a sweep this often.
inline constexpr absl::Duration kRetentionSweepInterval = absl::Minutes(1);

// The tokens file is checked for changes this often (SIGHUP reloads at once).
inline constexpr absl::Duration kTokenFilePollInterval = absl::Seconds(1);

// Each field violation's path and description are cut to this many bytes (they may quote the
// client's input, such as an unknown id of any length).
inline constexpr size_t kMaxViolationTextBytes = 1024;

// After draining, in-flight RPCs get this long before gRPC cancels them.
inline constexpr absl::Duration kRpcShutdownGrace = absl::Seconds(2);

}  // namespace luxbound::service

// One job's run on a worker thread: the stored scene and targets to the engine, the solve
// with cancellation and progress (to the watchers at every round; to the store with the
// lease's heartbeats, lease_keeper.h), and the outcome to the store under the run's lease.
#pragma once

#include "server/service/job_events.h"
#include "server/service/job_store.h"
#include "server/service/lease_keeper.h"
#include "server/service/running_jobs.h"

namespace luxbound::service {

struct JobRunnerContext {
  JobStore* store;
  JobEvents* events;
  RunningJobs* running;
  int threads_per_job = 1;  // SolveOptions.threads
  LeaseTerms lease;         // claims are leased to lease.replica for lease.lease
};

// Runs `claimed` (RUNNING in the store) to its end: SUCCEEDED with the result, FAILED with
// the error, CANCELLED after CancelJob, or back to QUEUED when a shutdown stopped it
// (RunningJobs::cancel_all). While the store cannot write (UNAVAILABLE: a full disk) the
// outcome is retried with a growing pause; only a shutdown ends the retries, and then the job
// stays RUNNING in the store until its lease expires and a replica re-queues it. A run that
// lost its lease (the heartbeats say so) stops and stores nothing: the job runs elsewhere.
void run_job(ClaimedJob claimed, const JobRunnerContext& context);

}  // namespace luxbound::service

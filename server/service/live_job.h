// A job as the API shows it: the stored record with the live progress of a job that this
// server is running (the store's copy of the progress comes with each heartbeat only).
#pragma once

#include "luxbound/v1/service.pb.h"
#include "server/service/job_store.h"
#include "server/service/running_jobs.h"

namespace luxbound::service {

luxbound::v1::Job live_job(const JobRecord& record, RunningJobs& running);

}  // namespace luxbound::service

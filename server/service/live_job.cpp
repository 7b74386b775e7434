#include "server/service/live_job.h"

#include <optional>
#include <utility>

#include "server/service/job_proto.h"

namespace luxbound::service {

luxbound::v1::Job live_job(const JobRecord& record, RunningJobs& running) {
  luxbound::v1::Job job = to_job(record);
  if (record.state == luxbound::v1::Job::RUNNING) {
    if (std::optional<luxbound::v1::JobProgress> live = running.progress(record.id)) {
      *job.mutable_progress() = *std::move(live);
    }
  }
  return job;
}

}  // namespace luxbound::service

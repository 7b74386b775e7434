#include "server/service/job_store_status.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "server/service/job_id.h"

namespace luxbound::service {

absl::Status wrong_state(std::string_view id, JobState state, std::string_view needed) {
  return absl::FailedPreconditionError(absl::StrCat(
      job_name(id), " is ", luxbound::v1::Job::State_Name(state), "; ", std::string(needed)));
}

absl::Status lease_lost(const JobRecord& job, const RunLease& run) {
  if (job.state != luxbound::v1::Job::RUNNING) {
    return wrong_state(job.id, job.state, "only its RUNNING run can end it");
  }
  return absl::FailedPreconditionError(absl::StrCat(
      job_name(job.id), " is RUNNING as attempt ", job.attempts, " on ", job.lease_replica,
      ", not as attempt ", run.attempt, " on ", run.replica, " (that run's lease expired)"));
}

absl::StatusOr<std::string> result_of(absl::StatusOr<std::optional<std::string>> stored) {
  if (!stored.ok()) return stored.status();
  return std::move(stored)->value_or(std::string());
}

absl::StatusOr<std::string> solution_of(std::string_view id,
                                        absl::StatusOr<std::optional<std::string>> stored) {
  if (!stored.ok()) return stored.status();
  if (!stored->has_value()) {
    return absl::FailedPreconditionError(
        absl::StrCat(job_name(id),
                     " has no stored solution (it finished before maps existed); submit it again"));
  }
  return std::move(**stored);
}

}  // namespace luxbound::service

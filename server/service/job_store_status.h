// The errors and reads that both job stores (SQLite, PostgreSQL) answer alike.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "server/service/job_store.h"

namespace luxbound::service {

// FAILED_PRECONDITION: job `id` is in `state`, and what the call needed.
absl::Status wrong_state(std::string_view id, JobState state, std::string_view needed);

// Why `run` may not change `job` (its lease expired and the job moved on).
absl::Status lease_lost(const JobRecord& job, const RunLease& run);

// GetResult's and RenderMap's answers from a store's read of a SUCCEEDED job's value (absent
// for a job that stored none).
absl::StatusOr<std::string> result_of(absl::StatusOr<std::optional<std::string>> stored);
absl::StatusOr<std::string> solution_of(std::string_view id,
                                        absl::StatusOr<std::optional<std::string>> stored);

}  // namespace luxbound::service

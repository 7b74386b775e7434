// Job ids and the API's job names ("jobs/{id}").
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace luxbound::service {

inline constexpr int kJobIdLength = 16;

// 16 random lowercase hex digits (64 bits: collisions are retried by the store anyway).
std::string new_job_id();

// "jobs/" + id.
std::string job_name(std::string_view id);

// NOT_FOUND "jobs/{id} not found": for an unknown job and for another tenant's job alike, so
// that the answer does not tell whether the job exists.
absl::Status job_not_found(std::string_view id);

// The id of "jobs/{id}"; INVALID_ARGUMENT (message without a field name) for anything else.
absl::StatusOr<std::string> job_id_from_name(std::string_view name);

}  // namespace luxbound::service

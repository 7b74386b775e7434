#include "server/service/tenant_quotas.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "luxbound/scene.h"

namespace luxbound::service {
namespace {

template <typename T>
absl::Status cap(std::string_view field, std::string_view limit, T cap_value, T engine_default,
                 T requested, T* out) {
  if (cap_value <= 0) return absl::OkStatus();
  if (requested > cap_value) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "targets.budget.", std::string(field), " = ", requested, " is above the server's limit ",
        std::string(limit), " = ", cap_value, "; ask for at most that"));
  }
  if (requested == 0 && engine_default > cap_value) *out = cap_value;
  return absl::OkStatus();
}

}  // namespace

Admission admission(const TenantQuotas& quotas) {
  return Admission{quotas.max_active_jobs, quotas.max_stored_bytes};
}

absl::Status apply_job_caps(const TenantQuotas& quotas, luxbound::v1::Budget* budget) {
  const luxbound::Budget defaults;
  double seconds = budget->max_seconds();
  int64_t elements = budget->max_elements(), memory = budget->max_memory_bytes();
  if (absl::Status s = cap("max_seconds", "job-max-seconds", quotas.max_job_seconds,
                           defaults.max_seconds, budget->max_seconds(), &seconds);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = cap("max_elements", "job-max-elements", quotas.max_job_elements,
                           defaults.max_elements, budget->max_elements(), &elements);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = cap("max_memory_bytes", "job-max-memory-bytes", quotas.max_job_memory_bytes,
                           defaults.max_memory_bytes, budget->max_memory_bytes(), &memory);
      !s.ok()) {
    return s;
  }
  budget->set_max_seconds(seconds);
  budget->set_max_elements(elements);
  budget->set_max_memory_bytes(memory);
  return absl::OkStatus();
}

absl::Status check_quotas(const TenantQuotas& quotas) {
  if (quotas.max_active_jobs < 0 || quotas.max_stored_bytes < 0 || quotas.max_job_elements < 0 ||
      quotas.max_job_memory_bytes < 0 || !(quotas.max_job_seconds >= 0) ||
      !std::isfinite(quotas.max_job_seconds)) {
    return absl::InvalidArgumentError("quotas and job caps must be finite and >= 0 (0: none)");
  }
  return absl::OkStatus();
}

}  // namespace luxbound::service

// Per-tenant quotas and per-job budget caps (server flags / TOML keys of the same names).
// Every tenant gets the same limits, counted separately; in single-tenant mode they apply to
// the one tenant. 0 turns a limit off.
#pragma once

#include <cstdint>

#include "absl/status/status.h"
#include "luxbound/v1/scene.pb.h"
#include "server/service/job_store.h"

namespace luxbound::service {

struct TenantQuotas {
  // tenant-max-active-jobs: QUEUED + RUNNING jobs of one tenant.
  int64_t max_active_jobs = 1000;
  // tenant-max-stored-bytes: scenes, targets, results and solutions of one tenant's jobs.
  // Checked at submission (a result stored later may take a tenant above it; then its next
  // submission is refused until jobs are deleted or expire).
  int64_t max_stored_bytes = int64_t{16} << 30;
  // job-max-seconds, job-max-elements, job-max-memory-bytes: the most a job's
  // targets.budget may ask for.
  double max_job_seconds = 3600;
  int64_t max_job_elements = 5'000'000;
  int64_t max_job_memory_bytes = int64_t{16} << 30;
};

// The store's share of the quotas.
Admission admission(const TenantQuotas& quotas);

// Applies the per-job caps to `budget`. Chosen behaviour: a request that asks for more than
// a cap is refused, RESOURCE_EXHAUSTED naming the field, the cap's name and its value (a
// client learns at once instead of getting less than it asked for). A field left 0 (the
// engine's default) gets the cap where the cap is below that default, so the job stays
// within it.
absl::Status apply_job_caps(const TenantQuotas& quotas, luxbound::v1::Budget* budget);

// INVALID_ARGUMENT if a limit is negative or not finite.
absl::Status check_quotas(const TenantQuotas& quotas);

}  // namespace luxbound::service

#include "server/service/tenant_quotas.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace luxbound::service {
namespace {

using ::testing::HasSubstr;

TEST(JobCaps, ARequestAboveACapIsResourceExhaustedNamingFieldCapAndValue) {
  TenantQuotas quotas;
  quotas.max_job_seconds = 60;
  quotas.max_job_elements = 1000;
  quotas.max_job_memory_bytes = 1 << 20;
  luxbound::v1::Budget budget;
  budget.set_max_seconds(61);
  absl::Status s = apply_job_caps(quotas, &budget);
  EXPECT_EQ(s.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(s.message(), HasSubstr("targets.budget.max_seconds = 61"));
  EXPECT_THAT(s.message(), HasSubstr("job-max-seconds = 60"));

  budget.Clear();
  budget.set_max_elements(1001);
  s = apply_job_caps(quotas, &budget);
  EXPECT_THAT(s.message(), HasSubstr("job-max-elements = 1000"));

  budget.Clear();
  budget.set_max_memory_bytes((1 << 20) + 1);
  s = apply_job_caps(quotas, &budget);
  EXPECT_THAT(s.message(), HasSubstr("job-max-memory-bytes = 1048576"));
}

TEST(JobCaps, UnsetFieldsGetTheCapWhenItIsBelowTheEngineDefault) {
  TenantQuotas quotas;
  quotas.max_job_seconds = 60;           // below the engine's 600 s
  quotas.max_job_elements = 10'000'000;  // above the engine's 200000: the default stays
  quotas.max_job_memory_bytes = 0;       // no cap
  luxbound::v1::Budget budget;
  ASSERT_TRUE(apply_job_caps(quotas, &budget).ok());
  EXPECT_EQ(budget.max_seconds(), 60);
  EXPECT_EQ(budget.max_elements(), 0);
  EXPECT_EQ(budget.max_memory_bytes(), 0);
}

TEST(JobCaps, RequestsAtOrBelowTheCapsAreKept) {
  TenantQuotas quotas;
  quotas.max_job_seconds = 60;
  luxbound::v1::Budget budget;
  budget.set_max_seconds(60);
  budget.set_max_elements(123);
  ASSERT_TRUE(apply_job_caps(quotas, &budget).ok());
  EXPECT_EQ(budget.max_seconds(), 60);
  EXPECT_EQ(budget.max_elements(), 123);
}

TEST(Quotas, NegativeOrInfiniteLimitsAreInvalid) {
  TenantQuotas quotas;
  EXPECT_TRUE(check_quotas(quotas).ok());
  quotas.max_active_jobs = -1;
  EXPECT_EQ(check_quotas(quotas).code(), absl::StatusCode::kInvalidArgument);
  quotas = TenantQuotas();
  quotas.max_job_seconds = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_quotas(quotas).code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace luxbound::service

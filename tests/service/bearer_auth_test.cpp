#include "server/service/bearer_auth.h"

#include <gtest/gtest.h>

namespace luxbound::service {
namespace {

TEST(BearerToken, TakesTheTokenAfterTheSchemeInAnyCase) {
  EXPECT_EQ(bearer_token("Bearer abc"), "abc");
  EXPECT_EQ(bearer_token("bearer abc"), "abc");
  EXPECT_EQ(bearer_token("BEARER a.b-c"), "a.b-c");
}

TEST(BearerToken, RefusesOtherSchemesAndEmptyTokens) {
  EXPECT_FALSE(bearer_token("Basic abc").has_value());
  EXPECT_FALSE(bearer_token("Bearer ").has_value());
  EXPECT_FALSE(bearer_token("Bearer").has_value());
  EXPECT_FALSE(bearer_token("abc").has_value());
  EXPECT_FALSE(bearer_token("").has_value());
}

TEST(OpenMethods, OnlyTheHealthServiceIsOpen) {
  EXPECT_TRUE(is_open_method("/grpc.health.v1.Health/Check"));
  EXPECT_TRUE(is_open_method("/grpc.health.v1.Health/Watch"));
  EXPECT_FALSE(is_open_method("/luxbound.v1.LightingAnalysis/ListJobs"));
  EXPECT_FALSE(is_open_method("/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo"));
  EXPECT_FALSE(is_open_method("/grpc.health.v1.HealthX/Check"));
}

}  // namespace
}  // namespace luxbound::service

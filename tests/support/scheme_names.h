// Test names for suites run once per scheme of interreflection bounds (MATH.md 4 and 6).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "luxbound/scene.h"

namespace luxbound::testing {

inline std::string scheme_name(const ::testing::TestParamInfo<Scheme>& param) {
  return param.param == Scheme::kConstant ? "constant" : "residual";
}

}  // namespace luxbound::testing

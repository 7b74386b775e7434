// Tests of meets_targets (server/engine/src/solve/solver.cpp): which ranges count as met.
#include <gtest/gtest.h>

#include <limits>

#include "luxbound/solve.h"

namespace luxbound {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(MeetsTargets, NarrowFiniteRangesAreMet) {
  Targets relative;  // the default relative width, 10%
  EXPECT_TRUE(meets_targets({95, 100, 97}, relative));
  EXPECT_FALSE(meets_targets({80, 100, 90}, relative));
  Targets absolute;
  absolute.max_width_lux = 5;
  EXPECT_TRUE(meets_targets({0, 5, 2}, absolute));
  EXPECT_FALSE(meets_targets({0, 5.5, 2}, absolute));
}

// Overflowed bounds guarantee nothing. [0, Infinity] used to be met under a relative target:
// its infinite width is <= 10% of its infinite upper bound.
TEST(MeetsTargets, NonFiniteRangesAreNeverMet) {
  Targets relative;
  Targets absolute;
  absolute.max_width_lux = 1;
  Targets both;
  both.max_width_lux = 1;
  both.max_relative_width = 1;
  for (const Targets& targets : {relative, absolute, both}) {
    EXPECT_FALSE(meets_targets({kInf, kInf, kInf}, targets));
    EXPECT_FALSE(meets_targets({0, kInf, 1}, targets));
    EXPECT_FALSE(meets_targets({-kInf, 0, 0}, targets));
    EXPECT_FALSE(meets_targets({kNaN, kNaN, kNaN}, targets));
    EXPECT_FALSE(meets_targets({0, kNaN, 0}, targets));
  }
}

}  // namespace
}  // namespace luxbound

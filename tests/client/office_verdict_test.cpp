// The EN 12464-1 office verdict: PASS and FAIL only when the ranges decide it.
#include "client/office_verdict.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace luxbound::client {
namespace {

using ::testing::HasSubstr;

GridResult grid(Range average, Range uniformity) {
  GridResult g;
  g.id = "workplane";
  g.e_avg_lux = average;
  g.uniformity = uniformity;
  return g;
}

TEST(OfficeVerdict, PassesWhenBothLowerBoundsMeetTheRequirements) {
  const OfficeVerdict v = office_verdict(grid({500, 540, 520}, {0.6, 0.7, 0.65}));
  EXPECT_EQ(v.verdict, Verdict::kPass);
  EXPECT_THAT(v.reason, HasSubstr("E_avg 500.0\u2013540.0 lx (needs >= 500 lx): met"));
  EXPECT_THAT(v.reason, HasSubstr("U0 0.6000\u20130.7000 (needs >= 0.6): met"));
}

TEST(OfficeVerdict, FailsWhenAnUpperBoundMisses) {
  EXPECT_EQ(office_verdict(grid({400, 499.9, 450}, {0.7, 0.8, 0.75})).verdict, Verdict::kFail);
  EXPECT_EQ(office_verdict(grid({600, 700, 650}, {0.4, 0.59, 0.5})).verdict, Verdict::kFail);
  // A miss decides even when the other requirement is open.
  const OfficeVerdict v = office_verdict(grid({480, 520, 500}, {0.4, 0.59, 0.5}));
  EXPECT_EQ(v.verdict, Verdict::kFail);
  EXPECT_THAT(v.reason, HasSubstr("): open"));
  EXPECT_THAT(v.reason, HasSubstr("): missed"));
}

TEST(OfficeVerdict, IsUndecidedWhenARangeStraddlesARequirement) {
  EXPECT_EQ(office_verdict(grid({480, 520, 500}, {0.7, 0.8, 0.75})).verdict, Verdict::kUndecided);
  EXPECT_EQ(office_verdict(grid({510, 520, 515}, {0.55, 0.65, 0.6})).verdict, Verdict::kUndecided);
}

TEST(VerdictName, NamesEachVerdict) {
  EXPECT_EQ(verdict_name(Verdict::kPass), "PASS");
  EXPECT_EQ(verdict_name(Verdict::kFail), "FAIL");
  EXPECT_EQ(verdict_name(Verdict::kUndecided), "UNDECIDED");
}

}  // namespace
}  // namespace luxbound::client

// Ranges for people: about 3 significant digits, always rounded outward.
#include "client/range_format.h"

#include <gtest/gtest.h>

#include <limits>

namespace luxbound::client {
namespace {

TEST(RangeDecimals, ShowsThreeSignificantDigitsOfTheLargerEnd) {
  EXPECT_EQ(range_decimals(512, 538), 0);
  EXPECT_EQ(range_decimals(48.2, 49.7), 1);
  EXPECT_EQ(range_decimals(0.61, 0.66), 3);
  EXPECT_EQ(range_decimals(0.004, 0.006), 5);
  EXPECT_EQ(range_decimals(0, 0), 3);
  EXPECT_EQ(range_decimals(12345, 20000), 0);
  EXPECT_EQ(range_decimals(0.5, 1), 2);
  EXPECT_EQ(range_decimals(0, std::numeric_limits<double>::infinity()), 0);
}

TEST(FormatRounded, RoundsInTheAskedDirection) {
  EXPECT_EQ(format_rounded(512.9, 0, /*round_up=*/false), "512");
  EXPECT_EQ(format_rounded(512.1, 0, /*round_up=*/true), "513");
  EXPECT_EQ(format_rounded(0.6127, 3, false), "0.612");
  EXPECT_EQ(format_rounded(0.6121, 3, true), "0.613");
  EXPECT_EQ(format_rounded(0.7, 1, false), "0.7");  // exact decimals stay
  EXPECT_EQ(format_rounded(0.7, 1, true), "0.7");
  EXPECT_EQ(format_rounded(0.29, 2, false), "0.29");  // 0.29 * 100 < 29 in doubles
  EXPECT_EQ(format_rounded(0.29, 2, true), "0.29");
  EXPECT_EQ(format_rounded(-1e-300, 2, true), "0.00");  // no "-0.00"
  EXPECT_EQ(format_rounded(-1e-300, 2, false), "-0.01");
  EXPECT_EQ(format_rounded(std::numeric_limits<double>::infinity(), 2, true), "inf");
  EXPECT_EQ(format_rounded(std::numeric_limits<double>::quiet_NaN(), 2, true), "nan");
}

TEST(FormatRange, RoundsOutwardAroundAnEnDash) {
  EXPECT_EQ(format_range({512.4, 537.2, 525}), "512\u2013538");
  EXPECT_EQ(format_range({48.26, 49.71, 49}), "48.2\u201349.8");
  EXPECT_EQ(format_range({0.6127, 0.6551, 0.63}), "0.612\u20130.656");
  EXPECT_EQ(format_range({0.6127, 0.6551, 0.63}, 4), "0.6127\u20130.6551");
  EXPECT_EQ(format_range({512.4, 512.6, 512.5}), "512\u2013513");  // still contains it
}

TEST(FormatRange, AnExactValuePrintsOnce) {
  EXPECT_EQ(format_range({500, 500, 500}), "500");
  EXPECT_EQ(format_range({0, 0, 0}), "0.000");
}

}  // namespace
}  // namespace luxbound::client

#include <cmath>
#include <numbers>

#include "gtest/gtest.h"
#include "luxbound/photometry/photometry.h"

namespace luxbound::photometry {
namespace {

TEST(PhotometricSummaryTest, ConeDistribution) {
  // 1000 cd to 20 degrees, falling linearly to 0 at 40: half at 30 on each side.
  const IntensityDistribution d(PhotometricType::kC, {0}, {0, 20, 40, 180},
                                {{1000, 1000, 0, 0}});
  const PhotometricSummary s = summarize(d);
  EXPECT_DOUBLE_EQ(s.max_intensity_cd, 1000);
  EXPECT_NEAR(s.beam_angle_deg, 60, 0.021);  // sampled every 0.01 degree on each side
  EXPECT_NEAR(s.beam_angle_90_deg, 60, 0.021);
  EXPECT_NEAR(s.flux_lm, d.flux(), 0);
}

TEST(PhotometricSummaryTest, CosineDistributionFluxIsPiI0) {
  std::vector<double> g, v;
  for (int k = 0; k <= 900; ++k) {
    g.push_back(k * 0.1);
    v.push_back(1000 * std::cos(k * 0.1 * std::numbers::pi / 180));
  }
  const IntensityDistribution d(PhotometricType::kC, {0}, g, {v});
  // The interpolation error of a 0.1 degree table is far below 1e-5 of the flux.
  EXPECT_NEAR(summarize(d).flux_lm, 1000 * std::numbers::pi, 1e-5 * 1000 * std::numbers::pi);
  EXPECT_NEAR(summarize(d).beam_angle_deg, 120, 0.021);  // cos = 1/2 at 60 degrees
}

TEST(PhotometricSummaryTest, OffAxisPeakBracketsThePeak) {
  // Peak of 1000 at 40 degrees in C0, falling linearly to 0 at 20 and 60; C180 dark.
  const IntensityDistribution d(PhotometricType::kC, {0, 180, 360}, {0, 20, 40, 60, 90},
                                {{0, 0, 1000, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 1000, 0, 0}});
  EXPECT_NEAR(summarize(d).beam_angle_deg, 20, 0.021);  // half at 30 and 50
}

}  // namespace
}  // namespace luxbound::photometry

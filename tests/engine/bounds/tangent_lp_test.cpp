#include "src/bounds/tangent_lp.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace luxbound {
namespace {

TEST(TangentLp, MatchesABruteForceGrid) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<> d(-1, 1);
  const std::vector<Vec2> quad{{0, 0}, {1, 0}, {1.2, 0.8}, {-0.1, 1}};
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Affine2> fs;
    for (int k = 0; k < 2 + trial % 8; ++k) fs.push_back({d(rng), {d(rng), d(rng)}});
    const LpMaximum got = max_of_min(quad, fs);
    double brute = -1e300;
    for (int i = 0; i <= 200; ++i) {
      for (int j = 0; j <= 200; ++j) {
        // Bilinear sampling of the convex quad.
        const double s = i / 200.0, t = j / 200.0;
        const Vec2 p = quad[0] * ((1 - s) * (1 - t)) + quad[1] * (s * (1 - t)) + quad[2] * (s * t) +
                       quad[3] * ((1 - s) * t);
        double v = 1e300;
        for (const Affine2& f : fs) v = std::min(v, f.at(p));
        brute = std::max(brute, v);
      }
    }
    EXPECT_GE(got.value, brute - 1e-12) << trial;  // never below a feasible value
    EXPECT_LE(got.value, brute + 0.02) << trial;   // and attained (grid resolution)
  }
}

TEST(TangentLp, FindsTheInteriorApexOfAPyramid) {
  const std::vector<Vec2> square{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const std::vector<Affine2> planes{{1, {1, 0}}, {1, {-1, 0}}, {1, {0, 1}}, {1, {0, -1}}};
  const LpMaximum m = max_of_min(square, planes);
  EXPECT_DOUBLE_EQ(m.value, 1.0);
  EXPECT_NEAR(m.at.x, 0, 1e-15);
  EXPECT_NEAR(m.at.y, 0, 1e-15);
}

}  // namespace
}  // namespace luxbound

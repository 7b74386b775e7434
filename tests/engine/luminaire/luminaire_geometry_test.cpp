// The box of directions between two convex polygons (or a point and a polygon) against
// dense sampling of point pairs, with the photometric angles computed here.
#include "src/luminaire/luminaire_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/random_geometry.h"

namespace luxbound {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;

// A point of the convex polygon from barycentric-ish weights over its fan.
Vec3 sample(testing::RandomGeometry& g, const std::vector<Vec3>& v) {
  if (v.size() == 1) return v[0];
  const size_t i = 1 + static_cast<size_t>(g.integer(0, static_cast<int>(v.size()) - 3));
  double a = g.uniform(0, 1), b = g.uniform(0, 1);
  if (a + b > 1) a = 1 - a, b = 1 - b;
  return v[0] + (v[i] - v[0]) * a + (v[i + 1] - v[0]) * b;
}

bool azimuth_in(double az, const AngleBox& b) {
  if (b.full_azimuth) return true;
  for (double shift : {-720.0, -360.0, 0.0, 360.0, 720.0}) {
    if (az + shift >= b.az_lo && az + shift <= b.az_hi) return true;
  }
  return false;
}

TEST(DifferenceBoxTest, HoldsEveryDirectionBetweenSampledPairs) {
  testing::RandomGeometry g(77);
  int narrow = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const PolarFrame f = [&] {
      const Vec3 pole = g.unit_vector();
      Vec3 u0 = cross(pole, g.unit_vector());
      u0 = u0 / norm(u0);
      return PolarFrame{photometry::PhotometricType::kC, pole, u0, cross(pole, u0)};
    }();
    const double size = g.log_uniform(0.01, 1);
    std::vector<Vec3> from = g.convex_polygon({0, 0, 0}, g.unit_vector(), g.integer(3, 4), size, 1);
    std::vector<Vec3> to;
    const Vec3 centre = g.unit_vector() * g.log_uniform(0.5, 10) * size;
    if (g.chance(0.3)) {
      to = {centre};
    } else {
      to = g.convex_polygon(centre, g.unit_vector(), g.integer(3, 4), size * g.uniform(0.1, 2),
                            g.uniform(0.3, 1));
    }
    const AngleBox b = difference_box(f, to, from);
    if (!b.full_azimuth && b.pol_hi - b.pol_lo < 90) ++narrow;
    for (int k = 0; k < 400; ++k) {
      const Vec3 w = sample(g, to) - sample(g, from);
      const double polar = std::acos(std::clamp(dot(w, f.pole) / norm(w), -1.0, 1.0)) * kDeg;
      const double az = std::atan2(dot(w, f.u90), dot(w, f.u0)) * kDeg;
      ASSERT_GE(polar, b.pol_lo - 1e-7) << trial;
      ASSERT_LE(polar, b.pol_hi + 1e-7) << trial;
      ASSERT_TRUE(azimuth_in(az, b))
          << trial << " az " << az << " in " << b.az_lo << " " << b.az_hi;
    }
  }
  EXPECT_GT(narrow, 1000);  // the boxes are not trivially everything
}

TEST(DifferenceBoxTest, ThePoleInsideTheDifferencesTakesEveryAzimuth) {
  const PolarFrame f{photometry::PhotometricType::kC, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}};
  const std::vector<Vec3> opening{{-0.3, -0.3, 3}, {0.3, -0.3, 3}, {0.3, 0.3, 3}, {-0.3, 0.3, 3}};
  const std::vector<Vec3> below{{0.2, 0.2, 0}, {1, 0.2, 0}, {1, 1, 0}, {0.2, 1, 0}};
  const AngleBox b = difference_box(f, below, opening);
  EXPECT_TRUE(b.full_azimuth);
  EXPECT_EQ(b.pol_lo, 0);
  // Off to the side: the nadir is outside, and the polar range starts above 0.
  const std::vector<Vec3> aside{{2, 2, 0}, {3, 2, 0}, {3, 3, 0}, {2, 3, 0}};
  const AngleBox c = difference_box(f, aside, opening);
  EXPECT_FALSE(c.full_azimuth);
  EXPECT_GT(c.pol_lo, 20);
}

}  // namespace
}  // namespace luxbound

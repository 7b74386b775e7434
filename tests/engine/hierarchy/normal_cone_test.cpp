// The normal cone must contain every normal it was built from, be tight when they agree, and
// fall back to the whole sphere when they cancel out.
#include "src/hierarchy/normal_cone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "support/random_geometry.h"

namespace luxbound {
namespace {

using testing::RandomGeometry;

// Independent of angle_between's cross-product formula: Kahan's 2 atan2(|a - b|, |a + b|) of
// the unit vectors, in long double, accurate at every angle.
double reference_angle(const Vec3& a, const Vec3& b) {
  using L = Vec3T<long double>;
  const L ua = L(a) / std::sqrt(dot(L(a), L(a))), ub = L(b) / std::sqrt(dot(L(b), L(b)));
  const L d = ua - ub, s = ua + ub;
  return static_cast<double>(2 * std::atan2(std::sqrt(dot(d, d)), std::sqrt(dot(s, s))));
}

TEST(AngleBetween, MatchesAnIndependentFormula) {
  RandomGeometry g(3);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = g.unit_vector(), b = g.unit_vector();
    EXPECT_NEAR(angle_between(a, b), reference_angle(a, b), 1e-7);
  }
  EXPECT_NEAR(angle_between({1, 0, 0}, {0, 1, 0}), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(angle_between({1, 0, 0}, {-1, 1e-12, 0}), std::numbers::pi, 1e-11);
}

TEST(NormalCone, ContainsEveryNormalOfRandomSpreads) {
  RandomGeometry g(11);
  for (int trial = 0; trial < 500; ++trial) {
    const Vec3 centre = g.unit_vector();
    const double spread = g.uniform(0, 2.0);  // how far normals stray from `centre`
    std::vector<Vec3> normals;
    std::vector<double> weights;
    const int count = g.integer(1, 40);
    for (int i = 0; i < count; ++i) {
      Vec3 n = centre + g.unit_vector() * (spread * g.uniform(0, 1));
      if (norm(n) < 1e-3) n = centre;
      normals.push_back(n / norm(n));
      weights.push_back(g.log_uniform(1e-4, 10));
    }
    const NormalCone cone = NormalCone::around(normals, weights);
    ASSERT_NEAR(norm(cone.axis), 1, 1e-12);
    for (const Vec3& n : normals) {
      EXPECT_LE(reference_angle(cone.axis, n), cone.half_angle + 1e-12) << trial;
      EXPECT_TRUE(cone.contains(n)) << trial;
    }
  }
}

TEST(NormalCone, IsTightForIdenticalNormalsAndWholeForOpposite) {
  const std::vector<Vec3> same(7, Vec3{0, 0.6, 0.8});
  const NormalCone tight = NormalCone::around(same);
  EXPECT_LT(tight.half_angle, 1e-8);
  EXPECT_TRUE(tight.contains({0, 0.6, 0.8}));

  const std::vector<Vec3> opposite{{0, 0, 1}, {0, 0, -1}};
  const NormalCone whole = NormalCone::around(opposite);
  EXPECT_EQ(whole.half_angle, std::numbers::pi);
  EXPECT_TRUE(whole.contains({0, 0, -1}));
  EXPECT_TRUE(whole.contains({1, 0, 0}));

  // Two normals at 90 degrees: the cone is their bisector, 45 degrees wide.
  const NormalCone right = NormalCone::around(std::vector<Vec3>{{1, 0, 0}, {0, 1, 0}});
  EXPECT_NEAR(right.half_angle, std::numbers::pi / 4, 1e-8);
}

}  // namespace
}  // namespace luxbound

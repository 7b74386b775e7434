#include "src/bounds/kernel_bound.h"

#include <gtest/gtest.h>

#include <cmath>

#include "luxbound/form_factor.h"
#include "support/random_geometry.h"

namespace luxbound {
namespace {

TEST(KernelBound, BracketsFOnRandomSeparatedPairs) {
  testing::RandomGeometry rg(23);
  int positive_lower = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const auto rv =
        rg.convex_polygon({0, 0, 0}, {0, 0, 1}, rg.integer(3, 4), 0.2, rg.uniform(0.3, 1));
    Vec3 n = rg.unit_vector();
    if (n.z > -0.1) n.z = -0.1 - rg.uniform(0, 0.9);
    const auto ev = rg.convex_polygon({rg.uniform(-1, 1), rg.uniform(-1, 1), rg.uniform(0.3, 2)},
                                      n / norm(n), rg.integer(3, 5), rg.uniform(0.05, 0.5), 1);
    const auto r = *make_convex_polygon(rv);
    const auto e = make_convex_polygon(ev);
    if (!e.ok()) continue;
    const PolygonRef rr{r.vertices, r.normal, r.area}, er{e->vertices, e->normal, e->area};
    const double lo = kernel_lower_bound(rr, er), hi = kernel_upper_bound(rr, er);
    positive_lower += lo > 0;
    for (int i = 0; i <= 10; ++i) {
      const Vec3 p = r.vertices[0] + (r.vertices[1] - r.vertices[0]) * (i / 10.0) * 0.5 +
                     (r.vertices[2] - r.vertices[0]) * (i / 10.0) * 0.5;
      const double f = point_form_factor(p, r.normal, *e, Derivatives::kNone).F;
      ASSERT_LE(lo, f) << trial;
      ASSERT_GE(hi, f) << trial;
    }
  }
  EXPECT_GT(positive_lower, 500) << "the lower bound should not be trivially zero";
}

TEST(KernelBound, UpperIsInfiniteWhenThePolygonsMeet) {
  const std::vector<Vec3> floor{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<Vec3> wall{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  const PolygonRef r{floor, {0, 0, 1}, 1}, e{wall, {1, 0, 0}, 1};
  EXPECT_TRUE(std::isinf(kernel_upper_bound(r, e)));
  EXPECT_EQ(kernel_lower_bound(r, e), 0.0);
}

}  // namespace
}  // namespace luxbound

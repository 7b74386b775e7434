#include "src/bounds/geometric_bound.h"

#include <gtest/gtest.h>

#include <cmath>

#include "luxbound/form_factor.h"
#include "support/random_geometry.h"

namespace luxbound {
namespace {

TEST(GeometricBound, CentredRectangleClosedForm) {
  EXPECT_NEAR(centred_rectangle_form_factor(1, 1, 1), 0.5541264240, 1e-9);
  // Against the contour kernel for a 0.6 x 2 rectangle at height 0.7.
  const auto rect = *make_convex_polygon(
      std::vector<Vec3>{{-0.3, -1, 0.7}, {-0.3, 1, 0.7}, {0.3, 1, 0.7}, {0.3, -1, 0.7}});
  EXPECT_NEAR(centred_rectangle_form_factor(0.3, 1, 0.7),
              point_form_factor({0, 0, 0}, {0, 0, 1}, rect, Derivatives::kNone).F, 1e-11);
}

TEST(GeometricBound, BoundsTheSampledMaximumOverTheReceiver) {
  testing::RandomGeometry rg(31);
  int finite = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const auto rv =
        rg.convex_polygon({0, 0, 0}, {0, 0, 1}, rg.integer(3, 4), rg.uniform(0.05, 1), 1);
    Vec3 n = rg.unit_vector();
    if (n.z > 0) n.z = -n.z;
    const double z = rg.log_uniform(0.01, 2);
    const auto ev = rg.convex_polygon({rg.uniform(-1, 1), rg.uniform(-1, 1), z}, n,
                                      rg.integer(3, 5), rg.uniform(0.05, 1), rg.uniform(0.2, 1));
    const auto r = *make_convex_polygon(rv);
    const auto e = make_convex_polygon(ev);
    if (!e.ok()) continue;
    bool above = true;
    for (const Vec3& v : e->vertices) above &= v.z >= 0;
    if (!above) continue;
    const auto frame = TangentFrame::from_normal(r.normal);
    const auto bound = geometric_upper_bound({r.vertices, r.normal, r.area}, frame,
                                             {e->vertices, e->normal, e->area});
    if (!bound) continue;
    ++finite;
    for (int i = 0; i <= 12; ++i) {
      for (int j = 0; j <= 12; ++j) {
        const double s = i / 12.0, t = j / 12.0;
        const Vec3 p = r.vertices[0] * (1 - s) + (r.vertices[1] * (1 - t) + r.vertices[2] * t) * s;
        const double f = point_form_factor(p, r.normal, *e, Derivatives::kNone).F;
        ASSERT_GE(*bound, f) << trial;
      }
    }
  }
  EXPECT_GT(finite, 300);
}

}  // namespace
}  // namespace luxbound

#include "src/formfactor/point_moment.h"

#include <gtest/gtest.h>

#include <cmath>

#include "luxbound/form_factor.h"
#include "src/solve/linear_field.h"
#include "support/form_factor_reference.h"
#include "support/random_geometry.h"

namespace luxbound {
namespace {

using testing::CubatureFormFactor;
using testing::RandomGeometry;

ConvexPolygon polygon(const std::vector<Vec3>& v) { return *make_convex_polygon(v); }

// The moment and F against adaptive cubature of K (y - c) at random configurations: near and
// far, facing, tilted, grazing, horizon-clipped, the point's foot inside and outside the source.
TEST(PointMoment, MatchesCubatureAtRandomConfigurations) {
  RandomGeometry rg(20261222);
  CubatureFormFactor cubature(1e-11);
  int checked = 0, clipped = 0, near = 0;
  double worst = 0;
  for (int trial = 0; trial < 200000 && checked < 4000; ++trial) {
    const double size = rg.log_uniform(0.05, 2);
    const auto e = rg.convex_polygon(rg.point_in_box(1), rg.unit_vector(), rg.integer(3, 6), size,
                                     rg.uniform(0.2, 1));
    const ConvexPolygon s = polygon(e);
    // Heights from 1e-3 to 3 diameters, offsets along the plane up to 2 diameters.
    const Vec3 dir = rg.unit_vector();
    const double height = rg.log_uniform(1e-3, 3);
    const Vec3 x =
        s.vertices[0] +
        (s.normal * height + (dir - s.normal * dot(dir, s.normal)) * rg.uniform(0, 2)) * s.diameter;
    const Vec3 n = rg.chance(0.3) ? -s.normal : rg.unit_vector();
    const Vec3 c = rg.chance(0.5) ? area_centroid(s) : e[0];
    const auto ref = cubature.integrate(x, n, e, s.normal, c);
    if (ref.F < 1e-6) continue;
    const PointMoment got = point_moment(x, n, s, c);
    ASSERT_FALSE(got.singular);
    const double f = point_form_factor(x, n, s, Derivatives::kNone).F;
    ASSERT_NEAR(got.F, f, 1e-12 + 1e-10 * f) << "trial " << trial;
    // On the scale of the moment's natural size: F times the distance from c to the source.
    double reach = 0;
    for (const Vec3& v : e) reach = std::max(reach, norm(v - c));
    const double err = norm(got.moment - ref.moment);
    worst = std::max(worst, err / (ref.F * reach));
    ASSERT_LE(err, 1e-9 * ref.F * reach) << "trial " << trial << " height " << height;
    if (point_form_factor(x, n, s, Derivatives::kNone).horizon_clipped) ++clipped;
    if (height < 0.05) ++near;
    ++checked;
  }
  EXPECT_EQ(checked, 4000);
  EXPECT_GT(clipped, 300);
  EXPECT_GT(near, 300);
  RecordProperty("worst_relative_error", ::testing::PrintToString(worst));
}

// The moment of y - c over the source's plane has no normal component: what it has is
// rounding, which the error model must cover.
TEST(PointMoment, LiesInTheSourcesPlane) {
  RandomGeometry rg(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const auto e = rg.convex_polygon({0, 0, 0}, rg.unit_vector(), rg.integer(3, 5), 1, 0.6);
    const ConvexPolygon s = polygon(e);
    const Vec3 x = s.normal * rg.log_uniform(1e-4, 10) + rg.point_in_box(1);
    const Vec3 n = rg.unit_vector();
    const Vec3 c = area_centroid(s);
    const PointMoment a = point_moment(x, n, s, c);
    if (a.F == 0) continue;
    EXPECT_TRUE(std::isfinite(a.abs_error));
    EXPECT_LE(std::fabs(dot(a.moment, s.normal)), a.abs_error) << trial;
  }
}

TEST(PointMoment, ZeroBehindTheSourceAndSingularOnIt) {
  const ConvexPolygon s = polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const PointMoment behind = point_moment({0.5, 0.5, -1}, {0, 0, 1}, s, {0.5, 0.5, 0});
  EXPECT_EQ(behind.F, 0);
  EXPECT_EQ(norm(behind.moment), 0);
  EXPECT_FALSE(behind.singular);
  EXPECT_TRUE(point_moment({0.5, 0.5, 0}, {0, 0, -1}, s, {0.5, 0.5, 0}).singular);
  // Facing the square's centre from above: the moment about the centre vanishes by symmetry,
  // about a corner it is F times the centre's offset.
  const PointMoment centre = point_moment({0.5, 0.5, 1}, {0, 0, -1}, s, {0.5, 0.5, 0});
  EXPECT_NEAR(norm(centre.moment), 0, 1e-15);
  const PointMoment corner = point_moment({0.5, 0.5, 1}, {0, 0, -1}, s, {0, 0, 0});
  EXPECT_NEAR(corner.moment.x, 0.5 * corner.F, 1e-14);
  EXPECT_NEAR(corner.moment.y, 0.5 * corner.F, 1e-14);
}

}  // namespace
}  // namespace luxbound

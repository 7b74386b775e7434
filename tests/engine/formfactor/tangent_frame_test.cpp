#include "luxbound/tangent_frame.h"

#include <gtest/gtest.h>

#include "support/random_geometry.h"

namespace luxbound {
namespace {

TEST(TangentFrame, IsOrthonormalAndRightHanded) {
  testing::RandomGeometry rg(2);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 n = rg.unit_vector();
    const TangentFrame f = TangentFrame::from_normal(n);
    EXPECT_NEAR(norm(f.u), 1, 1e-15);
    EXPECT_NEAR(norm(f.v), 1, 1e-15);
    EXPECT_NEAR(dot(f.u, n), 0, 1e-15);
    EXPECT_NEAR(dot(f.v, n), 0, 1e-15);
    const Vec3 w = cross(f.u, f.v) - n;
    EXPECT_LT(norm(w), 1e-15);
    const Vec3 p = rg.point_in_box(3), o = rg.point_in_box(3);
    const Vec3 back = f.from_plane(f.to_plane(p, o), o);  // in-plane part round-trips
    const Vec3 in_plane = p - n * dot(n, p - o);
    EXPECT_LT(norm(back - in_plane), 1e-14);
  }
}

TEST(TangentFrame, RestrictionProjectsGradientAndHessian) {
  const TangentFrame f = TangentFrame::from_normal({0, 0, 1});
  PointFormFactor p;
  p.F = 0.3;
  p.grad = {1, 2, 3};
  p.hessian(0, 0) = -4;
  p.hessian(1, 1) = -5;
  p.hessian(0, 1) = p.hessian(1, 0) = 1;
  p.hessian(2, 2) = 7;  // normal-normal entry: invisible in the plane
  const RestrictedFormFactor r = restrict_to_plane(p, f);
  EXPECT_DOUBLE_EQ(r.grad.x, dot(f.u, p.grad));
  EXPECT_DOUBLE_EQ(r.grad.y, dot(f.v, p.grad));
  EXPECT_DOUBLE_EQ(r.huu + r.hvv, -9);  // the trace is frame-independent
  EXPECT_DOUBLE_EQ(r.huu * r.hvv - r.huv * r.huv, 19);
  EXPECT_TRUE(r.negative_definite());
  p.hessian(1, 1) = 0.1;
  EXPECT_FALSE(restrict_to_plane(p, f).negative_definite());
}

}  // namespace
}  // namespace luxbound

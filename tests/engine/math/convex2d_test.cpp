#include "src/math/convex2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace luxbound {
namespace {

TEST(Convex2d, ClipHalfPlaneHalvesASquare) {
  const Polygon2 square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const Polygon2 left = clip_half_plane(square, {-1, 0}, -1);  // x <= 1
  EXPECT_DOUBLE_EQ(signed_area(left), 2.0);
  EXPECT_TRUE(clip_half_plane(square, {1, 0}, 3).empty());
}

TEST(Convex2d, HullContainsEveryPointAndIsConvex) {
  std::mt19937_64 rng(5);
  std::normal_distribution<> g;
  std::vector<Vec2> pts;
  for (int i = 0; i < 200; ++i) pts.push_back({g(rng), g(rng)});
  const Polygon2 hull = convex_hull(pts);
  ASSERT_GE(hull.size(), 3u);
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()], c = hull[(i + 2) % hull.size()];
    EXPECT_GT(cross(b - a, c - b), 0);
    for (const Vec2& p : pts) EXPECT_GE(cross(b - a, p - a), -1e-12);
  }
}

TEST(Convex2d, MinAreaRectangleRecoversARotatedRectangle) {
  const double angle = 0.3;
  const Vec2 u{std::cos(angle), std::sin(angle)}, v{-u.y, u.x};
  std::vector<Vec2> corners;
  for (auto [s, t] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    corners.push_back(Vec2{5, 7} + u * (3.0 * s) + v * (1.0 * t));
  }
  const Rectangle2 r = min_area_rectangle(convex_hull(corners));
  EXPECT_NEAR(4 * r.half_u * r.half_v, 12.0, 1e-12);
  EXPECT_NEAR(r.centre.x, 5, 1e-12);
  EXPECT_NEAR(r.centre.y, 7, 1e-12);
}

TEST(Convex2d, MinAreaRectangleEnclosesTheHull) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<> d(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 12; ++i) pts.push_back({d(rng) * 3, d(rng)});
    const Polygon2 hull = convex_hull(pts);
    const Rectangle2 r = min_area_rectangle(hull);
    const Vec2 v{-r.u.y, r.u.x};
    for (const Vec2& p : pts) {
      EXPECT_LE(std::fabs(dot(p - r.centre, r.u)), r.half_u + 1e-12);
      EXPECT_LE(std::fabs(dot(p - r.centre, v)), r.half_v + 1e-12);
    }
    EXPECT_GE(4 * r.half_u * r.half_v, signed_area(hull) - 1e-12);
  }
}

}  // namespace
}  // namespace luxbound

#include "src/math/polygon_clip.h"

#include <gtest/gtest.h>

#include <array>

#include "luxbound/polygon.h"

namespace luxbound {
namespace {

TEST(PolygonClip, CutsASquareAndMarksTheEdgeOnThePlane) {
  const std::vector<Vec3> sq{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  std::array<Vec3, 5> out;
  const ClipResult r = clip_to_half_space<double>(sq, {1, 0, 0}, 1.0, out);  // keep x > 1
  ASSERT_EQ(r.size, 4u);
  EXPECT_TRUE(r.cut);
  ASSERT_GE(r.clip_edge, 0);
  const Vec3 a = out[r.clip_edge], b = out[(r.clip_edge + 1) % r.size];
  EXPECT_DOUBLE_EQ(a.x, 1.0);
  EXPECT_DOUBLE_EQ(b.x, 1.0);
  EXPECT_DOUBLE_EQ(norm(newell_normal(std::span(out.data(), r.size))) / 2, 2.0);
}

TEST(PolygonClip, TouchingIsNotACut) {
  const std::vector<Vec3> sq{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  std::array<Vec3, 5> out;
  const ClipResult r = clip_to_half_space<double>(sq, {1, 0, 0}, 0.0, out);  // x > 0
  EXPECT_FALSE(r.cut);
  EXPECT_EQ(r.clip_edge, -1);
  EXPECT_EQ(r.size, 4u);
}

}  // namespace
}  // namespace luxbound

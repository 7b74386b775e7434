#include "luxbound/polygon.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <numbers>

namespace luxbound {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::vector<Vec3>& v) {
  auto p = make_convex_polygon(v, "emitter");
  return p.ok() ? "" : std::string(p.status().message());
}

TEST(ConvexPolygon, AcceptsSquareAndComputesNormalAndArea) {
  auto p = make_convex_polygon(std::vector<Vec3>{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}});
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_DOUBLE_EQ(p->area, 2.0);
  EXPECT_EQ(p->normal, (Vec3{0, 0, 1}));
  EXPECT_DOUBLE_EQ(p->diameter, std::sqrt(5.0));
}

TEST(ConvexPolygon, AcceptsSliverAndFarFromOrigin) {
  EXPECT_EQ(error_of({{0, 0, 0}, {1, 0, 0}, {1, 1e-4, 0}, {0, 1e-4, 0}}), "");
  const double o = 1e5;
  EXPECT_EQ(error_of({{o, o, o}, {o + 1, o, o}, {o + 1, o + 1, o}, {o, o + 1, o}}), "");
}

TEST(ConvexPolygon, NamesTheFaultyVertexOrEdge) {
  EXPECT_THAT(error_of({{0, 0, 0}, {1, 0, 0}}), HasSubstr("has 2 vertices"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(error_of({{0, 0, 0}, {1, 0, 0}, {nan, 1, 0}}), HasSubstr("vertex 2 is not finite"));
  EXPECT_THAT(error_of({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}}),
              HasSubstr("edge 1 (vertex 1 to 2) has zero length"));
  EXPECT_THAT(error_of({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), HasSubstr("zero area"));
  EXPECT_THAT(error_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0.01}, {0, 1, 0}}),
              HasSubstr("off the polygon's plane"));
  EXPECT_THAT(error_of({{0, 0, 0}, {2, 0, 0}, {1, 0.5, 0}, {2, 2, 0}, {0, 2, 0}}),
              HasSubstr("vertex 2 is reflex"));
  // A pentagram turns left at every vertex but winds twice.
  std::vector<Vec3> star;
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * std::numbers::pi * 2 * i / 5;
    star.push_back({std::cos(a), std::sin(a), 0});
  }
  EXPECT_THAT(error_of(star), HasSubstr("winds around more than once"));
  EXPECT_EQ(error_of({{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}), "");  // clockwise: normal -z
}

}  // namespace
}  // namespace luxbound

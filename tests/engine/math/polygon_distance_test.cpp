#include "src/math/polygon_distance.h"

#include <gtest/gtest.h>

namespace luxbound {
namespace {

const std::vector<Vec3> kFloor{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

TEST(PolygonDistance, ParallelSquares) {
  const std::vector<Vec3> above{{0.2, 0.2, 2}, {0.4, 0.2, 2}, {0.4, 0.4, 2}, {0.2, 0.4, 2}};
  EXPECT_DOUBLE_EQ(distance_polygon_polygon(kFloor, {0, 0, 1}, above, {0, 0, 1}), 2.0);
}

TEST(PolygonDistance, EdgeToEdgeAndVertexToEdge) {
  // A wall beyond the floor's edge x = 1, 0.5 away.
  const std::vector<Vec3> wall{{1.5, 0, 0}, {1.5, 1, 0}, {1.5, 1, 1}, {1.5, 0, 1}};
  EXPECT_DOUBLE_EQ(distance_polygon_polygon(kFloor, {0, 0, 1}, wall, {-1, 0, 0}), 0.5);
  // Skew segments.
  EXPECT_NEAR(distance_segment_segment({0, 0, 0}, {1, 0, 0}, {0.5, -1, 1}, {0.5, 1, 1}), 1.0,
              1e-15);
}

TEST(PolygonDistance, PiercingAndTouchingAreZero) {
  const std::vector<Vec3> through{{0.5, 0.5, -1}, {0.5, 0.6, -1}, {0.5, 0.6, 1}, {0.5, 0.5, 1}};
  EXPECT_EQ(distance_polygon_polygon(kFloor, {0, 0, 1}, through, {1, 0, 0}), 0.0);
  const std::vector<Vec3> hinged{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  EXPECT_EQ(distance_polygon_polygon(kFloor, {0, 0, 1}, hinged, {1, 0, 0}), 0.0);
}

}  // namespace
}  // namespace luxbound

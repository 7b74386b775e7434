#include "src/solve/element_grid.h"

#include <gtest/gtest.h>

#include "support/polygons.h"

namespace luxbound {
namespace {

using testing::polygon;

// The sub-triangles tile the element: their areas add up, each faces the element's way, and
// every grid point lies in the element.
void expect_tiles(const ConvexPolygon& p, int m, size_t points, size_t triangles) {
  const ElementGrid g = element_grid(p, m);
  EXPECT_EQ(g.points.size(), points);
  ASSERT_EQ(g.triangles.size(), triangles);
  double area = 0;
  for (size_t t = 0; t < g.triangles.size(); ++t) {
    const ConvexPolygon tri = grid_triangle(g, static_cast<int>(t), p.normal);
    const auto& v = tri.vertices;
    EXPECT_GT(dot(cross(v[1] - v[0], v[2] - v[0]), p.normal), 0) << "triangle " << t;
    area += tri.area;
  }
  EXPECT_NEAR(area, p.area, 1e-12 * p.area);
  for (const Vec3& x : g.points) {
    for (size_t j = 0; j < p.vertices.size(); ++j) {
      const Vec3& a = p.vertices[j];
      const Vec3& b = p.vertices[(j + 1) % p.vertices.size()];
      EXPECT_GE(dot(cross(b - a, x - a), p.normal), -1e-12);
    }
  }
}

TEST(ElementGrid, QuadGridTilesEvenANonParallelogram) {
  expect_tiles(polygon({{0, 0, 0}, {4, 0, 0}, {3, 1, 0}, {1, 1.5, 0}}), 6, 49, 72);
  expect_tiles(polygon({{0, 0, 1}, {0, 2, 1}, {0, 2, 3}, {0, 0, 3}}), 1, 4, 2);
}

TEST(ElementGrid, TriangleGridTilesIt) {
  expect_tiles(polygon({{0, 0, 0}, {2, 0, 0}, {0.5, 1, 0}}), 6, 28, 36);
  expect_tiles(polygon({{0, 0, 0}, {2, 0, 0}, {0.5, 1, 0}}), 1, 3, 1);
}

}  // namespace
}  // namespace luxbound

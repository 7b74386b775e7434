#include "src/solve/linear_field.h"

#include <gtest/gtest.h>

#include "support/polygons.h"

namespace luxbound {
namespace {

using testing::polygon;

double linear(const Vec3& y) { return 3 + 0.5 * y.x - 2 * y.y; }

TEST(LinearField, VertexFitReproducesALinearFunction) {
  for (const std::vector<Vec3>& v :
       std::vector<std::vector<Vec3>>{{{0, 0, 0}, {2, 0, 0}, {0.5, 1, 0}},
                                      {{0, 0, 0}, {3, 0, 0}, {2.5, 1, 0}, {0.2, 1.5, 0}}}) {
    const ConvexPolygon p = polygon(v);
    std::vector<double> values;
    for (const Vec3& x : v) values.push_back(linear(x));
    const LinearField l = fit_to_vertices(p, area_centroid(p), values);
    for (const Vec3& x : {Vec3{0.3, 0.2, 0}, Vec3{1, 0.5, 0}, v[1]}) {
      EXPECT_NEAR(l.at(x), linear(x), 1e-12);
    }
    EXPECT_NEAR(l.g.z, 0, 1e-15);
  }
}

TEST(LinearField, CentroidOfATrapezoidIsNotItsVertexAverage) {
  // Parallel sides 4 (y = 0) and 2 (y = 1): the centroid is at y = (1/3)(4 + 2 * 2) / (4 + 2).
  const ConvexPolygon p = polygon({{0, 0, 0}, {4, 0, 0}, {3, 1, 0}, {1, 1, 0}});
  const Vec3 c = area_centroid(p);
  EXPECT_NEAR(c.x, 2, 1e-15);
  EXPECT_NEAR(c.y, 8.0 / 18.0, 1e-15);
}

TEST(LinearField, ParentFitOfChildrenOfOneLinearFunctionIsThatFunction) {
  const ConvexPolygon parent = polygon({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}});
  std::vector<LinearField> children;
  std::vector<double> areas;
  for (const Vec3& corner : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}}) {
    const ConvexPolygon c =
        polygon({corner, corner + Vec3{1, 0, 0}, corner + Vec3{1, 1, 0}, corner + Vec3{0, 1, 0}});
    std::vector<double> values;
    for (const Vec3& x : c.vertices) values.push_back(linear(x));
    children.push_back(fit_to_vertices(c, area_centroid(c), values));
    areas.push_back(c.area);
    EXPECT_NEAR(largest_deviation(children.back(), c, children.back()), 0, 0);
  }
  const LinearField l = fit_to_children(parent, area_centroid(parent), children, areas);
  EXPECT_NEAR(l.at({0.3, 1.7, 0}), linear({0.3, 1.7, 0}), 1e-12);
  EXPECT_NEAR(l.min_over(parent), linear({0, 2, 0}), 1e-12);
  EXPECT_NEAR(l.max_over(parent), linear({2, 0, 0}), 1e-12);
}

TEST(LinearField, DeviationsAreTheExtremesAtTheChildsVertices) {
  const ConvexPolygon c = polygon({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const LinearField child{1, {1, 0, 0}, area_centroid(c)}, parent{1, {0, 1, 0}, area_centroid(c)};
  // child - parent = (x - y) - (cx - cy) with cx = cy: +1 at (1, 0), -1 at (0, 1).
  EXPECT_NEAR(largest_deviation(child, c, parent), 1, 1e-15);
  EXPECT_NEAR(smallest_deviation(child, c, parent), -1, 1e-15);
}

}  // namespace
}  // namespace luxbound

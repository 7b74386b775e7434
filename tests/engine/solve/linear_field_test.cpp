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
  std::vector<ConvexPolygon> shapes;
  for (const Vec3& corner : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}}) {
    const ConvexPolygon c =
        polygon({corner, corner + Vec3{1, 0, 0}, corner + Vec3{1, 1, 0}, corner + Vec3{0, 1, 0}});
    std::vector<double> values;
    for (const Vec3& x : c.vertices) values.push_back(linear(x));
    children.push_back(fit_to_vertices(c, area_centroid(c), values));
    shapes.push_back(c);
    EXPECT_NEAR(largest_deviation(children.back(), c, children.back()), 0, 0);
  }
  const LinearField l = fit_to_children(parent, area_centroid(parent), children, shapes);
  EXPECT_NEAR(l.at({0.3, 1.7, 0}), linear({0.3, 1.7, 0}), 1e-12);
  EXPECT_NEAR(l.min_over(parent), linear({0, 2, 0}), 1e-12);
  EXPECT_NEAR(l.max_over(parent), linear({2, 0, 0}), 1e-12);
}

// The fit is the L2 projection: child - parent integrates to zero against 1, x and y over the
// parent (checked with a 3 x 3 Gauss rule on each child's bilinear map, exact for these
// polynomials, on a tilted, skewed quad split at its edge midpoints, children with unrelated
// fields).
TEST(LinearField, ParentFitLeavesADeviationOrthogonalToLinearFunctions) {
  const Vec3 o{0.3, -1, 2}, e1{1.5, 0.2, 0.4}, e2{-0.3, 1.1, 0.5};
  const auto at = [&](double s, double t) { return o + e1 * s + e2 * t; };
  const ConvexPolygon parent = polygon({at(0, 0), at(1, 0), at(1.2, 0.9), at(0.1, 1)});
  const auto& v = parent.vertices;
  const Vec3 mid01 = (v[0] + v[1]) * 0.5, mid12 = (v[1] + v[2]) * 0.5, mid23 = (v[2] + v[3]) * 0.5,
             mid30 = (v[3] + v[0]) * 0.5, centre = (mid01 + mid23) * 0.5;
  std::vector<ConvexPolygon> shapes = {
      polygon({v[0], mid01, centre, mid30}), polygon({mid01, v[1], mid12, centre}),
      polygon({centre, mid12, v[2], mid23}), polygon({mid30, centre, mid23, v[3]})};
  std::vector<LinearField> children;
  const Vec3 n = parent.normal;
  for (int i = 0; i < 4; ++i) {
    const Vec3 raw{std::sin(1.0 + i), std::cos(2.0 * i), 0.5 * i - 1};
    children.push_back({10.0 * i - 7, raw - n * dot(raw, n), area_centroid(shapes[i])});
  }
  const Vec3 c = area_centroid(parent);
  const LinearField l = fit_to_children(parent, c, children, shapes);
  const TangentFrame frame = TangentFrame::from_normal(n);
  double moments[3] = {0, 0, 0}, scale = 0;
  for (int i = 0; i < 4; ++i) {
    const auto& q = shapes[i].vertices;
    const double node[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
    const double weight[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        const double s = node[a], t = node[b];
        const Vec3 z = q[0] * ((1 - s) * (1 - t)) + q[1] * (s * (1 - t)) + q[2] * (s * t) +
                       q[3] * ((1 - s) * t);
        const Vec3 ds = (q[1] - q[0]) * (1 - t) + (q[2] - q[3]) * t;
        const Vec3 dt = (q[3] - q[0]) * (1 - s) + (q[2] - q[1]) * s;
        const double w = norm(cross(ds, dt)) * weight[a] * weight[b];
        const double dev = children[i].at(z) - l.at(z);
        const Vec2 p = frame.to_plane(z, c);
        moments[0] += w * dev;
        moments[1] += w * dev * p.x;
        moments[2] += w * dev * p.y;
        scale += w * std::fabs(dev);
      }
    }
  }
  for (double m : moments) EXPECT_NEAR(m, 0, 1e-12 * scale);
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

// A counter-example to the paper's concavity conjectures C1/C2, found by the bound-validity
// sweep (pair kind small_receiver): an emitter low over the receiver plane makes F concave at
// every vertex of a small triangle but convex in the middle of one of its edges. Kept as a
// regression case: the shipped methods must stay valid on it.
#include <gtest/gtest.h>

#include "luxbound/form_factor.h"
#include "luxbound/form_factor_bounds.h"
#include "luxbound/tangent_frame.h"
#include "support/form_factor_reference.h"

namespace luxbound {
namespace {

const std::vector<Vec3> kReceiver{{-0.63357897503170646, -1.2985198508304312, -2.1775124735995162},
                                  {-0.63357897503170646, -1.3124482819538408, -2.1751191436409538},
                                  {-0.62797992171307326, -1.3125266090066632, -2.1758367067976878}};
const std::vector<Vec3> kEmitter{{-0.59024776977724736, -1.3509769241097611, -2.1308100938528209},
                                 {-0.70016579868301698, -1.3544199190003154, -2.1263024668381703},
                                 {-0.69211674677376733, -1.2804343082589793, -2.1725574202384745},
                                 {-0.62897466390070755, -1.2754303652564651, -2.177031633623542}};

TEST(ConcavityCounterexample, VertexHessiansConcaveButEdgeMidpointConvex) {
  const ConvexPolygon r = *make_convex_polygon(kReceiver);
  const ConvexPolygon e = *make_convex_polygon(kEmitter);
  const TangentFrame frame = TangentFrame::from_normal(r.normal);
  for (const Vec3& v : r.vertices) {
    const auto f =
        restrict_to_plane(point_form_factor(v, r.normal, e, Derivatives::kHessian), frame);
    EXPECT_TRUE(f.negative_definite());
  }
  // Second derivative along the edge from vertex 2 to vertex 0 at its midpoint, by a
  // long-double difference of F (independent of the analytic Hessian).
  const Vec3 a = r.vertices[2], b = r.vertices[0];
  const Vec3 u = (b - a) / norm(b - a);
  using testing::LVec3;
  const LVec3 mid((a + b) * 0.5), n(r.normal), ns(e.normal), ul(u);
  const auto el = testing::to_long(e.vertices);
  auto F = [&](long double t) {
    return point_form_factor<long double>(mid + ul * t, n, el, ns, Derivatives::kNone).F;
  };
  const long double h = 1e-5L;
  const double second = double((F(h) - 2 * F(0) + F(-h)) / (h * h));
  EXPECT_GT(second, 5.0) << "F is convex along the edge here";
  const auto analytic = point_form_factor((a + b) * 0.5, r.normal, e, Derivatives::kHessian);
  EXPECT_NEAR(dot(u, analytic.hessian * u), second, 1e-4 * std::fabs(second));
}

TEST(ConcavityCounterexample, ShippedMethodsStayValid) {
  const ConvexPolygon r = *make_convex_polygon(kReceiver);
  const ConvexPolygon e = *make_convex_polygon(kEmitter);
  for (BoundMethod m : {BoundMethod::kExhaustive, BoundMethod::kLinear, BoundMethod::kCertified,
                        BoundMethod::kSimple}) {
    const FormFactorBounds b = *form_factor_bounds(r, e, m);
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; i + j <= 40; ++j) {
        const Vec3 p = r.vertices[0] + (r.vertices[1] - r.vertices[0]) * (i / 40.0) +
                       (r.vertices[2] - r.vertices[0]) * (j / 40.0);
        const double f = point_form_factor(p, r.normal, e, Derivatives::kNone).F;
        ASSERT_LE(b.lower_at(r, p), f) << to_string(m) << " at " << i << "," << j;
        ASSERT_GE(b.upper_at(r, p), f) << to_string(m) << " at " << i << "," << j;
      }
    }
  }
}

}  // namespace
}  // namespace luxbound

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "luxbound/form_factor.h"
#include "support/form_factor_reference.h"
#include "support/polygons.h"
#include "support/random_geometry.h"

namespace luxbound {
namespace {

using testing::CubatureFormFactor;
using testing::LVec3;
using testing::RandomGeometry;
using testing::to_long;

using testing::polygon;

double F(const Vec3& x, const Vec3& n, const std::vector<Vec3>& e,
         Derivatives d = Derivatives::kNone) {
  return point_form_factor(x, n, polygon(e), d).F;
}

// Emitter facing down (-z), square [x0,x1]x[y0,y1] at height z.
std::vector<Vec3> ceiling(double x0, double x1, double y0, double y1, double z) {
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};
}

TEST(PointFormFactor, MathCheckValues) {
  const Vec3 up{0, 0, 1};
  EXPECT_NEAR(F({0, 0, 0}, up, ceiling(-1, 1, -1, 1, 1)), 0.5541264240, 1e-10);
  EXPECT_NEAR(F({0, 0, 0}, up, ceiling(0, 1, 0, 1, 1)), 0.1385316060, 1e-10);
  // Wall x = 0 facing +x, seen from the floor at (d, 0.5, 0).
  const std::vector<Vec3> wall{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  ASSERT_EQ(polygon(wall).normal, (Vec3{1, 0, 0}));
  const double d[] = {1e-3, 1e-2, 0.1, 0.5};
  const double expected[] = {0.4992157976, 0.4921589522, 0.4225448602, 0.1901358824};
  for (int i = 0; i < 4; ++i) {
    for (Derivatives what : {Derivatives::kNone, Derivatives::kHessian}) {
      EXPECT_NEAR(F({d[i], 0.5, 0}, up, wall, what), expected[i], 1e-10) << "d = " << d[i];
    }
  }
}

TEST(PointFormFactor, OneSidedAndHorizon) {
  const Vec3 up{0, 0, 1};
  // Behind the emitter (it faces down, the point is above it).
  EXPECT_EQ(F({0, 0, 2}, -up, ceiling(-1, 1, -1, 1, 1)), 0.0);
  // Receiver facing away from the emitter.
  EXPECT_EQ(F({0, 0, 0}, -up, ceiling(-1, 1, -1, 1, 1)), 0.0);
  // A wall luminaire reaching below the floor: only the part above the floor counts.
  const std::vector<Vec3> tall{{0, 0, -1}, {0, 1, -1}, {0, 1, 1}, {0, 0, 1}};
  const std::vector<Vec3> upper{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  const auto clipped = point_form_factor({0.5, 0.5, 0}, up, polygon(tall), Derivatives::kNone);
  EXPECT_TRUE(clipped.horizon_clipped);
  EXPECT_NEAR(clipped.F, 0.1901358824, 1e-10);
  EXPECT_NEAR(clipped.F, F({0.5, 0.5, 0}, up, upper), 1e-14);
}

TEST(PointFormFactor, ReportsTouchingAsSingular) {
  const Vec3 up{0, 0, 1};
  const auto wall = polygon({{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}});
  // On the shared edge of a wall luminaire and the floor.
  auto f = point_form_factor({0, 0.5, 0}, up, wall, Derivatives::kHessian);
  EXPECT_TRUE(f.singular);
  EXPECT_TRUE(std::isfinite(f.F));
  // On the emitter's face, facing it.
  f = point_form_factor({0, 0.5, 0.5}, {1, 0, 0}, wall, Derivatives::kHessian);
  EXPECT_TRUE(f.singular);
  // Near but not on the edge: regular.
  f = point_form_factor({1e-9, 0.5, 0}, up, wall, Derivatives::kHessian);
  EXPECT_FALSE(f.singular);
}

// F against adaptive cubature of the kernel at 10^4 random well-conditioned configurations.
TEST(PointFormFactor, MatchesCubatureAtRandomConfigurations) {
  RandomGeometry rg(20261213);
  CubatureFormFactor cubature(1e-12);
  int checked = 0;
  double worst = 0;
  for (int trial = 0; trial < 100000 && checked < 10000; ++trial) {
    const double size = rg.log_uniform(0.05, 2);
    const auto e = rg.convex_polygon(rg.point_in_box(1), rg.unit_vector(), rg.integer(3, 6), size,
                                     rg.uniform(0.2, 1));
    const ConvexPolygon em = polygon(e);
    // Receiver point in front of the emitter, at least 0.3 diameters from it.
    const Vec3 dir = rg.unit_vector();
    const Vec3 x = em.vertices[0] +
                   (em.normal * (0.3 + rg.uniform(0, 2)) + dir * rg.uniform(0, 1)) * em.diameter;
    if (dot(em.normal, x - em.vertices[0]) < 0.3 * em.diameter) continue;
    const Vec3 n = rg.chance(0.3) ? -em.normal : rg.unit_vector();
    const double ref = cubature(x, n, e, em.normal);
    if (ref < 1e-6) continue;
    const double got = point_form_factor(x, n, em, Derivatives::kHessian).F;
    worst = std::max(worst, std::fabs(got - ref) / ref);
    ASSERT_NEAR(got, ref, 1e-9 * ref) << "trial " << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 10000);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

struct Config {
  Vec3 x, n;
  std::vector<Vec3> emitter;
};

// Checks the double kernel's gradient and Hessian against long-double finite differences, and
// its F against the long-double kernel. `step` is the FD step; tolerances are relative to the
// magnitudes F/L and F/L^2 at the length scale L = step * 1e3.
void expect_derivatives_match(const Config& c, double step, double rel_tol,
                              const std::string& label) {
  const ConvexPolygon em = polygon(c.emitter);
  const auto got = point_form_factor(c.x, c.n, em, Derivatives::kHessian);
  ASSERT_FALSE(got.singular) << label;
  const LVec3 x(c.x), n(c.n), ns(em.normal);
  const auto e = to_long(em.vertices);
  const auto ref = point_form_factor<long double>(x, n, e, ns, Derivatives::kHessian);
  EXPECT_NEAR(got.F, double(ref.F), 1e-13 + 1e-11 * double(ref.F)) << label;
  EXPECT_LE(std::fabs(got.F - double(ref.F)), 2 * got.abs_error + 1e-300) << label;
  const auto g = testing::fd_gradient(x, n, e, ns, step);
  const auto H = testing::fd_hessian(x, n, e, ns, step);
  double gscale = 0, hscale = 0;
  for (int a = 0; a < 3; ++a) {
    gscale = std::max(gscale, std::fabs(double(g[a])));
    for (int b = 0; b < 3; ++b) hscale = std::max(hscale, std::fabs(double(H(a, b))));
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(got.grad[a], double(g[a]), rel_tol * gscale + 1e-300) << label << " grad " << a;
    for (int b = 0; b < 3; ++b) {
      EXPECT_NEAR(got.hessian(a, b), double(H(a, b)), rel_tol * hscale + 1e-300)
          << label << " hessian " << a << b;
    }
  }
}

TEST(PointFormFactor, DerivativesMatchFiniteDifferencesAtRandomConfigurations) {
  RandomGeometry rg(7);
  int checked = 0;
  for (int trial = 0; trial < 100000 && checked < 10000 && !HasFailure(); ++trial) {
    const auto e = rg.convex_polygon(rg.point_in_box(1), rg.unit_vector(), rg.integer(3, 5),
                                     rg.log_uniform(0.05, 2), rg.uniform(0.1, 1));
    const ConvexPolygon em = polygon(e);
    const Vec3 x =
        em.vertices[0] +
        (em.normal * rg.uniform(0.05, 2) + rg.unit_vector() * rg.uniform(0, 1.5)) * em.diameter;
    const Vec3 n = rg.unit_vector();
    // Keep the difference stencil clear of the emitter's plane and of the horizon events
    // (a vertex crossing the receiver's plane), where F is not smooth.
    double clearance = dot(em.normal, x - em.vertices[0]);
    for (const Vec3& v : em.vertices) clearance = std::min(clearance, std::fabs(dot(n, v - x)));
    if (clearance < 0.02 * em.diameter) continue;
    if (point_form_factor(x, n, em, Derivatives::kNone).F < 1e-8) continue;
    expect_derivatives_match({x, n, e}, 1e-3 * clearance, 1e-7, "trial " + std::to_string(trial));
    ++checked;
  }
  EXPECT_EQ(checked, 10000);
}

TEST(PointFormFactor, HardCaseTinyAndFarEmitters) {
  const Vec3 up{0, 0, 1};
  for (double s : {1e-2, 1e-4, 1e-6}) {
    // A square of side s at height 1, offset sideways: compare with the point-source limit
    // A cos cos / (pi r^2), exact to O(s^2).
    const double cx = 0.3, cy = -0.2;
    const auto e = ceiling(cx - s / 2, cx + s / 2, cy - s / 2, cy + s / 2, 1);
    const double r2 = cx * cx + cy * cy + 1;
    const double point_source = s * s / (std::numbers::pi * r2 * r2);
    const auto f = point_form_factor({0, 0, 0}, up, polygon(e), Derivatives::kHessian);
    EXPECT_NEAR(f.F, point_source, point_source * (2 * s * s + 1e-9)) << "s = " << s;
    EXPECT_FALSE(f.singular);
    expect_derivatives_match({{0, 0, 0}, up, e}, 1e-3, 1e-6, "tiny s=" + std::to_string(s));
  }
}

TEST(PointFormFactor, HardCaseNearAnEdgeLine) {
  // Points 1e-9 from an emitter edge's line: beyond its end (the line's extension) and
  // beside the edge itself.
  const auto e = ceiling(0, 1, 0, 1, 1);
  for (double d : {1e-5, 1e-7, 1e-9}) {
    // Beyond the end of the edge x = 0 (y from 0 to 1), seen from a tilted receiver.
    const Vec3 n = Vec3{0.3, -0.4, 0.866} / norm(Vec3{0.3, -0.4, 0.866});
    expect_derivatives_match({{d, 1.5, 1 - 2 * d}, n, e}, d * 1e-3, 1e-6,
                             "extension d=" + std::to_string(d));
    // Beside the edge, just in front of the emitter, off its side.
    expect_derivatives_match({{-d, 0.5, 1 - d}, {1, 0, 0}, e}, d * 1e-3, 1e-6,
                             "beside d=" + std::to_string(d));
  }
  // The wall luminaire meeting the floor: floor points approaching the shared edge.
  const std::vector<Vec3> wall{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  for (double d : {1e-3, 1e-6, 1e-9}) {
    // Only the tangential derivatives are smooth here (the wall touches the floor plane).
    const auto f = point_form_factor({d, 0.5, 0}, {0, 0, 1}, polygon(wall), Derivatives::kHessian);
    EXPECT_FALSE(f.singular);
    const LVec3 x(Vec3{d, 0.5, 0}), n(Vec3{0, 0, 1}), ns(Vec3{1, 0, 0});
    const auto el = to_long(wall);
    const long double h = d * 1e-3;
    auto F_at = [&](long double dx, long double dy) {
      return point_form_factor<long double>(x + LVec3{dx, dy, 0}, n, el, ns, Derivatives::kNone).F;
    };
    const double gx = testing::richardson([&](long double t) { return F_at(t, 0); }, h);
    EXPECT_NEAR(f.grad.x, gx, 1e-6 * std::fabs(gx) + 1e-9) << d;
    const double hxx = testing::richardson(
        [&](long double t) {
          return point_form_factor<long double>(x + LVec3{t, 0, 0}, n, el, ns,
                                                Derivatives::kGradient)
              .grad.x;
        },
        h);
    // Near an edge in the receiver plane the per-edge terms (~1/d^2) cancel to O(d): the
    // entry is accurate only to its reported error, which must say so.
    EXPECT_NEAR(f.hessian(0, 0), hxx, 1e-6 * std::fabs(hxx) + f.hessian_abs_error) << d;
    EXPECT_LT(f.hessian_abs_error, 1e-12 / (d * d)) << d;
  }
}

TEST(PointFormFactor, HardCaseGrazingAndSliver) {
  const auto e = ceiling(-0.5, 0.5, -0.5, 0.5, 1);
  for (double tilt : {1e-2, 1e-4, 1e-6}) {
    // Receiver normal almost parallel to the emitter plane: the horizon clips the emitter.
    const Vec3 n = Vec3{1, 0, tilt} / norm(Vec3{1, 0, tilt});
    expect_derivatives_match({{0.1, 0.2, 0}, n, e}, 1e-4, 1e-6, "grazing " + std::to_string(tilt));
  }
  for (double aspect : {1e-2, 1e-4}) {
    const auto sliver = ceiling(-0.5, 0.5, -0.5 * aspect, 0.5 * aspect, 1);
    expect_derivatives_match({{0.2, 0.1, 0}, {0, 0, 1}, sliver}, 1e-4, 1e-6,
                             "sliver " + std::to_string(aspect));
    // A point seeing the sliver almost edge-on.
    expect_derivatives_match({{0.2, 3, 0.99}, {0, 0.6, 0.8}, sliver}, 1e-4, 1e-6,
                             "sliver edge-on " + std::to_string(aspect));
  }
}

TEST(PointFormFactor, HardCaseFarFromOrigin) {
  RandomGeometry rg(99);
  for (int trial = 0; trial < 200; ++trial) {
    const auto e = rg.convex_polygon({0, 0, 1}, {rg.uniform(-0.3, 0.3), 0.2, -1}, 4, 0.5, 0.7);
    const Vec3 x{rg.uniform(-1, 1), rg.uniform(-1, 1), 0};
    const Vec3 n = Vec3{rg.uniform(-0.5, 0.5), rg.uniform(-0.5, 0.5), 1};
    const Vec3 nn = n / norm(n);
    const Vec3 offset{1e5, -1e5, 1e5};
    std::vector<Vec3> far = e;
    for (Vec3& v : far) v += offset;
    const auto a = point_form_factor(x, nn, polygon(e), Derivatives::kHessian);
    const auto b = point_form_factor(x + offset, nn, polygon(far), Derivatives::kHessian);
    // The offset inputs are themselves rounded to ~1.5e-11 m.
    EXPECT_NEAR(a.F, b.F, 1e-9 * a.F + 1e-12) << trial;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.grad[i], b.grad[i], 1e-8 * norm(a.grad) + 1e-12);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(a.hessian(i, j), b.hessian(i, j), 1e-7 * (std::fabs(a.hessian(i, j)) + 1));
  }
}

TEST(PointFormFactor, HorizonClipHessianIncludesMovingBoundaryTerm) {
  // A tilted emitter crossing the receiver's plane; move x along the receiver normal.
  const std::vector<Vec3> e{
      {-0.5, -0.5, -0.3}, {-0.5, 0.5, -0.3}, {0.5, 0.5, 0.9}, {0.5, -0.5, 0.9}};
  const ConvexPolygon em = polygon(e);
  ASSERT_LT(em.normal.z, 0);
  for (const Vec3 x : {Vec3{0.3, 0.2, 0.2}, Vec3{0.4, -0.1, 0.3}}) {
    ASSERT_GT(dot(em.normal, x - em.vertices[0]), 0.1);
    const Vec3 n = Vec3{0.2, 0.1, 1} / norm(Vec3{0.2, 0.1, 1});
    const auto f = point_form_factor(x, n, em, Derivatives::kHessian);
    ASSERT_TRUE(f.horizon_clipped);
    expect_derivatives_match({x, n, e}, 1e-4, 1e-7, "clipped");
  }
}

TEST(PointFormFactor, ManyVertexEmitterInTheReceiverPlaneIsSafe) {
  // 32 vertices alternating 5e-10 above and below z = 1: the receiver's plane z = 1 is crossed
  // at every edge, which a convex polygon cannot do; the clip must treat it as coplanar.
  std::vector<Vec3> e;
  for (int i = 0; i < kMaxPolygonVertices; ++i) {
    const double t = -2 * std::numbers::pi * i / kMaxPolygonVertices;
    e.push_back({std::cos(t), std::sin(t), 1 + (i % 2 == 0 ? 5e-10 : -5e-10)});
  }
  const auto em = make_convex_polygon(e);
  ASSERT_TRUE(em.ok()) << em.status();
  const auto f = point_form_factor({0.2, 0.1, 1 - 1e-12}, {0, 0, 1}, *em, Derivatives::kHessian);
  EXPECT_EQ(f.F, 0.0);
  EXPECT_TRUE(is_finite(f.grad));
}

TEST(PointFormFactor, NeverReturnsNonFinite) {
  RandomGeometry rg(3);
  for (int trial = 0; trial < 20000; ++trial) {
    const auto e = rg.convex_polygon(rg.point_in_box(1), rg.unit_vector(), rg.integer(3, 6),
                                     rg.log_uniform(1e-6, 10), rg.log_uniform(1e-4, 1));
    auto em = make_convex_polygon(e);
    if (!em.ok()) continue;
    // Points on vertices, on edges, on the plane, and random ones.
    Vec3 x;
    const Vec3 a = em->vertices[0], b = em->vertices[1];
    switch (trial % 5) {
      case 0:
        x = a;
        break;
      case 1:
        x = a + (b - a) * rg.uniform(0, 1);
        break;
      case 2:
        x = a + (b - a) * rg.uniform(-2, 3) + em->normal * rg.log_uniform(1e-15, 1e-6);
        break;
      case 3:
        x = a + (em->vertices[2] - a) * 0.3 + (b - a) * 0.3;
        break;
      default:
        x = rg.point_in_box(2);
    }
    const Vec3 n = rg.unit_vector();
    const auto f = point_form_factor(x, n, *em, Derivatives::kHessian);
    ASSERT_TRUE(std::isfinite(f.F) && f.F >= 0 && f.F <= 1) << trial;
    ASSERT_TRUE(is_finite(f.grad)) << trial;
    ASSERT_TRUE(std::isfinite(f.abs_error)) << trial;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) ASSERT_TRUE(std::isfinite(f.hessian(i, j))) << trial;
  }
}

}  // namespace
}  // namespace luxbound

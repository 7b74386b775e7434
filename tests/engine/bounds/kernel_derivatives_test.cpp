// The kernel derivative bounds of the second-order scheme (MATH.md 6c, 6d), checked against
// finite differences of an independent long-double kernel over random configurations
// (grazing angles and near contact included), and the interpolation enclosure of F against
// dense samples of the exact point form factor over random receiver/source pairs.
// LUXBOUND_KERNEL_CONFIGS (default 200000) and LUXBOUND_INTERPOLATION_PAIRS (default 20000)
// set the sizes.
#include "src/bounds/kernel_derivatives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>

#include "luxbound/form_factor.h"
#include "luxbound/tangent_frame.h"
#include "support/polygons.h"
#include "support/random_pairs.h"

namespace luxbound {
namespace {

using testing::RandomGeometry;
using LVec = Vec3T<long double>;

int env_count(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::max(1, std::atoi(v)) : fallback;
}

// The reference kernel, written again in long double from its definition.
long double kernel_ld(const LVec& y, const LVec& n_r, const LVec& z, const LVec& n_s) {
  const LVec d = z - y;
  const long double r2 = dot(d, d);
  return dot(n_r, d) * dot(n_s, y - z) / (std::numbers::pi_v<long double> * r2 * r2);
}

struct Config {
  Vec3 y, n_r, z, n_s;
  double r, a, b;
};

// y at the origin, z in front of it and it in front of z; from near contact to far, from
// grazing to head-on.
Config random_config(RandomGeometry& g) {
  Config c;
  c.y = g.point_in_box(2);
  c.r = g.log_uniform(1e-3, 10);
  c.n_r = g.unit_vector();
  Vec3 dir = g.unit_vector();
  if (dot(dir, c.n_r) < 0) dir = -dir;
  if (g.chance(0.2))
    dir = dir - c.n_r * (dot(dir, c.n_r) * (1 - g.log_uniform(1e-6, 1)));  // grazing
  dir = dir / norm(dir);
  c.z = c.y + dir * c.r;
  c.n_s = g.unit_vector();
  if (dot(c.n_s, dir) > 0) c.n_s = -c.n_s;
  if (g.chance(0.2)) {  // grazing at the source
    c.n_s = c.n_s + dir * (dot(c.n_s, -dir) * -(1 - g.log_uniform(1e-6, 1)));
    c.n_s = c.n_s / norm(c.n_s);
  }
  const Vec3 d = c.z - c.y;
  c.a = dot(c.n_r, d);
  c.b = -dot(c.n_s, d);
  return c;
}

Vec3 tangent(RandomGeometry& g, const Vec3& n) {
  const TangentFrame f = TangentFrame::from_normal(n);
  const double phi = g.uniform(0, 2 * std::numbers::pi);
  return f.u * std::cos(phi) + f.v * std::sin(phi);
}

TEST(KernelDerivatives, FormulasAndPointwiseBoundsAgreeWithFiniteDifferences) {
  RandomGeometry g(2024);
  const int n = env_count("LUXBOUND_KERNEL_CONFIGS", 200000);
  double worst_gradient = 0, worst_hessian = 0;
  int checked = 0;
  for (int i = 0; i < n; ++i) {
    const Config c = random_config(g);
    if (!(c.a > 0 && c.b > 0)) continue;
    ++checked;
    const Vec3 t = tangent(g, c.n_s), u = tangent(g, c.n_r), w = tangent(g, c.n_r);
    const LVec y(c.y), z(c.z), nr(c.n_r), ns(c.n_s), lt(t), lu(u), lw(w);
    const long double h = 1e-4L * c.r;
    // Central differences, error O(h^2) relative to the kernel's scale.
    const long double dk_dt =
        (kernel_ld(y, nr, z + lt * h, ns) - kernel_ld(y, nr, z - lt * h, ns)) / (2 * h);
    const long double d2k =
        (kernel_ld(y + (lu + lw) * h, nr, z, ns) - kernel_ld(y + (lu - lw) * h, nr, z, ns) -
         kernel_ld(y - (lu - lw) * h, nr, z, ns) + kernel_ld(y - (lu + lw) * h, nr, z, ns)) /
        (4 * h * h);
    const double r4 = std::pow(c.r, 4);
    const double gradient_bound = 5 * c.b / (std::numbers::pi * r4);
    const double hessian_bound =
        c.a / std::numbers::pi * (8 / (r4 * c.r) + 28 * c.b / (r4 * c.r * c.r));
    const double formula_t = kernel_source_derivative(c.y, c.n_r, c.z, c.n_s, t);
    const double formula_uw = kernel_receiver_second_derivative(c.y, c.n_r, c.z, c.n_s, u, w);
    ASSERT_NEAR(formula_t, static_cast<double>(dk_dt), 1e-5 * gradient_bound) << "config " << i;
    ASSERT_NEAR(formula_uw, static_cast<double>(d2k), 1e-4 * hessian_bound) << "config " << i;
    ASSERT_LE(std::fabs(formula_t), gradient_bound * (1 + 1e-12)) << "config " << i;
    ASSERT_LE(std::fabs(formula_uw), hessian_bound * (1 + 1e-12)) << "config " << i;
    worst_gradient = std::max(worst_gradient, std::fabs(formula_t) / gradient_bound);
    worst_hessian = std::max(worst_hessian, std::fabs(formula_uw) / hessian_bound);
  }
  EXPECT_GT(checked, n / 2);
  std::printf("%d configurations: largest |dK/dt| / bound %.3f, |d2K/du dw| / bound %.3f\n",
              checked, worst_gradient, worst_hessian);
}

// A smooth pair from the shared random pairs: both in front of each other and apart.
bool smooth_pair(RandomGeometry& g, int index, ConvexPolygon& receiver, ConvexPolygon& source) {
  const testing::PairCase c = testing::random_pair(g, index);
  auto r = make_convex_polygon(c.receiver);
  auto s = make_convex_polygon(c.emitter);
  if (!r.ok() || !s.ok()) return false;
  if (!pair_extent(*r, *s).smooth()) return false;
  receiver = *r;
  source = *s;
  return true;
}

// A point of the convex polygon from random weights of its vertices.
Vec3 sample(RandomGeometry& g, const ConvexPolygon& p) {
  double total = 0;
  std::vector<double> w(p.vertices.size());
  for (double& x : w) total += (x = g.chance(0.3) ? 0 : g.uniform(0, 1));
  if (total == 0) return p.vertices[0];
  Vec3 out;
  for (size_t i = 0; i < w.size(); ++i) out += p.vertices[i] * (w[i] / total);
  return out;
}

TEST(KernelDerivatives, PairBoundsHoldAtSampledPointPairs) {
  RandomGeometry g(77);
  int pairs = 0;
  for (int i = 0; pairs < 5000; ++i) {
    ConvexPolygon r, s;
    if (!smooth_pair(g, i, r, s)) continue;
    ++pairs;
    const PairExtent e = pair_extent(r, s);
    const double gb = source_gradient_bound(e), hb = receiver_hessian_bound(e),
                 sb = source_hessian_bound(e);
    for (int k = 0; k < 20; ++k) {
      const Vec3 y = sample(g, r), z = sample(g, s);
      const Vec3 t = tangent(g, s.normal), u = tangent(g, r.normal), w = tangent(g, r.normal);
      ASSERT_LE(std::fabs(kernel_source_derivative(y, r.normal, z, s.normal, t)), gb)
          << "pair " << i;
      ASSERT_LE(std::fabs(kernel_receiver_second_derivative(y, r.normal, z, s.normal, u, w)), hb)
          << "pair " << i;
      // Along the source's plane: long-double central differences of the kernel in z.
      const Vec3 t2 = tangent(g, s.normal);
      const LVec ly(y), lz(z), nr(r.normal), ns(s.normal), lt(t), lt2(t2);
      const long double h = 1e-4L * e.r_min;
      const long double d2k =
          (kernel_ld(ly, nr, lz + (lt + lt2) * h, ns) - kernel_ld(ly, nr, lz + (lt - lt2) * h, ns) -
           kernel_ld(ly, nr, lz - (lt - lt2) * h, ns) +
           kernel_ld(ly, nr, lz - (lt + lt2) * h, ns)) /
          (4 * h * h);
      ASSERT_LE(std::fabs(static_cast<double>(d2k)), sb * (1 + 1e-4)) << "pair " << i;
    }
  }
}

TEST(KernelDerivatives, InterpolationSigma) {
  const double l = 2;
  // Equilateral: the circumradius^2 is l^2 / 3; right isosceles: the hypotenuse^2 / 4.
  EXPECT_NEAR(interpolation_sigma2(
                  testing::polygon({{0, 0, 0}, {l, 0, 0}, {l / 2, l * std::sqrt(3.0) / 2, 0}})),
              l * l / 3, 1e-9);
  EXPECT_NEAR(interpolation_sigma2(testing::polygon({{0, 0, 0}, {l, 0, 0}, {0, l, 0}})),
              2 * l * l / 4, 1e-9);
  EXPECT_NEAR(interpolation_sigma2(testing::polygon({{0, 0, 0}, {3, 0, 0}, {4, 1, 0}, {1, 1, 0}})),
              (9 + 2) / 4.0, 1e-9);
  EXPECT_TRUE(std::isinf(
      interpolation_sigma2(testing::polygon({{0, 0, 0}, {3, 0, 0}, {2, 1, 0}, {1, 1, 0}}))));
}

TEST(KernelDerivatives, PairsThatTouchOrSeeEachOthersBackHaveNoCurvatureBound) {
  const ConvexPolygon floor = testing::polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const ConvexPolygon wall = testing::polygon({{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}});
  EXPECT_FALSE(pair_extent(floor, wall).smooth());  // they share an edge
  const ConvexPolygon ceiling_up = testing::polygon({{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}});
  EXPECT_FALSE(pair_extent(floor, ceiling_up).smooth());  // the floor sees its back
  EXPECT_TRUE(std::isinf(interpolation_error_bound(floor, wall)));
  const ConvexPolygon ceiling = testing::polygon({{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}});
  EXPECT_TRUE(pair_extent(floor, ceiling).smooth());
  EXPECT_TRUE(std::isfinite(interpolation_error_bound(floor, ceiling)));
}

TEST(KernelDerivatives, PolarMoments) {
  EXPECT_NEAR(polar_moment(testing::polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}})), 1.0 / 6,
              1e-12);
  const double a = 3, b = 0.5;  // a rectangle, tilted out of the axes: ab (a^2 + b^2) / 12
  EXPECT_NEAR(polar_moment(testing::polygon({{0, 0, 0}, {a, 0, a}, {a, b, a}, {0, b, 0}})),
              a * std::sqrt(2.0) * b * (2 * a * a + b * b) / 12, 1e-11);
  // A right triangle with legs 1, 1: I_x + I_y about its centroid = 1/36 + 1/36.
  EXPECT_NEAR(polar_moment(testing::polygon({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})), 1.0 / 18, 1e-12);
}

// g.M1(y) by quadrature: S cut into 4^6 triangles per fan triangle, with the edge-midpoint
// rule (exact for quadratics).
double moment_by_quadrature(const Vec3& y, const Vec3& n_r, const ConvexPolygon& s, const Vec3& g) {
  Vec3 c;
  double area = 0;
  for (size_t i = 1; i + 1 < s.vertices.size(); ++i) {
    const double a =
        0.5 * norm(cross(s.vertices[i] - s.vertices[0], s.vertices[i + 1] - s.vertices[0]));
    c += (s.vertices[0] + s.vertices[i] + s.vertices[i + 1]) * (a / 3);
    area += a;
  }
  c = c / area;
  double total = 0;
  std::function<void(const Vec3&, const Vec3&, const Vec3&, int)> integrate =
      [&](const Vec3& p, const Vec3& q, const Vec3& r, int level) {
        const Vec3 pq = (p + q) * 0.5, qr = (q + r) * 0.5, rp = (r + p) * 0.5;
        if (level == 0) {
          const double a = 0.5 * norm(cross(q - p, r - p));
          for (const Vec3& z : {pq, qr, rp})
            total += a / 3 * kernel(y, n_r, z, s.normal) * dot(g, z - c);
          return;
        }
        integrate(p, pq, rp, level - 1);
        integrate(pq, q, qr, level - 1);
        integrate(rp, qr, r, level - 1);
        integrate(pq, qr, rp, level - 1);
      };
  for (size_t i = 1; i + 1 < s.vertices.size(); ++i)
    integrate(s.vertices[0], s.vertices[i], s.vertices[i + 1], 6);
  return total;
}

TEST(KernelDerivatives, SourceMomentBoundHoldsAgainstQuadrature) {
  RandomGeometry g(4242);
  int pairs = 0;
  double worst = 0;
  for (int i = 0; pairs < 300; ++i) {
    ConvexPolygon r, s;
    if (!smooth_pair(g, i, r, s)) continue;
    // Away from contact, where the quadrature is accurate to far below the bound.
    if (pair_extent(r, s).r_min < 0.2 * std::max(r.diameter, s.diameter)) continue;
    ++pairs;
    const Vec3 slope = tangent(g, s.normal) * g.log_uniform(0.1, 100);
    const double bound = source_moment_bound(r, s, norm(slope));
    for (int k = 0; k < 4; ++k) {
      const Vec3 y = sample(g, r);
      const double m = moment_by_quadrature(y, r.normal, s, slope);
      ASSERT_LE(std::fabs(m), bound) << "pair " << i;
      worst = std::max(worst, std::fabs(m) / bound);
    }
  }
  std::printf("%d pairs: largest |g.M1| / bound %.3f\n", pairs, worst);
}

// The interpolant of F at the receiver's vertices, at a point given by its weights.
TEST(KernelDerivatives, InterpolationEnclosureHoldsOverDenseSamples) {
  RandomGeometry g(31337);
  const int n = env_count("LUXBOUND_INTERPOLATION_PAIRS", 20000);
  int pairs = 0;
  double worst = 0, worst_split = 0, split_ratio_sum = 0;
  for (int i = 0; pairs < n; ++i) {
    ConvexPolygon r, s;
    if (!smooth_pair(g, i, r, s)) continue;
    const double bound = interpolation_error_bound(r, s);
    if (!std::isfinite(bound)) continue;
    ++pairs;
    // With the source split for the bound: never wider, and it holds too.
    const double split = curvature_coefficient(r, s, 2) * interpolation_sigma2(r);
    ASSERT_LE(split, bound * (1 + 1e-12));
    split_ratio_sum += split / bound;
    const auto& v = r.vertices;
    std::vector<double> fv;
    double rounding = 0;
    for (const Vec3& x : v) {
      const PointFormFactor f = point_form_factor(x, r.normal, s, Derivatives::kNone);
      fv.push_back(f.F);
      rounding = std::max(rounding, f.abs_error);
    }
    constexpr int kSide = 8;  // (kSide + 1)^2 samples, edges and corners included
    for (int a = 0; a <= kSide; ++a) {
      for (int b = 0; b <= kSide; ++b) {
        const double p = double(a) / kSide, q = double(b) / kSide;
        Vec3 y;
        double interpolated;
        if (v.size() == 3) {
          if (p + q > 1) continue;
          y = v[0] + (v[1] - v[0]) * p + (v[2] - v[0]) * q;
          interpolated = fv[0] * (1 - p - q) + fv[1] * p + fv[2] * q;
        } else {
          y = v[0] + (v[1] - v[0]) * p + (v[3] - v[0]) * q;
          interpolated =
              fv[0] * (1 - p) * (1 - q) + fv[1] * p * (1 - q) + fv[2] * p * q + fv[3] * (1 - p) * q;
        }
        const PointFormFactor f = point_form_factor(y, r.normal, s, Derivatives::kNone);
        const double error = std::fabs(f.F - interpolated);
        ASSERT_LE(error, split + 2 * (rounding + f.abs_error))
            << "pair " << i << " sample " << a << "," << b;
        if (bound > 0) worst = std::max(worst, error / bound);
        if (split > 0) worst_split = std::max(worst_split, error / split);
      }
    }
  }
  std::printf(
      "%d pairs: largest |F - I F| / bound %.3f (with the source split twice %.3f, "
      "that bound %.3f of the undivided one on average)\n",
      pairs, worst, worst_split, split_ratio_sum / pairs);
}

}  // namespace
}  // namespace luxbound

// Independent references for the form-factor kernel:
//  - cubature_form_factor: adaptive cubature of the point-to-area kernel over the emitter
//    (no contour formula involved);
//  - the kernel re-run in long double, differentiated by Richardson-extrapolated central
//    differences, for the gradient and the Hessian.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "luxbound/form_factor.h"

namespace luxbound::testing {

using LVec3 = Vec3T<long double>;

inline std::vector<LVec3> to_long(const std::vector<Vec3>& v) { return {v.begin(), v.end()}; }

inline PointFormFactorT<long double> kernel_ld(const LVec3& x, const LVec3& n,
                                               const std::vector<LVec3>& e, const LVec3& ns,
                                               Derivatives d) {
  return point_form_factor<long double>(x, n, e, ns, d);
}

// Richardson-extrapolated central difference of f at t = 0 (two levels: error O(h^6)).
inline long double richardson(const std::function<long double(long double)>& f, long double h) {
  auto central = [&](long double s) { return (f(s) - f(-s)) / (2 * s); };
  const long double d1 = central(h), d2 = central(h / 2), d3 = central(h / 4);
  const long double r1 = (4 * d2 - d1) / 3, r2 = (4 * d3 - d2) / 3;
  return (16 * r2 - r1) / 15;
}

inline Vec3T<long double> fd_gradient(const LVec3& x, const LVec3& n, const std::vector<LVec3>& e,
                                      const LVec3& ns, long double h) {
  std::array<long double, 3> g{};
  for (int a = 0; a < 3; ++a) {
    LVec3 dir;
    (a == 0 ? dir.x : a == 1 ? dir.y : dir.z) = 1;
    g[a] = richardson(
        [&](long double t) { return kernel_ld(x + dir * t, n, e, ns, Derivatives::kNone).F; }, h);
  }
  return {g[0], g[1], g[2]};
}

// Hessian as the Richardson difference of the analytic long-double gradient, which is itself
// checked against differences of F.
inline Mat3T<long double> fd_hessian(const LVec3& x, const LVec3& n, const std::vector<LVec3>& e,
                                     const LVec3& ns, long double h) {
  Mat3T<long double> H;
  for (int b = 0; b < 3; ++b) {
    LVec3 dir;
    (b == 0 ? dir.x : b == 1 ? dir.y : dir.z) = 1;
    for (int a = 0; a < 3; ++a) {
      H(a, b) = richardson(
          [&](long double t) {
            return kernel_ld(x + dir * t, n, e, ns, Derivatives::kGradient).grad[a];
          },
          h);
    }
  }
  return H;
}

// Adaptive cubature of cos(theta_x) cos(theta_y) / (pi r^2) over the part of the convex
// emitter in front of the receiver's plane. The polygon is clipped there by a plain
// Sutherland-Hodgman pass, fanned into triangles, and each triangle is integrated with a
// Duffy-mapped 8x8 Gauss-Legendre rule, split in four until parent and children agree.
class CubatureFormFactor {
 public:
  CubatureFormFactor(double rel_tol) : rel_tol_(rel_tol) {
    // 8-point Gauss-Legendre on [0, 1] (Golub-Welsch values, independent of the engine's).
    const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                         0.9602898564975363};
    const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                         0.1012285362903763};
    for (int i = 0; i < 4; ++i) {
      nodes_[i] = 0.5 * (1 - x[3 - i]);
      weights_[i] = 0.5 * w[3 - i];
      nodes_[7 - i] = 0.5 * (1 + x[3 - i]);
      weights_[7 - i] = 0.5 * w[3 - i];
    }
  }

  // The kernel's integral and its first moment, integral of K (y - c), together.
  struct Integral {
    double F = 0;
    Vec3 moment;
    Integral operator+(const Integral& o) const { return {F + o.F, moment + o.moment}; }
  };

  double operator()(const Vec3& x, const Vec3& n, const std::vector<Vec3>& emitter,
                    const Vec3& ns) {
    return integrate(x, n, emitter, ns, x).F;
  }

  Integral integrate(const Vec3& x, const Vec3& n, const std::vector<Vec3>& emitter, const Vec3& ns,
                     const Vec3& c) {
    if (dot(ns, x - emitter[0]) <= 0) return {};
    std::vector<Vec3> clipped;
    for (size_t i = 0; i < emitter.size(); ++i) {
      const Vec3 a = emitter[i], b = emitter[(i + 1) % emitter.size()];
      const double ha = dot(n, a - x), hb = dot(n, b - x);
      if (ha > 0) clipped.push_back(a);
      if ((ha > 0) != (hb > 0)) clipped.push_back(a + (b - a) * (ha / (ha - hb)));
    }
    if (clipped.size() < 3) return {};
    Integral total;
    for (size_t i = 1; i + 1 < clipped.size(); ++i) {
      total = total + adapt(x, n, ns, c, clipped[0], clipped[i], clipped[i + 1], 0);
    }
    return total;
  }

 private:
  Integral rule(const Vec3& x, const Vec3& n, const Vec3& ns, const Vec3& c, const Vec3& a,
                const Vec3& b, const Vec3& cc) const {
    // Duffy map (u, v) in [0,1]^2 -> a + u (b - a) + u v (cc - b), Jacobian u * 2 * area.
    const double twice_area = norm(cross(b - a, cc - a));
    Integral sum;
    for (int i = 0; i < 8; ++i) {
      for (int j = 0; j < 8; ++j) {
        const double u = nodes_[i], v = nodes_[j];
        const Vec3 y = a + (b - a) * u + (cc - b) * (u * v);
        const Vec3 d = y - x;
        const double r2 = dot(d, d);
        const double k =
            std::max(0.0, dot(n, d)) * std::max(0.0, -dot(ns, d)) / (std::numbers::pi * r2 * r2);
        const double wk = weights_[i] * weights_[j] * u * k * twice_area;
        sum.F += wk;
        sum.moment += (y - c) * wk;
      }
    }
    return sum;
  }

  Integral adapt(const Vec3& x, const Vec3& n, const Vec3& ns, const Vec3& c, const Vec3& a,
                 const Vec3& b, const Vec3& cc, int depth) {
    const Integral whole = rule(x, n, ns, c, a, b, cc);
    const Vec3 ab = (a + b) * 0.5, bc = (b + cc) * 0.5, ca = (cc + a) * 0.5;
    const Integral parts = rule(x, n, ns, c, a, ab, ca) + rule(x, n, ns, c, ab, b, bc) +
                           rule(x, n, ns, c, ca, bc, cc) + rule(x, n, ns, c, ab, bc, ca);
    // The moment to the same tolerance, on the scale of |y - c| F.
    const double scale = norm(a - c) + norm(b - c) + norm(cc - c);
    const bool converged =
        std::fabs(parts.F - whole.F) <= rel_tol_ * std::fabs(parts.F) &&
        norm(parts.moment - whole.moment) <= rel_tol_ * scale * std::fabs(parts.F);
    if (depth >= 12 || converged) return parts;
    return adapt(x, n, ns, c, a, ab, ca, depth + 1) + adapt(x, n, ns, c, ab, b, bc, depth + 1) +
           adapt(x, n, ns, c, ca, bc, cc, depth + 1) + adapt(x, n, ns, c, ab, bc, ca, depth + 1);
  }

  double rel_tol_;
  double nodes_[8], weights_[8];
};

}  // namespace luxbound::testing

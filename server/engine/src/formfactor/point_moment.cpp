// Derivation. Let m be the source's unit normal, d = m.(x - y) > 0 the height of x over its
// plane, x' = x - d m the foot, and s = y - x' (in the plane), rho = |s|. Then
//   K = d (n_t.s - d n_m) / (pi (rho^2 + d^2)^2),  n_m = n.m, n_t = n - n_m m,
//   F = (d / pi) (n_t.I1 - d n_m I0),  T = int K s = (d / pi) (I2 n_t - d n_m I1),
// with I0, I1, I2 the integrals of 1, s, s s^T over S against 1 / (rho^2 + d^2)^2, and
// int K (y - c) = T + (x' - c) F. By the gradient and divergence theorems (nu the outward
// unit normal of the boundary in the plane):
//   I1 = oint phi nu,  phi = -1 / (2 (rho^2 + d^2)),
//   d^2 I0 = oint (s.nu) / (2 (rho^2 + d^2)),
//   I2 n_t = oint s phi (nu.n_t) + n_t J / 2,  J = int_S 1 / (rho^2 + d^2) = oint (s.nu) f,
//   f = ln(1 + rho^2 / d^2) / (2 rho^2).
// On an edge s = h nu + t u (t0 <= t <= t1, h = s.nu its signed distance from x') every
// integral is elementary but the last: with c^2 = h^2 + d^2,
//   int dt / (c^2 + t^2) = atan2(c (t1 - t0), c^2 + t0 t1) / c,
//   int t dt / (c^2 + t^2) = ln((c^2 + t1^2) / (c^2 + t0^2)) / 2,
//   h int f dt = sign(h) [Lambda(k, phi1) - Lambda(k, phi0)] / 2,  k = |h| / d,
//   phi_i = atan(t_i / |h|),  Lambda(k, phi) = int_0^phi ln(1 + k^2 sec^2 psi) dpsi
//                                             = -phi ln q + S(q, 2 phi) - Cl2(pi - 2 phi),
// where q = (sqrt(1 + k^2) - k)^2 and S(q, theta) = sum (-1)^(j+1) q^j sin(j theta) / j^2
// = -Im Li2(q e^{i (theta + pi)}) (from ln(cos^2 + k^2) = -ln(4 q) + 2 sum (-1)^(j+1) q^j
// cos(2 j psi) / j + ..., and int ln cos = -phi ln 2 + Cl2(pi - 2 phi) / 2).
//
// Error model, as in point_form_factor.cpp: every term is exact up to a few roundings of its
// own size, so the error is eps times the sum of the terms' magnitudes (and the dilogarithm's
// own error), times 16.
#include "src/formfactor/point_moment.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "src/math/dilogarithm.h"
#include "src/math/polygon_clip.h"

namespace luxbound {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();
// x this close to the source's plane (relative to the source's size) lies on it.
constexpr double kTouchHeight = 1e-12;

// Lambda(k, phi) of the derivation, phi in (-pi/2, pi/2), q = (sqrt(1 + k^2) - k)^2.
double lambda(double q, double log_q, double phi) {
  return -phi * log_q - imaginary_dilogarithm(q, 2 * phi + kPi) - clausen2(kPi - 2 * phi);
}

}  // namespace

PointMoment point_moment(const Vec3& x, const Vec3& n, const ConvexPolygon& source, const Vec3& c) {
  PointMoment out;
  const Vec3& m = source.normal;
  const size_t count = source.vertices.size();
  VertexBuffer<double> rel, clipped;
  double size = 0;
  for (size_t i = 0; i < count; ++i) {
    rel.v[i] = source.vertices[i] - x;
    size = std::max(size, max_abs(source.vertices[i] - source.vertices[0]));
  }
  const double d = -dot(m, rel.v[0]);
  if (!(d > kTouchHeight * size)) {
    out.singular = std::fabs(d) <= kTouchHeight * size;
    return out;
  }
  const ClipResult clip = clip_to_half_space<double>(rel.first(count), n, 0, clipped.all());
  if (clip.size < 3) return out;

  const double n_m = dot(n, m);
  const Vec3 n_t = n - m * n_m;
  const bool tilted = max_abs(n_t) > 0;
  const double d2 = d * d;
  Vec3 i1, i2_nt;
  double d2_i0 = 0, j = 0;
  double size_i1 = 0, size_i0 = 0, size_i2 = 0, size_j = 0;
  for (size_t a = 0; a < clip.size; ++a) {
    // s of the edge's ends: the clipped vertices (relative to x) moved up to the plane.
    const Vec3 sa = clipped.v[a] + m * d;
    const Vec3 sb = clipped.v[(a + 1) % clip.size] + m * d;
    const Vec3 e = sb - sa;
    const double length = norm(e);
    if (length == 0) continue;
    const Vec3 u = e / length;
    const Vec3 nu = cross(u, m);
    const double h = dot(sa, nu), t0 = dot(sa, u), t1 = t0 + length;
    const double c2 = h * h + d2, cc = std::sqrt(c2);
    const double e1 = std::atan2(cc * length, c2 + t0 * t1) / cc;
    const double et = 0.5 * std::log((c2 + t1 * t1) / (c2 + t0 * t0));
    i1 += nu * (-0.5 * e1);
    size_i1 += 0.5 * std::fabs(e1);
    d2_i0 += 0.5 * h * e1;
    size_i0 += 0.5 * std::fabs(h * e1);
    const double w = -0.5 * dot(nu, n_t);
    i2_nt += (nu * (h * e1) + u * et) * w;
    size_i2 += std::fabs(w) * (std::fabs(h * e1) + std::fabs(et));
    if (!tilted || h == 0) continue;
    const double k = std::fabs(h) / d;
    // sqrt(q) = sqrt(1 + k^2) - k, written cancellation-free.
    const double q_root = 1 / (std::sqrt(1 + k * k) + k);
    const double q = q_root * q_root, log_q = 2 * std::log(q_root);
    const double phi0 = std::atan(t0 / std::fabs(h)), phi1 = std::atan(t1 / std::fabs(h));
    const double l0 = lambda(q, log_q, phi0), l1 = lambda(q, log_q, phi1);
    const double sign = h > 0 ? 0.5 : -0.5;
    j += sign * (l1 - l0);
    size_j +=
        0.5 * (std::fabs(l0) + std::fabs(l1) + std::fabs(phi0 * log_q) + std::fabs(phi1 * log_q)) +
        2 * kDilogarithmError / kEps;
  }
  i2_nt += n_t * (0.5 * j);
  const Vec3 t = (i2_nt - i1 * (d * n_m)) * (d / kPi);
  out.F = std::max(0.0, (d * dot(n_t, i1) - n_m * d2_i0) / kPi);
  const Vec3 foot = x - m * d;
  out.moment = t + (foot - c) * out.F;
  // |T| terms: d (|I2 n_t| + d |I1|) / pi; F's: (d |I1| + |d^2 I0|) / pi, times |x' - c|.
  const double f_size = (d * size_i1 + size_i0) / kPi;
  const double t_size = d * (size_i2 + 0.5 * size_j + d * size_i1) / kPi;
  out.abs_error = 16 * kEps * (t_size + norm(foot - c) * f_size) * static_cast<double>(clip.size);
  return out;
}

}  // namespace luxbound

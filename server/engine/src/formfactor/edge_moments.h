// Line integrals of powers of 1/q along one emitter edge, q(s) = s^2 + h^2, where s is the
// arc length measured from the foot of the perpendicular from the receiver point and h is the
// distance to the edge's line (MATH.md section 1, "edge integrals", rewritten in the foot
// frame, which keeps the Hessian's per-edge terms from cancelling near an edge).
#pragma once

#include <cmath>

#include "src/math/gauss_legendre.h"

namespace luxbound {

template <class T>
struct EdgeMoments {
  T A2 = 0, B2 = 0;          // int 1/q^2, int s/q^2
  T A3 = 0, B3 = 0, C3 = 0;  // int 1/q^3, int s/q^3, int s^2/q^3
};

// Below this subtended angle the closed forms for A2, A3, C3 are differences of nearly equal
// terms; Gauss-Legendre on a graded partition is used instead (MATH.md, "small edge angle").
inline constexpr double kQuadratureAngle = 0.1;

namespace detail {

template <class T, int N>
void add_gauss_piece(T a, T b, T h2, bool third, EdgeMoments<T>& m) {
  const auto& rule = gauss_legendre<N>();
  const T mid = (a + b) / 2, half = (b - a) / 2;
  for (int i = 0; i < N; ++i) {
    const T s = mid + half * T(rule.nodes[i]);
    const T w = half * T(rule.weights[i]);
    const T inv_q = 1 / (s * s + h2);
    const T inv_q2 = inv_q * inv_q;
    m.A2 += w * inv_q2;
    if (third) {
      const T inv_q3 = inv_q2 * inv_q;
      m.A3 += w * inv_q3;
      m.C3 += w * s * s * inv_q3;
    }
  }
}

// Integrates over [a, b] (a nearer to the complex singularities s = +-ih than b) in pieces no
// longer than the distance from their near end to the singularity; each piece then lies well
// inside the region where an N-point rule converges to full precision.
template <class T>
void add_graded(T a, T b, T h2, bool third, EdgeMoments<T>& m) {
  using std::fabs;
  using std::sqrt;
  const T dir = b > a ? T(1) : T(-1);
  T lo = a;
  for (int guard = 0; guard < 4000 && dir * (b - lo) > 0; ++guard) {
    const T dist = sqrt(lo * lo + h2);
    const T remaining = fabs(b - lo);
    const T len = remaining < dist ? remaining : dist;
    const T hi = lo + dir * len;
    // Rule order from the convergence rate rho ~ 4 dist / len: each tier errs below 1e-16.
    if (len <= dist / 256) {
      add_gauss_piece<T, 3>(lo, hi, h2, third, m);
    } else if (len <= dist / 32) {
      add_gauss_piece<T, 4>(lo, hi, h2, third, m);
    } else if (len <= dist / 8) {
      add_gauss_piece<T, 6>(lo, hi, h2, third, m);
    } else if (len <= dist / 2) {
      add_gauss_piece<T, 10>(lo, hi, h2, third, m);
    } else {
      add_gauss_piece<T, 16>(lo, hi, h2, third, m);
    }
    lo = (len == remaining) ? b : hi;
  }
}

}  // namespace detail

// s0 < s1 are the arc-length coordinates of the edge's ends, q0 = s0^2 + h^2 and
// q1 = s1^2 + h^2 their squared distances (with their inverses), a1 = int 1/q (from the
// subtended angle, accurate in every regime), gamma the subtended angle, inv_h2 = 1/h^2.
// `third` asks for the q^-3 moments (Hessian).
template <class T>
EdgeMoments<T> edge_moments(T s0, T s1, T h, T q0, T q1, T inv_q0, T inv_q1, T inv_h2, T a1,
                            T gamma, bool third) {
  EdgeMoments<T> m;
  const T len = s1 - s0;
  // Differences of 1/q^k in factored form: exact cancellation-free expressions.
  m.B2 = len * (s0 + s1) * T(0.5) * inv_q0 * inv_q1;
  if (third) m.B3 = len * (s0 + s1) * (q0 + q1) * T(0.25) * (inv_q0 * inv_q0) * (inv_q1 * inv_q1);
  if (gamma >= T(kQuadratureAngle)) {
    m.A2 = (s1 * inv_q1 - s0 * inv_q0 + a1) * T(0.5) * inv_h2;
    if (third) {
      const T ends = s1 * inv_q1 * inv_q1 - s0 * inv_q0 * inv_q0;
      m.A3 = (ends + 3 * m.A2) * T(0.25) * inv_h2;
      m.C3 = (m.A2 - ends) * T(0.25);
    }
    return m;
  }
  const T h2 = h * h;
  if (s0 >= 0) {
    detail::add_graded(s0, s1, h2, third, m);
  } else if (s1 <= 0) {
    detail::add_graded(s1, s0, h2, third, m);
    // Integrated from s1 down to s0: flip the sign of the (negatively oriented) pieces.
    m.A2 = -m.A2;
    m.A3 = -m.A3;
    m.C3 = -m.C3;
  } else {
    EdgeMoments<T> left;
    detail::add_graded(T(0), s1, h2, third, m);
    detail::add_graded(T(0), s0, h2, third, left);
    m.A2 -= left.A2;
    m.A3 -= left.A3;
    m.C3 -= left.C3;
  }
  return m;
}

}  // namespace luxbound

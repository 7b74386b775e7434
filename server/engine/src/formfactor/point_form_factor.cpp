// Contour-integral form factor (MATH.md section 1) with gradient and Hessian in one pass.
//
// Error model: each edge term gamma * (n . c/|c|) is exact up to the rounding of c = r x e,
// whose direction errs by about eps |r| |e| / |c| near an edge's line; the sum adds m eps of
// its magnitude. The derivatives are sums of per-edge terms that cancel near an edge lying in
// the receiver's plane (terms ~1/d^2 summing to O(1)), so their error is eps times the sum of
// the terms' magnitudes. Each *_abs_error is 16x its estimate: a model, not a proof; the
// bounds widen by them and treat a Hessian as definite only beyond its error.
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "luxbound/form_factor.h"
#include "src/formfactor/edge_moments.h"
#include "src/math/polygon_clip.h"

namespace luxbound {
namespace {

// A receiver point this close to an emitter edge (relative to the edge length) touches it.
constexpr double kTouchDistance = 1e-12;

template <class T>
bool all_finite(const PointFormFactorT<T>& f) {
  using std::isfinite;
  if (!isfinite(f.F) || !is_finite(f.grad)) return false;
  for (const auto& row : f.hessian.m)
    for (T v : row)
      if (!isfinite(v)) return false;
  return true;
}

// True when x, lying in the emitter's plane, is inside or on the closed polygon.
template <class T>
bool on_closed_polygon(const Vec3T<T>& x, std::span<const Vec3T<T>> e, const Vec3T<T>& ns) {
  const size_t m = e.size();
  for (size_t i = 0; i < m; ++i) {
    const Vec3T<T> edge = e[(i + 1) % m] - e[i];
    const Vec3T<T> to_x = x - e[i];
    if (dot(ns, cross(edge, to_x)) < -T(kTouchDistance) * dot(edge, edge)) return false;
  }
  return true;
}

}  // namespace

template <class T>
PointFormFactorT<T> point_form_factor(const Vec3T<T>& x, const Vec3T<T>& n,
                                      std::span<const Vec3T<T>> emitter, const Vec3T<T>& ns,
                                      Derivatives what) {
  using std::atan2;
  using std::fabs;
  using std::sqrt;
  constexpr T kPi = std::numbers::pi_v<T>;
  constexpr T kEps = std::numeric_limits<T>::epsilon();
  PointFormFactorT<T> out;
  const size_t m = emitter.size();

  // One-sided emitter: nothing is received at or behind its plane.
  const T height = dot(ns, x - emitter[0]);
  if (!(height > 0)) {
    T scale = 0;
    for (size_t i = 0; i < m; ++i) scale = std::max(scale, max_abs(emitter[i] - emitter[0]));
    out.singular = fabs(height) <= T(kTouchDistance) * scale && on_closed_polygon(x, emitter, ns);
    return out;
  }

  // Horizon clip, in coordinates relative to x (cancellation-free for far-off origins).
  std::array<Vec3T<T>, kMaxPolygonVertices> rel;
  std::array<Vec3T<T>, kMaxPolygonVertices + 1> r;
  for (size_t i = 0; i < m; ++i) rel[i] = emitter[i] - x;
  const ClipResult clip = clip_to_half_space<T>(std::span(rel.data(), m), n, T(0), r);
  const size_t k = clip.size;
  if (k < 3) return out;  // nothing of the emitter is in front of the receiver
  out.horizon_clipped = clip.cut;
  const int clip_edge = clip.clip_edge;

  const bool grad = what != Derivatives::kNone;
  const bool hess = what == Derivatives::kHessian;
  T sum = 0, err = 0, gerr = 0, herr = 0;
  Vec3T<T> gsum;
  Mat3T<T> hsum;
  T clip_a2 = 0;  // int 1/q^2 ds along the clip edge, for the moving-horizon Hessian term
  for (size_t i = 0; i < k; ++i) {
    const Vec3T<T>& r0 = r[i];
    const Vec3T<T>& r1 = r[(i + 1) % k];
    const Vec3T<T> e = r1 - r0;
    const T a2 = dot(e, e);
    if (a2 == 0) continue;  // a clip vertex that coincides with an emitter vertex
    const Vec3T<T> c = cross(r0, e);
    const T cn = norm(c);
    const T dt = dot(r0, r1);
    const T gamma = atan2(cn, dt);
    const T q0 = dot(r0, r0), q1 = dot(r1, r1);
    // x on the closed edge segment: derivatives diverge there.
    if (dt <= 0 && cn * cn <= T(kTouchDistance * kTouchDistance) * a2 * a2) {
      out.singular = true;
      continue;
    }
    const T term = cn > 0 ? gamma * dot(n, c) / cn : T(0);
    // gamma / |c|, also in the collinear limit (x on the edge's line, beyond its ends).
    const T ratio = cn > 0 ? gamma / cn : 1 / dt;
    sum += term;
    err += fabs(term) * T(m + 2) + ratio * sqrt(q0 * a2);
    if (!grad) continue;

    const T a = sqrt(a2);
    const Vec3T<T> eh = e / a;
    const T s0 = dot(r0, eh);
    const T s1 = s0 + a;
    const T h = cn / a;
    const Vec3T<T> p = r0 - eh * s0;  // foot of the perpendicular from x, relative to x
    const T mu = dot(n, cross(p, eh));
    const T a1 = ratio * a;  // int 1/q ds = gamma / h
    const EdgeMoments<T> mo = edge_moments(s0, s1, h, q0, q1, a1, gamma, hess);
    const Vec3T<T> nxe = cross(n, eh);
    const Vec3T<T> v = p * mo.A2 + eh * mo.B2;
    gsum += nxe * a1 + v * (2 * mu);
    const T vn = norm(v), pn = norm(p);
    gerr += a1 + 2 * fabs(mu) * vn;
    if (hess) {
      herr += 2 * vn + fabs(mu * mo.A2) +
              2 * fabs(mu) * (2 * pn * pn * mo.A3 + 4 * pn * fabs(mo.B3) + 2 * mo.C3);
      hsum += Mat3T<T>::sym_outer(nxe, v);
      hsum += Mat3T<T>::identity() * (-mu * mo.A2);
      Mat3T<T> w = Mat3T<T>::sym_outer(p, p) * mo.A3;
      w += Mat3T<T>::sym_outer(p, eh) * (2 * mo.B3);
      w += Mat3T<T>::sym_outer(eh, eh) * mo.C3;
      hsum += w * (2 * mu);
      if (static_cast<int>(i) == clip_edge) clip_a2 = mo.A2;
    }
  }

  out.F = std::clamp(-sum / (2 * kPi), T(0), T(1)) + T(0);  // + 0 turns -0 into +0
  out.abs_error = 16 * kEps * err / (2 * kPi);
  if (out.singular) {
    out.abs_error = 1;  // F is discontinuous on the emitter's boundary
    return out;
  }
  if (grad) {
    out.grad = gsum * (-1 / (2 * kPi));
    out.grad_abs_error = 16 * kEps * gerr / (2 * kPi);
  }
  if (hess) {
    out.hessian = hsum * (-1 / kPi);
    out.hessian_abs_error = 16 * kEps * herr / kPi;
    if (clip_edge >= 0) {
      // Moving x along n moves the horizon across the emitter: d2F/dn2 gains
      // height * int_L ds/q^2 / (pi sin(angle between the planes)); tangential moves do not.
      const T sin_phi = norm(cross(n, ns));
      const T extra = height * clip_a2 / (kPi * sin_phi);
      const Vec3T<T> nn = n;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) out.hessian(a, b) += extra * nn[a] * nn[b];
    }
  }
  if (!all_finite(out)) {
    out.singular = true;
    out.grad = {};
    out.hessian = {};
  }
  return out;
}

template PointFormFactorT<double> point_form_factor<double>(const Vec3T<double>&,
                                                            const Vec3T<double>&,
                                                            std::span<const Vec3T<double>>,
                                                            const Vec3T<double>&, Derivatives);
template PointFormFactorT<long double> point_form_factor<long double>(
    const Vec3T<long double>&, const Vec3T<long double>&, std::span<const Vec3T<long double>>,
    const Vec3T<long double>&, Derivatives);

}  // namespace luxbound

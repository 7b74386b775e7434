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
  VertexBuffer<T> rel, clipped;
  for (size_t i = 0; i < m; ++i) rel.v[i] = emitter[i] - x;
  const ClipResult clip = clip_to_half_space<T>(rel.first(m), n, T(0), clipped.all());
  const Vec3T<T>* r = clipped.v;
  const size_t k = clip.size;
  if (k < 3) return out;  // nothing of the emitter is in front of the receiver
  out.horizon_clipped = clip.cut;
  const int clip_edge = clip.clip_edge;

  const bool grad = what != Derivatives::kNone;
  const bool hess = what == Derivatives::kHessian;
  // Squared distances to the vertices, each shared by the two edges that meet there.
  T q[kMaxPolygonVertices + 1], inv_q[kMaxPolygonVertices + 1];
  for (size_t i = 0; i < k; ++i) q[i] = dot(r[i], r[i]);
  if (grad)
    for (size_t i = 0; i < k; ++i) inv_q[i] = 1 / q[i];
  T sum = 0, err = 0, gerr = 0, herr = 0;
  Vec3T<T> gsum;
  std::array<T, 6> hsum{};  // xx, xy, xz, yy, yz, zz
  T clip_a2 = 0;            // int 1/q^2 ds along the clip edge, for the moving-horizon Hessian term
  for (size_t i = 0; i < k; ++i) {
    const size_t j = (i + 1) % k;
    const Vec3T<T>& r0 = r[i];
    const Vec3T<T>& r1 = r[j];
    const Vec3T<T> e = r1 - r0;
    const T a2 = dot(e, e);
    if (a2 == 0) continue;  // a clip vertex that coincides with an emitter vertex
    const Vec3T<T> c = cross(r0, e);
    const T cn = norm(c);
    const T dt = dot(r0, r1);
    const T gamma = atan2(cn, dt);
    const T q0 = q[i], q1 = q[j];
    // x on the closed edge segment: derivatives diverge there.
    if (dt <= 0 && cn * cn <= T(kTouchDistance * kTouchDistance) * a2 * a2) {
      out.singular = true;
      continue;
    }
    // gamma / |c|, also in the collinear limit (x on the edge's line, beyond its ends).
    const T inv_cn = cn > 0 ? 1 / cn : T(0);
    const T ratio = cn > 0 ? gamma * inv_cn : 1 / dt;
    const T mixt = dot(n, c);
    const T term = cn > 0 ? ratio * mixt : T(0);
    sum += term;
    err += fabs(term) * T(m + 2) + ratio * sqrt(q0 * a2);
    if (!grad) continue;

    const T inv_a = 1 / sqrt(a2);
    const T a = a2 * inv_a;
    const Vec3T<T> eh = e * inv_a;
    const T s0 = dot(r0, eh);
    const T h = cn * inv_a;
    const Vec3T<T> p = r0 - eh * s0;  // foot of the perpendicular from x, relative to x
    const T mu = mixt * inv_a;        // n . (p x eh)
    const T a1 = ratio * a;           // int 1/q ds = gamma / h
    const T inv_h2 = a2 * inv_cn * inv_cn;
    const EdgeMoments<T> mo =
        edge_moments(s0, s0 + a, h, q0, q1, inv_q[i], inv_q[j], inv_h2, a1, gamma, hess);
    const Vec3T<T> nxe = cross(n, eh);
    const Vec3T<T> v = p * mo.A2 + eh * mo.B2;
    gsum += nxe * a1 + v * (2 * mu);
    const T v_bound = h * mo.A2 + fabs(mo.B2);  // |v|, as |p| = h
    gerr += a1 + 2 * fabs(mu) * v_bound;
    if (hess) {
      herr += 2 * v_bound + fabs(mu * mo.A2) +
              2 * fabs(mu) * (2 * h * h * mo.A3 + 4 * h * fabs(mo.B3) + 2 * mo.C3);
      // Q(nxe, v) - mu A2 Id + 2 mu (Q(p,p) A3 + 2 Q(p,eh) B3 + Q(eh,eh) C3), entry by entry.
      // The last three terms are p u^T + eh w^T with u = 4 mu (A3 p + B3 eh) and
      // w = 4 mu (B3 p + C3 eh), symmetric as a whole.
      const Vec3T<T> u = (p * mo.A3 + eh * mo.B3) * (4 * mu);
      const Vec3T<T> w = (p * mo.B3 + eh * mo.C3) * (4 * mu);
      const T k_id = -mu * mo.A2;
      const T N[3] = {nxe.x, nxe.y, nxe.z}, V[3] = {v.x, v.y, v.z};
      const T P[3] = {p.x, p.y, p.z}, E[3] = {eh.x, eh.y, eh.z};
      const T U[3] = {u.x, u.y, u.z}, W[3] = {w.x, w.y, w.z};
      int idx = 0;
      for (int ra = 0; ra < 3; ++ra) {
        for (int cb = ra; cb < 3; ++cb) {
          hsum[idx++] += N[ra] * V[cb] + V[ra] * N[cb] + P[ra] * U[cb] + E[ra] * W[cb] +
                         (ra == cb ? k_id : T(0));
        }
      }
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
    int idx = 0;
    for (int ra = 0; ra < 3; ++ra) {
      for (int cb = ra; cb < 3; ++cb) {
        out.hessian(ra, cb) = out.hessian(cb, ra) = hsum[idx++] * (-1 / kPi);
      }
    }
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

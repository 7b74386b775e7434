#include "luxbound/tangent_frame.h"

#include <cmath>

namespace luxbound {

TangentFrame TangentFrame::from_normal(const Vec3& n) {
  // Start from the world axis least aligned with n, for a well-conditioned u.
  const Vec3 a = std::fabs(n.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  Vec3 u = cross(a, n);
  u = u / norm(u);
  return {u, cross(n, u), n};
}

RestrictedFormFactor restrict_to_plane(const PointFormFactor& f, const TangentFrame& t) {
  RestrictedFormFactor r;
  r.F = f.F;
  r.abs_error = f.abs_error;
  r.grad_abs_error = f.grad_abs_error;
  r.hessian_abs_error = f.hessian_abs_error;
  r.singular = f.singular;
  r.grad = {dot(t.u, f.grad), dot(t.v, f.grad)};
  r.huu = dot(t.u, f.hessian * t.u);
  r.huv = dot(t.u, f.hessian * t.v);
  r.hvv = dot(t.v, f.hessian * t.v);
  return r;
}

}  // namespace luxbound

// An orthonormal frame of a receiver plane, and form-factor derivatives restricted to it.
#pragma once

#include <cmath>

#include "luxbound/form_factor.h"
#include "luxbound/vec3.h"

namespace luxbound {

struct TangentFrame {
  Vec3 u, v, n;  // u x v = n
  static TangentFrame from_normal(const Vec3& unit_normal);
  Vec2 to_plane(const Vec3& p, const Vec3& origin) const {
    const Vec3 d = p - origin;
    return {dot(d, u), dot(d, v)};
  }
  Vec3 from_plane(const Vec2& q, const Vec3& origin) const { return origin + u * q.x + v * q.y; }
};

// F, gradient and 2x2 Hessian restricted to the receiver plane (MATH.md section 1, end).
struct RestrictedFormFactor {
  double F = 0;
  Vec2 grad;
  double huu = 0, huv = 0, hvv = 0;
  double abs_error = 0, grad_abs_error = 0, hessian_abs_error = 0;
  bool singular = false;
  // F is locally concave on the plane: the restricted Hessian is negative definite, and stays
  // so under any perturbation of its entries within their rounding error.
  bool negative_definite() const {
    const double e = 2 * hessian_abs_error;
    return huu < -e && hvv < -e &&
           (huu + e) * (hvv + e) - (std::fabs(huv) + e) * (std::fabs(huv) + e) > 0;
  }
};

RestrictedFormFactor restrict_to_plane(const PointFormFactor& f, const TangentFrame& frame);

}  // namespace luxbound

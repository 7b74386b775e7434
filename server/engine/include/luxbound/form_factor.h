// Exact point-to-polygon form factor with its gradient and Hessian (MATH.md section 1).
#pragma once

#include <span>

#include "luxbound/polygon.h"
#include "luxbound/vec3.h"

namespace luxbound {

enum class Derivatives { kNone, kGradient, kHessian };

template <class T>
struct PointFormFactorT {
  T F = 0;                  // differential-area-to-polygon form factor, in [0, 1]
  Vec3T<T> grad;            // dF/dx, 1/m (receiver normal held fixed)
  Mat3T<T> hessian;         // d2F/dx2, 1/m^2
  T abs_error = 0;          // estimated bound on the rounding error of F (model in the .cpp)
  T grad_abs_error = 0;     // ... of each gradient component
  T hessian_abs_error = 0;  // ... of each Hessian entry
  bool singular = false;    // x touches the emitter: derivatives do not exist (they are zeroed)
  bool horizon_clipped = false;  // part of the emitter was behind the receiver's plane
};
using PointFormFactor = PointFormFactorT<double>;

// Form factor from the differential area at `x` with unit normal `n` to the convex polygon
// `emitter` (vertices counter-clockwise seen from its emitting side, unit normal
// `emitter_normal`, as make_convex_polygon returns them). The emitter is one-sided (F = 0 at
// and behind its plane) and is clipped to the open half-space in front of the receiver.
// Never returns NaN or Inf: non-finite derivatives are reported as `singular`.
template <class T>
PointFormFactorT<T> point_form_factor(const Vec3T<T>& x, const Vec3T<T>& n,
                                      std::span<const Vec3T<T>> emitter,
                                      const Vec3T<T>& emitter_normal, Derivatives what);

inline PointFormFactor point_form_factor(const Vec3& x, const Vec3& n, const ConvexPolygon& emitter,
                                         Derivatives what) {
  return point_form_factor<double>(x, n, emitter.vertices, emitter.normal, what);
}

extern template PointFormFactorT<double> point_form_factor<double>(const Vec3T<double>&,
                                                                   const Vec3T<double>&,
                                                                   std::span<const Vec3T<double>>,
                                                                   const Vec3T<double>&,
                                                                   Derivatives);
extern template PointFormFactorT<long double> point_form_factor<long double>(
    const Vec3T<long double>&, const Vec3T<long double>&, std::span<const Vec3T<long double>>,
    const Vec3T<long double>&, Derivatives);

}  // namespace luxbound

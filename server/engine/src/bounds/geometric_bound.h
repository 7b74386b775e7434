// The enclosing-emitter upper bound (paper 4.2.5.2, MATH.md 2d), made conjecture-free by
// Anderson's theorem, and extended to emitters that reach down to the receiver's plane.
#pragma once

#include <optional>
#include <span>

#include "luxbound/tangent_frame.h"
#include "src/bounds/kernel_bound.h"

namespace luxbound {

// Form factor of a rectangle with half-sides (a, b) at height h, seen from the foot of its
// centre (the standard closed form; exact up to rounding).
double centred_rectangle_form_factor(double a, double b, double h);

// Upper bound of F over the receiver (lying in the plane of `frame` through receiver[0]) for
// an emitter already clipped to the receiver's front (every vertex at height >= 0).
// Emitter points at height >= delta are projected from each receiver vertex onto a plane at
// height h and enclosed in their minimum-area rectangle K; F <= F_K(centre foot) because the
// projection seen from any receiver point lies in the hull, and a parallel centrally
// symmetric emitter is seen best from its centre's foot (Anderson 1955). An emitter part
// below delta (touching the plane) is bounded by the kernel bound. nullopt where the emitter
// meets the receiver (no finite bound of this kind).
std::optional<double> geometric_upper_bound(const PolygonRef& receiver, const TangentFrame& frame,
                                            const PolygonRef& emitter);

}  // namespace luxbound

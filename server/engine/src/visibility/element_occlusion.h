// Occlusion of a convex source seen from a convex receiver element (MATH.md 3.2): each
// candidate occluder projected from every receiver vertex onto the source plane.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "luxbound/polygon.h"

namespace luxbound {

enum class ElementShadow {
  kNone,     // the penumbra misses the source: the occluder hides nothing from any point
  kPartial,  // it may hide part of the source from some receiver points
  kFull,     // the umbra covers the source: hidden from every receiver point
  kUnknown,  // the occluder is not strictly between the receiver and the source's plane
};

// Penumbra(T) = S ∩ conv(∪_j P_j(T)) contains every source point hidden from some receiver
// point (a central projection maps the convex receiver onto the hull of its vertices'
// images); Umbra(T) = S ∩ (∩_j P_j(T)) is hidden from all of them (T's shadow cast from a
// fixed source point is convex).
ElementShadow element_shadow(const ConvexPolygon& receiver, const ConvexPolygon& source,
                             const ConvexPolygon& occluder);

}  // namespace luxbound

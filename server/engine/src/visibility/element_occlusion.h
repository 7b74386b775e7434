// Occlusion of a convex source seen from a convex receiver element (MATH.md 3.2): each
// candidate occluder projected from every receiver vertex onto the source plane.
#pragma once

#include <optional>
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
// For kPartial, `penumbra` (when not null) receives Penumbra(T) and `umbra` (when not null)
// Umbra(T) shrunk by a rounding margin, or nothing when it is empty or not reliably known;
// both in the source's plane.
ElementShadow element_shadow(const ConvexPolygon& receiver, const ConvexPolygon& source,
                             const ConvexPolygon& occluder, std::vector<Vec3>* penumbra = nullptr,
                             std::vector<Vec3>* umbra = nullptr);

// The minimal emitter (MATH.md 3.4): a convex part of the source outside every penumbra, so
// visible from every receiver point. Each penumbra is cut off by the half-plane through one
// of its edges that keeps the most area. nullopt when nothing is left.
std::optional<ConvexPolygon> minimal_emitter(const ConvexPolygon& source,
                                             const std::vector<std::vector<Vec3>>& penumbras);

// The maximal emitter (MATH.md 3.3): a convex part of the source containing every source point
// that some receiver point may see, i.e. everything outside the umbras. It is the
// intersection over the umbras U of hull(S \ U), each hull spanned by the source's vertices
// outside U and the points where U meets the source's boundary. nullopt when it is no
// smaller than the source or degenerate (then the source itself is the maximal emitter).
std::optional<ConvexPolygon> maximal_emitter(const ConvexPolygon& source,
                                             const std::vector<std::vector<Vec3>>& umbras);

}  // namespace luxbound

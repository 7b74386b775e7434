// Occlusion of a convex source seen from one point (MATH.md 3, for point receivers): each
// candidate occluder's central projection onto the source plane is exact, so a source piece
// is found wholly hidden, untouched, or partly hidden by a computable amount.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "luxbound/polygon.h"

namespace luxbound {

struct PointVisibility {
  double f_min = 0, f_max = 0;  // bounds on the visible part's form factor
  std::vector<int> blocking;    // candidates that may still hide part of the source
};

// `f` and `f_err`: the unoccluded form factor from (p, n) to `source` and its rounding
// bound. Candidates are (id, polygon). With hidden parts H_T = source ∩ projection of T:
// the union hides at least max F(H_T) and at most sum F(H_T), so
// F - sum F(H_T) <= F_visible <= F - max F(H_T); exact with one occluder.
PointVisibility point_visibility(const Vec3& p, const Vec3& n, const ConvexPolygon& source,
                                 double f, double f_err,
                                 std::span<const std::pair<int, const ConvexPolygon*>> candidates);

}  // namespace luxbound

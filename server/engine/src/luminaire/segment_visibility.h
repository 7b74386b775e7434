// Whether a convex polygon blocks the open segment from a receiving point to a point light,
// decided only where rounding cannot change the answer (MATH.md 3: never guess).
#pragma once

#include "luxbound/polygon.h"
#include "luxbound/vec3.h"

namespace luxbound {

enum class SegmentBlock {
  kClear,    // the polygon misses the segment by more than rounding
  kBlocked,  // the segment crosses the polygon's interior by more than rounding
  kUnknown,  // within rounding of its edge or plane: either could be true
};

// The segment is open at both ends: a polygon whose plane holds `x` exactly (a receiving
// point on a floor) or `light` exactly does not block it.
SegmentBlock segment_block(const Vec3& x, const Vec3& light, const ConvexPolygon& p);

}  // namespace luxbound

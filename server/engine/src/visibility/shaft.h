// Conservative shaft culling (MATH.md 3.1): which occluding polygons may meet the convex hull
// of a receiver and a source. A false positive costs tightness; a false negative would break
// the guarantee, so only a proven separating plane excludes an occluder.
#pragma once

#include <span>
#include <vector>

#include "luxbound/polygon.h"

namespace luxbound {

// True when some plane separates `occluder` from conv(a ∪ b) (touching counts as separate:
// an occluder meeting the hull only on its boundary blocks a set of directions of measure
// zero). Axes tried: the three polygon normals, the hull's side-plane normals (an edge of one
// polygon with a vertex of the other), and edge-edge cross products.
bool separated_from_shaft(std::span<const Vec3> a, std::span<const Vec3> b,
                          std::span<const Vec3> occluder, const Vec3& occluder_normal);

}  // namespace luxbound

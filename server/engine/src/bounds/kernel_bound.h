// Conjecture-free bounds of F from the kernel cos(theta_x) cos(theta_y) / (pi r^2) alone
// (MATH.md section 2g): its extreme cosines and distances over the pair of polygons.
#pragma once

#include <span>

#include "luxbound/vec3.h"

namespace luxbound {

struct PolygonRef {
  std::span<const Vec3> vertices;
  Vec3 normal;  // unit
  double area = 0;
};

// F(x) >= A_S a_min b_min / (pi r_max^4) for every x of the receiver; 0 when a cosine can
// vanish. a = n_R.(y - x) and b = n_S.(x - y) are bilinear, so their extremes are at vertex
// pairs; the distance is convex, so its maximum is too. Applied to each of 16 pieces of every
// emitter triangle and summed (still conjecture-free, much tighter than one piece).
double kernel_lower_bound(const PolygonRef& receiver, const PolygonRef& emitter);

// F(x) <= A_S min(1, a_max/r_min) min(1, b_max/r_min) / (pi r_min^2), with r_min the distance
// between the polygons; +infinity when they meet. Also summed over 16 pieces of every emitter
// triangle (distances from bounding spheres); the smaller of the two is returned.
double kernel_upper_bound(const PolygonRef& receiver, const PolygonRef& emitter);

}  // namespace luxbound

// The 2-D linear program behind the concavity and linear bounds: the maximum over a convex
// polygon of the lower envelope (pointwise minimum) of a few affine functions.
#pragma once

#include <span>

#include "luxbound/vec3.h"

namespace luxbound {

struct Affine2 {
  double c = 0;  // value at the origin
  Vec2 w;        // gradient
  double at(const Vec2& p) const { return c + dot(w, p); }
};

struct LpMaximum {
  double value = 0;
  Vec2 at;
};

// The envelope is concave and piecewise affine, so its maximum over the polygon is at a
// vertex of the arrangement: a polygon vertex, a crossing of two functions on a polygon edge,
// or a point inside where three functions meet. All candidates are enumerated (n <= 4).
LpMaximum max_of_min(std::span<const Vec2> polygon, std::span<const Affine2> fs);

}  // namespace luxbound

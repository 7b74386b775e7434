// Plane geometry on convex polygons: half-plane clipping, hulls, enclosing rectangles.
#pragma once

#include <span>
#include <vector>

#include "luxbound/vec3.h"

namespace luxbound {

using Polygon2 = std::vector<Vec2>;

// Keeps {p : dot(w, p) >= c} of the convex polygon `poly` (counter-clockwise).
Polygon2 clip_half_plane(const Polygon2& poly, const Vec2& w, double c);

// Signed area, positive for counter-clockwise.
double signed_area(std::span<const Vec2> poly);

// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
Polygon2 convex_hull(std::vector<Vec2> points);

// A centrally symmetric rectangle: centre + s u * half_u + t v * half_v for s, t in [-1, 1],
// with v the left perpendicular of the unit vector u.
struct Rectangle2 {
  Vec2 centre;
  Vec2 u;
  double half_u = 0, half_v = 0;
};

// The minimum-area rectangle enclosing a convex hull: one of its sides is collinear with a
// hull edge (Freeman & Shapira), so every edge direction is tried.
Rectangle2 min_area_rectangle(std::span<const Vec2> hull);

}  // namespace luxbound

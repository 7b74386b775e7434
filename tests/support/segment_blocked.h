// Brute-force visibility for tests: does the open segment x-y cross a convex polygon?
#pragma once

#include "luxbound/polygon.h"

namespace luxbound::testing {

inline bool segment_blocked(const Vec3& x, const Vec3& y, const ConvexPolygon& occ) {
  const double hx = dot(occ.normal, x - occ.vertices[0]), hy = dot(occ.normal, y - occ.vertices[0]);
  if ((hx > 0) == (hy > 0) || hx == hy) return false;
  const double t = hx / (hx - hy);
  if (t <= 1e-12 || t >= 1 - 1e-12) return false;
  const Vec3 p = x + (y - x) * t;
  const size_t m = occ.vertices.size();
  for (size_t i = 0; i < m; ++i) {
    const Vec3 e = occ.vertices[(i + 1) % m] - occ.vertices[i];
    if (dot(occ.normal, cross(e, p - occ.vertices[i])) < 0) return false;
  }
  return true;
}

}  // namespace luxbound::testing

#include "src/luminaire/segment_visibility.h"

#include <algorithm>
#include <cmath>

namespace luxbound {

SegmentBlock segment_block(const Vec3& x, const Vec3& light, const ConvexPolygon& p) {
  const Vec3& o = p.vertices[0];
  // Rounding of the differences and dot products below, with room to spare.
  const double scale = max_abs(x) + max_abs(light) + max_abs(o) + p.diameter;
  const double eps = 1e-12 * scale;
  const double dx = dot(p.normal, x - o), dl = dot(p.normal, light - o);
  if ((dx > eps && dl > eps) || (dx < -eps && dl < -eps)) return SegmentBlock::kClear;
  if (dx == 0 || dl == 0) {
    // An end exactly in the plane: the open segment meets the plane nowhere else unless the
    // other end is in it too (then it is parallel to the polygon, measure zero).
    return SegmentBlock::kClear;
  }
  if (std::fabs(dx) <= eps || std::fabs(dl) <= eps) {
    // An end within rounding of the plane: blocked or not depends on which side it is.
    // Only a point of the plane clearly outside the polygon is clear.
    const Vec3& end = std::fabs(dx) <= eps ? x : light;
    for (size_t i = 0; i < p.vertices.size(); ++i) {
      const Vec3& a = p.vertices[i];
      const Vec3& b = p.vertices[(i + 1) % p.vertices.size()];
      if (dot(cross(b - a, end - a), p.normal) < -eps * norm(b - a) * 4)
        return SegmentBlock::kClear;
    }
    return SegmentBlock::kUnknown;
  }
  const double t = dx / (dx - dl);
  const Vec3 q = x + (light - x) * t;
  // How far rounding may have moved q: t is ill-conditioned for grazing segments.
  const double q_error = 4 * eps + 1e-14 * scale * norm(light - x) / std::fabs(dx - dl);
  bool inside = true;
  for (size_t i = 0; i < p.vertices.size(); ++i) {
    const Vec3& a = p.vertices[i];
    const Vec3& b = p.vertices[(i + 1) % p.vertices.size()];
    const double side = dot(cross(b - a, q - a), p.normal);
    const double tol = q_error * norm(b - a);
    if (side < -tol) return SegmentBlock::kClear;
    if (side <= tol) inside = false;
  }
  return inside ? SegmentBlock::kBlocked : SegmentBlock::kUnknown;
}

}  // namespace luxbound

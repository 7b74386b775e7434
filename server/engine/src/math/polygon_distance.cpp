#include "src/math/polygon_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace luxbound {
namespace {

bool projects_inside(const Vec3& p, std::span<const Vec3> poly, const Vec3& n) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec3 e = poly[(i + 1) % poly.size()] - poly[i];
    if (dot(n, cross(e, p - poly[i])) < 0) return false;
  }
  return true;
}

// True when segment pq meets the (closed) convex polygon.
bool segment_pierces(const Vec3& p, const Vec3& q, std::span<const Vec3> poly, const Vec3& n) {
  const double hp = dot(n, p - poly[0]), hq = dot(n, q - poly[0]);
  if ((hp > 0 && hq > 0) || (hp < 0 && hq < 0)) return false;
  if (hp == hq) return false;  // in the plane: the edge distances handle it
  const Vec3 x = p + (q - p) * (hp / (hp - hq));
  return projects_inside(x, poly, n);
}

}  // namespace

double distance_point_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + ab * t));
}

double distance_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  // Ericson, Real-Time Collision Detection, 5.1.9, followed by a check of the endpoint
  // distances, which covers the parallel and degenerate cases.
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double best = std::min({distance_point_segment(p0, q0, q1), distance_point_segment(p1, q0, q1),
                          distance_point_segment(q0, p0, p1), distance_point_segment(q1, p0, p1)});
  if (a <= 0 || e <= 0) return best;
  const double c = dot(d1, r), b = dot(d1, d2);
  const double denom = a * e - b * b;
  if (denom > 0) {
    const double s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
    const double t = std::clamp((b * s + f) / e, 0.0, 1.0);
    const double s2 = std::clamp((b * t - c) / a, 0.0, 1.0);
    best = std::min(best, norm((p0 + d1 * s2) - (q0 + d2 * t)));
  }
  return best;
}

double distance_point_polygon(const Vec3& p, std::span<const Vec3> poly, const Vec3& n) {
  if (projects_inside(p, poly, n)) return std::fabs(dot(n, p - poly[0]));
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    best = std::min(best, distance_point_segment(p, poly[i], poly[(i + 1) % poly.size()]));
  }
  return best;
}

double distance_polygon_polygon(std::span<const Vec3> a, const Vec3& na, std::span<const Vec3> b,
                                const Vec3& nb) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < a.size(); ++i) {
    const Vec3 &p = a[i], &q = a[(i + 1) % a.size()];
    if (segment_pierces(p, q, b, nb)) return 0;
    best = std::min(best, distance_point_polygon(p, b, nb));
    for (size_t j = 0; j < b.size(); ++j) {
      best = std::min(best, distance_segment_segment(p, q, b[j], b[(j + 1) % b.size()]));
    }
  }
  for (size_t j = 0; j < b.size(); ++j) {
    if (segment_pierces(b[j], b[(j + 1) % b.size()], a, na)) return 0;
    best = std::min(best, distance_point_polygon(b[j], a, na));
  }
  return best;
}

}  // namespace luxbound

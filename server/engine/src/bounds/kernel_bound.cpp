#include "src/bounds/kernel_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "src/math/polygon_distance.h"

namespace luxbound {
namespace {

constexpr double kRoundingMargin = 1e-12;
constexpr double kHeightRounding = 1e-10;

struct Extremes {
  double a_min, a_max, b_min, b_max, r_max;
};

Extremes extremes(const PolygonRef& r, const PolygonRef& s) {
  Extremes e{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0};
  for (const Vec3& x : r.vertices) {
    for (const Vec3& y : s.vertices) {
      const double a = dot(r.normal, y - x), b = dot(s.normal, x - y);
      e.a_min = std::min(e.a_min, a);
      e.a_max = std::max(e.a_max, a);
      e.b_min = std::min(e.b_min, b);
      e.b_max = std::max(e.b_max, b);
      e.r_max = std::max(e.r_max, norm(y - x));
    }
  }
  return e;
}

}  // namespace

double kernel_lower_bound(const PolygonRef& r, const PolygonRef& s) {
  const Extremes e = extremes(r, s);
  // The heights a and b err by rounding in the normals and differences: a shared edge must
  // not yield a positive bound from a height of 1e-17.
  const double a = e.a_min - kHeightRounding * e.r_max, b = e.b_min - kHeightRounding * e.r_max;
  if (!(a > 0 && b > 0)) return 0;
  const double r2 = e.r_max * e.r_max;
  return s.area * a * b / (std::numbers::pi * r2 * r2) * (1 - kRoundingMargin);
}

double kernel_upper_bound(const PolygonRef& r, const PolygonRef& s) {
  const Extremes e = extremes(r, s);
  if (!(e.a_max > 0 && e.b_max > 0)) return 0;
  double scale = 0;
  for (const Vec3& v : r.vertices) scale = std::max(scale, max_abs(v));
  for (const Vec3& v : s.vertices) scale = std::max(scale, max_abs(v));
  const double dist = distance_polygon_polygon(r.vertices, r.normal, s.vertices, s.normal) -
                      kRoundingMargin * scale;
  if (!(dist > 0)) return std::numeric_limits<double>::infinity();
  const double cos_x = std::min(1.0, e.a_max / dist), cos_y = std::min(1.0, e.b_max / dist);
  return s.area * cos_x * cos_y / (std::numbers::pi * dist * dist) * (1 + kRoundingMargin);
}

}  // namespace luxbound

#include "src/bounds/kernel_bound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "src/math/polygon_distance.h"

namespace luxbound {
namespace {

constexpr double kRoundingMargin = 1e-12;
constexpr double kHeightRounding = 1e-10;
// Emitter triangles are split into 4^levels pieces for the piecewise bounds.
constexpr int kPieceLevels = 2;

struct Extremes {
  double a_min, a_max, b_min, b_max, r_max;
};

// r_max costs a square root per vertex pair: only the lower bound asks for it.
Extremes extremes(const PolygonRef& r, const PolygonRef& s, bool with_r_max) {
  Extremes e{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0};
  for (const Vec3& x : r.vertices) {
    for (const Vec3& y : s.vertices) {
      const double a = dot(r.normal, y - x), b = dot(s.normal, x - y);
      e.a_min = std::min(e.a_min, a);
      e.a_max = std::max(e.a_max, a);
      e.b_min = std::min(e.b_min, b);
      e.b_max = std::max(e.b_max, b);
      if (with_r_max) e.r_max = std::max(e.r_max, dot(y - x, y - x));
    }
  }
  e.r_max = std::sqrt(e.r_max);
  return e;
}

}  // namespace

namespace {

// The single-piece bound of one emitter triangle.
double triangle_lower_bound(const PolygonRef& r, const Vec3& normal, const Vec3& a, const Vec3& b,
                            const Vec3& c) {
  const std::array<Vec3, 3> tri{a, b, c};
  const PolygonRef piece{tri, normal, 0.5 * norm(cross(b - a, c - a))};
  const Extremes e = extremes(r, piece, true);
  // The heights a and b err by rounding in the normals and differences: a shared edge must
  // not yield a positive bound from a height of 1e-17.
  const double ha = e.a_min - kHeightRounding * e.r_max, hb = e.b_min - kHeightRounding * e.r_max;
  if (!(ha > 0 && hb > 0)) return 0;
  const double r2 = e.r_max * e.r_max;
  return piece.area * ha * hb / (std::numbers::pi * r2 * r2);
}

// Sums the bound over the 4^levels midpoint subdivisions of a triangle: each piece has its
// own extreme cosines and distances, so the sum approaches the true minimum as pieces shrink.
double subdivided_lower_bound(const PolygonRef& r, const Vec3& normal, const Vec3& a, const Vec3& b,
                              const Vec3& c, int levels) {
  if (levels == 0) return triangle_lower_bound(r, normal, a, b, c);
  const Vec3 ab = (a + b) * 0.5, bc = (b + c) * 0.5, ca = (c + a) * 0.5;
  return subdivided_lower_bound(r, normal, a, ab, ca, levels - 1) +
         subdivided_lower_bound(r, normal, ab, b, bc, levels - 1) +
         subdivided_lower_bound(r, normal, ca, bc, c, levels - 1) +
         subdivided_lower_bound(r, normal, ab, bc, ca, levels - 1);
}

struct Sphere {
  Vec3 centre;
  double radius = 0;
};

Sphere bounding_sphere(std::span<const Vec3> v) {
  Sphere b;
  for (const Vec3& p : v) b.centre += p / static_cast<double>(v.size());
  for (const Vec3& p : v) b.radius = std::max(b.radius, norm(p - b.centre));
  return b;
}

// Upper bound of one emitter triangle's F anywhere on the receiver, with the distance bounded
// below by bounding spheres (cheap, and tight once the piece is small); +inf if they overlap.
double triangle_upper_bound(const PolygonRef& r, const Sphere& rs, const Vec3& normal,
                            const Vec3& a, const Vec3& b, const Vec3& c) {
  const std::array<Vec3, 3> tri{a, b, c};
  const PolygonRef piece{tri, normal, 0.5 * norm(cross(b - a, c - a))};
  const Extremes e = extremes(r, piece, false);
  if (!(e.a_max > 0 && e.b_max > 0)) return 0;
  const Sphere ps = bounding_sphere(tri);
  const double dist = (norm(ps.centre - rs.centre) - rs.radius - ps.radius) * (1 - kRoundingMargin);
  if (!(dist > 0)) return std::numeric_limits<double>::infinity();
  const double cos_x = std::min(1.0, e.a_max / dist), cos_y = std::min(1.0, e.b_max / dist);
  return piece.area * cos_x * cos_y / (std::numbers::pi * dist * dist);
}

double subdivided_upper_bound(const PolygonRef& r, const Sphere& rs, const Vec3& normal,
                              const Vec3& a, const Vec3& b, const Vec3& c, int levels) {
  if (levels == 0) return triangle_upper_bound(r, rs, normal, a, b, c);
  const Vec3 ab = (a + b) * 0.5, bc = (b + c) * 0.5, ca = (c + a) * 0.5;
  return subdivided_upper_bound(r, rs, normal, a, ab, ca, levels - 1) +
         subdivided_upper_bound(r, rs, normal, ab, b, bc, levels - 1) +
         subdivided_upper_bound(r, rs, normal, ca, bc, c, levels - 1) +
         subdivided_upper_bound(r, rs, normal, ab, bc, ca, levels - 1);
}

}  // namespace

double kernel_lower_bound(const PolygonRef& r, const PolygonRef& s) {
  double sum = 0;
  for (size_t i = 1; i + 1 < s.vertices.size(); ++i) {
    sum += subdivided_lower_bound(r, s.normal, s.vertices[0], s.vertices[i], s.vertices[i + 1],
                                  kPieceLevels);
  }
  return sum * (1 - kRoundingMargin);
}

double kernel_upper_bound(const PolygonRef& r, const PolygonRef& s) {
  const Extremes e = extremes(r, s, false);
  if (!(e.a_max > 0 && e.b_max > 0)) return 0;
  double scale = 0;
  for (const Vec3& v : r.vertices) scale = std::max(scale, max_abs(v));
  for (const Vec3& v : s.vertices) scale = std::max(scale, max_abs(v));
  const double dist = distance_polygon_polygon(r.vertices, r.normal, s.vertices, s.normal) -
                      kRoundingMargin * scale;
  if (!(dist > 0)) return std::numeric_limits<double>::infinity();
  const double cos_x = std::min(1.0, e.a_max / dist), cos_y = std::min(1.0, e.b_max / dist);
  const double whole = s.area * cos_x * cos_y / (std::numbers::pi * dist * dist);
  // The same bound summed over pieces of the emitter, each with its own cosines and distance.
  const Sphere rs = bounding_sphere(r.vertices);
  double pieces = 0;
  for (size_t i = 1; i + 1 < s.vertices.size(); ++i) {
    pieces += subdivided_upper_bound(r, rs, s.normal, s.vertices[0], s.vertices[i],
                                     s.vertices[i + 1], kPieceLevels);
  }
  return std::min(whole, pieces) * (1 + kRoundingMargin);
}

}  // namespace luxbound

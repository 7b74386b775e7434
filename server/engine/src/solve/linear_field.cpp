#include "src/solve/linear_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "luxbound/tangent_frame.h"

namespace luxbound {
namespace {

// The least-squares plane through (p_i, f_i) in the plane with unit normal n: the slope only.
Vec3 least_squares_slope(const Vec3& n, std::span<const Vec3> p, std::span<const double> f) {
  const TangentFrame frame = TangentFrame::from_normal(n);
  const size_t k = p.size();
  Vec2 mean_p;
  double mean_f = 0;
  for (size_t i = 0; i < k; ++i) {
    const Vec2 q = frame.to_plane(p[i], p[0]);
    mean_p = mean_p + q * (1.0 / k);
    mean_f += f[i] / k;
  }
  double sxx = 0, sxy = 0, syy = 0, sxf = 0, syf = 0;
  for (size_t i = 0; i < k; ++i) {
    const Vec2 d = frame.to_plane(p[i], p[0]) - mean_p;
    sxx += d.x * d.x;
    sxy += d.x * d.y;
    syy += d.y * d.y;
    sxf += d.x * (f[i] - mean_f);
    syf += d.y * (f[i] - mean_f);
  }
  const double det = sxx * syy - sxy * sxy;
  if (!(det > 0) || !std::isfinite(det)) return {};
  const double gx = (syy * sxf - sxy * syf) / det, gy = (sxx * syf - sxy * sxf) / det;
  return frame.u * gx + frame.v * gy;
}

}  // namespace

double LinearField::min_over(const ConvexPolygon& p) const {
  double m = std::numeric_limits<double>::infinity();
  for (const Vec3& v : p.vertices) m = std::min(m, at(v));
  return m;
}

double LinearField::max_over(const ConvexPolygon& p) const {
  double m = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : p.vertices) m = std::max(m, at(v));
  return m;
}

Vec3 area_centroid(const ConvexPolygon& p) {
  const auto& v = p.vertices;
  Vec3 sum;
  double area = 0;
  for (size_t i = 1; i + 1 < v.size(); ++i) {
    const double a = 0.5 * norm(cross(v[i] - v[0], v[i + 1] - v[0]));
    sum += (v[0] + v[i] + v[i + 1]) * (a / 3);
    area += a;
  }
  return area > 0 ? sum / area : v[0];
}

LinearField fit_to_vertices(const ConvexPolygon& p, const Vec3& centroid,
                            std::span<const double> values) {
  LinearField l;
  l.c = centroid;
  l.g = least_squares_slope(p.normal, p.vertices, values);
  // The plane through the vertex means, evaluated at the centroid.
  Vec3 mean_v;
  double mean_f = 0;
  for (size_t i = 0; i < p.vertices.size(); ++i) {
    mean_v += p.vertices[i] / static_cast<double>(p.vertices.size());
    mean_f += values[i] / static_cast<double>(p.vertices.size());
  }
  l.b = mean_f + dot(l.g, centroid - mean_v);
  return l;
}

LinearField fit_to_children(const ConvexPolygon& parent, const Vec3& centroid,
                            std::span<const LinearField> children,
                            std::span<const double> child_areas) {
  LinearField l;
  l.c = centroid;
  std::array<Vec3, 4> at{};
  std::array<double, 4> f{};
  double area = 0, sum = 0;
  for (size_t i = 0; i < children.size(); ++i) {
    at[i] = children[i].c;
    f[i] = children[i].b;
    area += child_areas[i];
    sum += child_areas[i] * children[i].b;
  }
  l.g = least_squares_slope(parent.normal, std::span<const Vec3>(at.data(), children.size()),
                            std::span<const double>(f.data(), children.size()));
  l.b = area > 0 ? sum / area : 0;
  return l;
}

double largest_deviation(const LinearField& child, const ConvexPolygon& child_shape,
                         const LinearField& parent) {
  double m = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : child_shape.vertices) m = std::max(m, child.at(v) - parent.at(v));
  return m;
}

double smallest_deviation(const LinearField& child, const ConvexPolygon& child_shape,
                          const LinearField& parent) {
  double m = std::numeric_limits<double>::infinity();
  for (const Vec3& v : child_shape.vertices) m = std::min(m, child.at(v) - parent.at(v));
  return m;
}

}  // namespace luxbound

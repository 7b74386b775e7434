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
                            std::span<const ConvexPolygon> child_shapes) {
  // In the parent's plane about its centroid c: g solves M g = r with M the parent's second
  // moment (the sum of its children's) and r = sum over children of the integral of
  // l_i(z) (z - c) = beta_i A_i (c_i - c) + M_i g_i, beta_i = l_i(c).
  const TangentFrame frame = TangentFrame::from_normal(parent.normal);
  LinearField l;
  l.c = centroid;
  double area = 0, sum = 0;
  std::array<double, 3> m{};  // the parent's xx, xy, yy
  double rx = 0, ry = 0;
  for (size_t i = 0; i < children.size(); ++i) {
    const LinearField& child = children[i];
    const ConvexPolygon& shape = child_shapes[i];
    const std::array<double, 3> mi = second_moment(shape, frame, centroid);
    const Vec2 gi{dot(child.g, frame.u), dot(child.g, frame.v)};
    const Vec2 offset = frame.to_plane(child.c, centroid);
    const double beta = child.at(centroid) * shape.area;
    rx += beta * offset.x + mi[0] * gi.x + mi[1] * gi.y;
    ry += beta * offset.y + mi[1] * gi.x + mi[2] * gi.y;
    for (int k = 0; k < 3; ++k) m[k] += mi[k];
    area += shape.area;
    sum += shape.area * child.b;
  }
  l.b = area > 0 ? sum / area : 0;
  const double det = m[0] * m[2] - m[1] * m[1];
  if (det > 0 && std::isfinite(det)) {
    l.g = frame.u * ((m[2] * rx - m[1] * ry) / det) + frame.v * ((m[0] * ry - m[1] * rx) / det);
  }
  return l;
}

std::array<double, 3> second_moment(const ConvexPolygon& p, const TangentFrame& frame,
                                    const Vec3& about) {
  // A fan from the first vertex; each triangle's integral of x x^T is
  // A / 12 (p p^T + q q^T + r r^T + s s^T), s = p + q + r (coordinates about `about`).
  std::array<double, 3> m{};
  const auto& v = p.vertices;
  const Vec2 a = frame.to_plane(v[0], about);
  for (size_t i = 1; i + 1 < v.size(); ++i) {
    const Vec2 b = frame.to_plane(v[i], about), c = frame.to_plane(v[i + 1], about);
    const double t = 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    const Vec2 s = a + b + c;
    m[0] += t / 12 * (a.x * a.x + b.x * b.x + c.x * c.x + s.x * s.x);
    m[1] += t / 12 * (a.x * a.y + b.x * b.y + c.x * c.y + s.x * s.y);
    m[2] += t / 12 * (a.y * a.y + b.y * b.y + c.y * c.y + s.y * s.y);
  }
  return m;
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

#include "src/bounds/kernel_derivatives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "src/math/polygon_distance.h"

namespace luxbound {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Outward rounding of the bounds below: their inputs are sums and products of a few terms.
constexpr double kRounding = 1e-12;

}  // namespace

double kernel(const Vec3& y, const Vec3& n_r, const Vec3& z, const Vec3& n_s) {
  const Vec3 d = z - y;
  const double r2 = dot(d, d);
  return dot(n_r, d) * -dot(n_s, d) / (std::numbers::pi * r2 * r2);
}

double kernel_source_derivative(const Vec3& y, const Vec3& n_r, const Vec3& z, const Vec3& n_s,
                                const Vec3& t) {
  const Vec3 d = z - y;
  const double r2 = dot(d, d), b = -dot(n_s, d);
  return b / std::numbers::pi *
         (dot(n_r, t) / (r2 * r2) - 4 * dot(n_r, d) * dot(d, t) / (r2 * r2 * r2));
}

double kernel_receiver_second_derivative(const Vec3& y, const Vec3& n_r, const Vec3& z,
                                         const Vec3& n_s, const Vec3& u, const Vec3& w) {
  const Vec3 d = z - y;
  const double r2 = dot(d, d), r6 = r2 * r2 * r2, a = dot(n_r, d), b = -dot(n_s, d);
  return a / std::numbers::pi *
         (4 * dot(n_s, u) * dot(d, w) / r6 + 4 * dot(n_s, w) * dot(d, u) / r6 -
          4 * b * dot(u, w) / r6 + 24 * b * dot(d, u) * dot(d, w) / (r6 * r2));
}

PairExtent pair_extent(const ConvexPolygon& receiver, const ConvexPolygon& source) {
  PairExtent e;
  e.a_min = e.b_min = kInf;
  e.a_max = e.b_max = -kInf;
  for (const Vec3& y : receiver.vertices) {
    for (const Vec3& z : source.vertices) {
      const Vec3 d = z - y;
      const double a = dot(receiver.normal, d), b = -dot(source.normal, d);
      e.a_min = std::min(e.a_min, a);
      e.a_max = std::max(e.a_max, a);
      e.b_min = std::min(e.b_min, b);
      e.b_max = std::max(e.b_max, b);
      e.r_max = std::max(e.r_max, norm(d));
    }
  }
  e.r_min =
      distance_polygon_polygon(receiver.vertices, receiver.normal, source.vertices, source.normal);
  return e;
}

PairExtent pair_extent(const Vec3& x, const Vec3& n, const ConvexPolygon& source) {
  PairExtent e;
  e.a_min = kInf;
  e.a_max = -kInf;
  for (const Vec3& z : source.vertices) {
    e.a_min = std::min(e.a_min, dot(n, z - x));
    e.a_max = std::max(e.a_max, dot(n, z - x));
    e.r_max = std::max(e.r_max, norm(z - x));
  }
  e.b_min = e.b_max = dot(source.normal, x - source.vertices[0]);
  e.r_min = distance_point_polygon(x, source.vertices, source.normal);
  return e;
}

double source_gradient_bound(const PairExtent& e) {
  if (!e.smooth()) return kInf;
  const double r2 = e.r_min * e.r_min;
  return (1 + kRounding) * 5 * e.b_max / (std::numbers::pi * r2 * r2);
}

double receiver_hessian_bound(const PairExtent& e) {
  if (!e.smooth()) return kInf;
  const double r = e.r_min, r5 = r * r * r * r * r;
  return (1 + kRounding) * e.a_max / std::numbers::pi * (8 / r5 + 28 * e.b_max / (r5 * r));
}

double source_hessian_bound(const PairExtent& e) {
  PairExtent swapped = e;
  std::swap(swapped.a_min, swapped.b_min);
  std::swap(swapped.a_max, swapped.b_max);
  return receiver_hessian_bound(swapped);
}

double polar_moment(const ConvexPolygon& source) {
  const auto& v = source.vertices;
  Vec3 c;
  for (const Vec3& p : v) c += p / static_cast<double>(v.size());
  // A fan of triangles about the vertex average: each contributes
  // A/6 (|p|^2 + |q|^2 + |r|^2 + p.q + q.r + r.p) about the average, p, q, r relative to it;
  // then shift to the centroid: J = J_avg - A |centroid - avg|^2.
  double j = 0, area = 0;
  Vec3 first;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec3 p = v[i] - c, q = v[(i + 1) % v.size()] - c;
    const double a = 0.5 * norm(cross(p, q));
    j += a / 6 * (dot(p, p) + dot(q, q) + dot(p, q));
    first += (p + q) * (a / 3);
    area += a;
  }
  const Vec3 shift = first / area;
  return (1 + kRounding) * std::max(0.0, j - area * dot(shift, shift));
}

double source_moment_bound(const ConvexPolygon& receiver, const ConvexPolygon& source,
                           double slope) {
  const double g1 = source_gradient_bound(pair_extent(receiver, source));
  if (!std::isfinite(g1)) return kInf;
  return (1 + kRounding) * std::fabs(slope) * g1 * polar_moment(source);
}

double interpolation_sigma2(const ConvexPolygon& receiver) {
  const auto& v = receiver.vertices;
  if (v.size() == 3) {
    const Vec3 ab = v[1] - v[0], ac = v[2] - v[0], bc = v[2] - v[1];
    const double l_ab = dot(ab, ab), l_ac = dot(ac, ac), l_bc = dot(bc, bc);
    const double longest = std::max({l_ab, l_ac, l_bc});
    // The sum is -|y|^2 plus an affine function: concave, largest at the circumcentre when the
    // triangle is acute (R^2 = |ab|^2 |ac|^2 |bc|^2 / (4 |ab x ac|^2)), otherwise at the
    // midpoint of the longest edge, where it is longest / 4.
    const bool acute = 2 * longest < l_ab + l_ac + l_bc;
    const Vec3 n = cross(ab, ac);
    const double circum = l_ab * l_ac * l_bc / (4 * dot(n, n));
    return (1 + kRounding) * (acute ? std::max(circum, longest / 4) : longest / 4);
  }
  if (v.size() != 4) return kInf;
  const Vec3 e1 = v[1] - v[0], e2 = v[3] - v[0], skew = v[2] - v[1] - e2;
  if (max_abs(skew) > 1e-9 * receiver.diameter) return kInf;  // not a parallelogram
  return (1 + kRounding) * (dot(e1, e1) + dot(e2, e2)) / 4;
}

namespace {

ConvexPolygon piece(std::vector<Vec3> v, const Vec3& normal) {
  ConvexPolygon p;
  p.normal = normal;
  for (size_t i = 1; i + 1 < v.size(); ++i)
    p.area += 0.5 * norm(cross(v[i] - v[0], v[i + 1] - v[0]));
  for (const Vec3& a : v)
    for (const Vec3& b : v) p.diameter = std::max(p.diameter, norm(a - b));
  p.vertices = std::move(v);
  return p;
}

// The four children of the element tree's midpoint subdivision.
std::vector<ConvexPolygon> midpoint_pieces(const ConvexPolygon& s) {
  const auto& v = s.vertices;
  auto mid = [](const Vec3& a, const Vec3& b) { return (a + b) * 0.5; };
  if (v.size() == 3) {
    const Vec3 m01 = mid(v[0], v[1]), m12 = mid(v[1], v[2]), m20 = mid(v[2], v[0]);
    return {piece({v[0], m01, m20}, s.normal), piece({m01, v[1], m12}, s.normal),
            piece({m20, m12, v[2]}, s.normal), piece({m01, m12, m20}, s.normal)};
  }
  const Vec3 m01 = mid(v[0], v[1]), m12 = mid(v[1], v[2]), m23 = mid(v[2], v[3]),
             m30 = mid(v[3], v[0]), c = (v[0] + v[1] + v[2] + v[3]) / 4.0;
  return {piece({v[0], m01, c, m30}, s.normal), piece({m01, v[1], m12, c}, s.normal),
          piece({c, m12, v[2], m23}, s.normal), piece({m30, c, m23, v[3]}, s.normal)};
}

}  // namespace

double curvature_coefficient(const ConvexPolygon& receiver, const ConvexPolygon& source,
                             int depth) {
  const double whole =
      (1 + kRounding) * 0.5 * source.area * receiver_hessian_bound(pair_extent(receiver, source));
  if (depth <= 0 || !std::isfinite(whole) ||
      (source.vertices.size() != 3 && source.vertices.size() != 4)) {
    return whole;
  }
  double split = 0;
  for (const ConvexPolygon& p : midpoint_pieces(source)) {
    split += curvature_coefficient(receiver, p, depth - 1);
  }
  return std::min(whole, (1 + kRounding) * split);
}

double interpolation_error_bound(const ConvexPolygon& receiver, const ConvexPolygon& source) {
  const double h = receiver_hessian_bound(pair_extent(receiver, source));
  const double sigma2 = interpolation_sigma2(receiver);
  if (!std::isfinite(h) || !std::isfinite(sigma2)) return kInf;
  return (1 + kRounding) * 0.5 * source.area * h * sigma2;
}

}  // namespace luxbound

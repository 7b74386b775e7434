#include "src/luminaire/direct_light.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/luminaire/segment_visibility.h"
#include "src/math/polygon_distance.h"
#include "src/visibility/shaft.h"

namespace luxbound {
namespace {

// Relative rounding of h / r^3 and of the sums, covered with room to spare.
constexpr double kRelativeRounding = 1e-12;

std::vector<ConvexPolygon> polygons_of(const std::vector<std::pair<int, ConvexPolygon>>& o) {
  std::vector<ConvexPolygon> out;
  for (const auto& [root, p] : o) out.push_back(p);
  return out;
}

std::vector<int> roots_of(const std::vector<std::pair<int, ConvexPolygon>>& o) {
  std::vector<int> out;
  for (const auto& [root, p] : o) out.push_back(root);
  return out;
}

std::vector<std::pair<int, const ConvexPolygon*>> items_of(const std::vector<ConvexPolygon>& p) {
  std::vector<std::pair<int, const ConvexPolygon*>> out;
  for (size_t i = 0; i < p.size(); ++i) out.push_back({static_cast<int>(i), &p[i]});
  return out;
}

// Bounds on the solid angle the convex polygon subtends from `from` (in front of it): the
// fan's triangles by Van Oosterom and Strackee's formula, each with its rounding.
std::pair<double, double> solid_angle(const Vec3& from, const std::vector<Vec3>& v) {
  double lo = 0, hi = 0;
  const Vec3 a = v[0] - from;
  for (size_t i = 1; i + 1 < v.size(); ++i) {
    const Vec3 b = v[i] - from, c = v[i + 1] - from;
    const double la = norm(a), lb = norm(b), lc = norm(c);
    const double num = std::fabs(dot(a, cross(b, c)));
    const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    const double err = 1e-14 * la * lb * lc;
    lo += 2 * std::atan2(std::max(0.0, num - err), den + err);
    hi += 2 * std::atan2(num + err, den - err);
  }
  return {lo, hi};
}

void add(Range& total, const Range& r) {
  total.lower += r.lower;
  total.upper += r.upper;
  total.estimate += r.estimate;
}

}  // namespace

DirectLight::DirectLight(const Scene& scene, std::vector<std::pair<int, ConvexPolygon>> occluders)
    : polygons_(polygons_of(occluders)),
      root_of_(roots_of(occluders)),
      items_(items_of(polygons_)),
      bvh_(items_) {
  for (const Luminaire& l : scene.luminaires) {
    if (!l.distribution) continue;
    luminaires_.push_back(
        {&l, polar_frame(l), l.multiplier * scene.maintenance_factor, opening_frame(l)});
  }
}

DirectLight::Visibility DirectLight::point_visibility(const Vec3& x, const Vec3& light,
                                                      int own) const {
  std::vector<int> candidates;
  int64_t box_tests = 0;
  bvh_.gather(ShaftAxes(std::span<const Vec3>(&x, 1), std::span<const Vec3>(&light, 1)), candidates,
              box_tests);
  Visibility v = Visibility::kVisible;
  for (int c : candidates) {
    if (root_of_[c] == own) continue;
    const SegmentBlock b = segment_block(x, light, polygons_[c]);
    if (b == SegmentBlock::kBlocked) return Visibility::kHidden;
    if (b == SegmentBlock::kUnknown) v = Visibility::kUnknown;
  }
  return v;
}

DirectLight::Visibility DirectLight::element_visibility(const ConvexPolygon& poly,
                                                        const Vec3& light, int own) const {
  const std::span<const Vec3> at(&light, 1);
  std::vector<int> candidates;
  int64_t box_tests = 0;
  bvh_.gather(ShaftAxes(at, poly.vertices), candidates, box_tests);
  Visibility v = Visibility::kVisible;
  for (int c : candidates) {
    const ConvexPolygon& o = polygons_[c];
    if (root_of_[c] == own || separated_from_shaft(at, poly.vertices, o.vertices, o.normal))
      continue;
    // The shadow volume beyond a convex occluder is convex: when it holds every vertex, it
    // holds the element.
    const bool all = std::all_of(poly.vertices.begin(), poly.vertices.end(), [&](const Vec3& x) {
      return segment_block(x, light, o) == SegmentBlock::kBlocked;
    });
    if (all) return Visibility::kHidden;
    v = Visibility::kUnknown;
  }
  return v;
}

Range DirectLight::point_from(const Placed& p, const Vec3& x, const Vec3& n, int own) const {
  const Vec3 light = p.luminaire->position;
  const Vec3 to_light = light - x;
  const double h = dot(n, to_light);
  if (!(h > 0)) return {};  // behind the receiving side: cos <= 0
  const double r = norm(to_light);
  const Vec3 w = (x - light) / r;
  const auto& d = *p.luminaire->distribution;
  const photometry::IntensityRange i = intensity_over(d, direction_box(p.frame, w));
  const TableAngles a = table_angles(p.frame, w);
  const double g = h / (r * r * r) * p.scale;
  Range out{i.min * g * (1 - kRelativeRounding), i.max * g * (1 + kRelativeRounding),
            d.at(a.azimuth, a.polar) * g};
  switch (point_visibility(x, light, own)) {
    case Visibility::kHidden:
      return {};
    case Visibility::kUnknown:
      out.lower = 0;
      out.estimate /= 2;
      break;
    case Visibility::kVisible:
      break;
  }
  out.estimate = std::clamp(out.estimate, out.lower, out.upper);
  return out;
}

DirectLight::ElementRanges DirectLight::element_from(const Placed& p, const ConvexPolygon& poly,
                                                     int own) const {
  const Vec3 light = p.luminaire->position;
  double h_lo = std::numeric_limits<double>::infinity(), h_hi = -h_lo, r_max = 0;
  for (const Vec3& v : poly.vertices) {
    const double h = dot(poly.normal, light - v);
    h_lo = std::min(h_lo, h);
    h_hi = std::max(h_hi, h);
    r_max = std::max(r_max, norm(light - v));
  }
  if (!(h_hi > 0)) return {};  // the luminaire is not in front of the element
  h_lo = std::max(0.0, h_lo);
  // cos / r^2 = h / r^3 on the element's plane.
  const double r_min = std::max(distance_point_polygon(light, poly.vertices, poly.normal), h_lo) *
                       (1 - kRelativeRounding);
  const double g_max = h_hi / (r_min * r_min * r_min) * (1 + kRelativeRounding) * p.scale;
  const double g_min = h_lo / (r_max * r_max * r_max) * (1 - kRelativeRounding) * p.scale;
  const photometry::IntensityRange i = intensity_over(
      *p.luminaire->distribution, polygon_box(p.frame, light, poly.vertices, poly.normal));
  ElementRanges out;
  out.at_points = {i.min * g_min, i.max * g_max, 0};
  // The mean: I's extremes times the solid angle, over the area; never wider than the above.
  const auto [omega_lo, omega_hi] = solid_angle(light, poly.vertices);
  out.mean = {std::max(out.at_points.lower,
                       i.min * omega_lo / poly.area * p.scale * (1 - kRelativeRounding)),
              std::min(out.at_points.upper,
                       i.max * omega_hi / poly.area * p.scale * (1 + kRelativeRounding)),
              0};
  out.mean.upper = std::max(out.mean.upper, out.mean.lower);
  const Visibility v = element_visibility(poly, light, own);
  if (v == Visibility::kHidden) return {};
  if (v == Visibility::kUnknown) out.at_points.lower = out.mean.lower = 0;
  Vec3 centre{};
  for (const Vec3& x : poly.vertices) centre += x;
  centre = centre / static_cast<double>(poly.vertices.size());
  const double estimate = point_from(p, centre, poly.normal, own).estimate;
  out.at_points.estimate = std::clamp(estimate, out.at_points.lower, out.at_points.upper);
  out.mean.estimate = std::clamp(estimate, out.mean.lower, out.mean.upper);
  return out;
}

Range DirectLight::at_point(const Vec3& x, const Vec3& n, int own) const {
  Range total;
  for (const Placed& p : luminaires_) {
    add(total, p.luminaire->model == LuminaireModel::kArea
                   ? area_at_point(p, x, n, own, point_subdivision())
                   : point_from(p, x, n, own));
  }
  total.estimate = std::clamp(total.estimate, total.lower, total.upper);
  return total;
}

double DirectLight::estimate_at_point(const Vec3& x, const Vec3& n, int own) const {
  double total = 0;
  for (const Placed& p : luminaires_) {
    total += p.luminaire->model == LuminaireModel::kArea ? area_estimate(p, x, n, own)
                                                         : point_from(p, x, n, own).estimate;
  }
  return total;
}

DirectLight::ElementRanges DirectLight::over_element(const ConvexPolygon& poly, int own) const {
  ElementRanges total;
  for (const Placed& p : luminaires_) {
    const ElementRanges r = p.luminaire->model == LuminaireModel::kArea
                                ? area_over_element(p, poly, own)
                                : element_from(p, poly, own);
    add(total.at_points, r.at_points);
    add(total.mean, r.mean);
  }
  for (Range* r : {&total.at_points, &total.mean})
    r->estimate = std::clamp(r->estimate, r->lower, r->upper);
  return total;
}

}  // namespace luxbound

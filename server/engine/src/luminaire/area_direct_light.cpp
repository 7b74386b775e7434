// AREA luminaires: the luminous opening A as a flat emitter of luminance I(w) / (A cos theta_w),
// so that E(x) = integral over A of I(w_yx) cos(theta_x) / (A r^2) dA_y, visible parts only.
// Per piece of the opening: I over the piece's cone of directions to the receiver, cos / r^2
// = h / r^3 over the pair, and the pair's visibility class; at points also pi F L with the
// exact form factor F of the piece's inner and covering polygons and the range of
// L = I r / (A h) (h: the point's height over the opening's plane), the tighter of the two.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "luxbound/form_factor.h"
#include "src/luminaire/direct_light.h"
#include "src/luminaire/segment_visibility.h"
#include "src/math/polygon_distance.h"
#include "src/visibility/shaft.h"

namespace luxbound {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRounding = 1e-12;  // relative, on products and sums, with room to spare

// At a point: at most 256 pieces, or a range within 0.1% of its upper bound.
constexpr int kPointPieces = 256;
constexpr double kPointRelative = 1e-3;
// Over an element: at most 32 pieces, none smaller than half the element, none split where
// that did not pay.
constexpr int kElementPieces = 32;
constexpr double kElementRelative = 1e-2;

void add(Range& total, const Range& r) {
  total.lower += r.lower;
  total.upper += r.upper;
  total.estimate += r.estimate;
}

struct Bounded {
  OpeningPiece piece;
  DirectLight::ElementRanges r;
  bool final = false;  // splitting it did not pay
};

// Over elements, a split that leaves this much of its piece's width is undone: the element's
// own extent, not the piece's, is what keeps the range wide (far away).
constexpr double kUselessSplit = 0.95;

// Splits the piece whose range is widest until the sum is narrow enough, the budget is spent
// or no piece may be split further; returns the sum over the pieces.
template <class BoundFn>
DirectLight::ElementRanges refine(const OpeningFrame& f, int budget, double relative,
                                  double smallest, bool undo_useless, BoundFn bound) {
  std::vector<Bounded> leaves;
  OpeningPiece whole = whole_opening(f);
  leaves.push_back({whole, bound(whole)});
  DirectLight::ElementRanges total;
  for (;;) {
    total = {};
    for (const Bounded& b : leaves) {
      add(total.at_points, b.r.at_points);
      add(total.mean, b.r.mean);
    }
    if (total.at_points.width() <= relative * total.at_points.upper) break;
    int widest = -1;
    for (size_t k = 0; k < leaves.size(); ++k) {
      if (leaves[k].final || leaves[k].piece.diameter <= smallest ||
          !(leaves[k].r.at_points.width() > 0))
        continue;
      if (widest < 0 || leaves[k].r.at_points.width() > leaves[widest].r.at_points.width())
        widest = static_cast<int>(k);
    }
    if (widest < 0) break;
    std::vector<OpeningPiece> children = split_piece(f, leaves[widest].piece);
    if (leaves.size() - 1 + children.size() > static_cast<size_t>(budget)) break;
    std::vector<Bounded> bounded;
    double width = 0;
    for (OpeningPiece& c : children) {
      const DirectLight::ElementRanges r = bound(c);
      width += r.at_points.width();
      bounded.push_back({std::move(c), r});
    }
    if (undo_useless && width > kUselessSplit * leaves[widest].r.at_points.width()) {
      leaves[widest].final = true;
      continue;
    }
    leaves.erase(leaves.begin() + widest);
    for (Bounded& b : bounded) leaves.push_back(std::move(b));
  }
  for (Range* r : {&total.at_points, &total.mean}) {
    r->lower = std::max(0.0, r->lower * (1 - kRounding));
    r->upper *= 1 + kRounding;
    r->estimate = std::clamp(r->estimate, r->lower, r->upper);
  }
  return total;
}

}  // namespace

DirectLight::Visibility DirectLight::pair_visibility(std::span<const Vec3> receiver,
                                                     std::span<const Vec3> source, int own) const {
  std::vector<int> candidates;
  int64_t box_tests = 0;
  bvh_.gather(ShaftAxes(source, receiver), candidates, box_tests);
  Visibility v = Visibility::kVisible;
  for (int c : candidates) {
    const ConvexPolygon& o = polygons_[c];
    if (root_of_[c] == own || separated_from_shaft(source, receiver, o.vertices, o.normal))
      continue;
    // From a fixed point the shadow of a convex occluder is convex, both ways: blocking every
    // segment between the vertices blocks every segment between the polygons.
    bool all = true;
    for (const Vec3& x : receiver) {
      for (const Vec3& y : source) all = all && segment_block(x, y, o) == SegmentBlock::kBlocked;
    }
    if (all) return Visibility::kHidden;
    v = Visibility::kUnknown;
  }
  return v;
}

Range DirectLight::area_piece_at_point(const Placed& p, const OpeningPiece& piece, const Vec3& x,
                                       const Vec3& n, int own) const {
  const OpeningFrame& f = p.opening;
  const double height = dot(f.normal, x - f.centre);  // over the opening's plane
  if (!(height > 0)) return {};                       // only the front half-space is lit
  double h_lo = std::numeric_limits<double>::infinity(), h_hi = -h_lo, r_max = 0;
  for (const Vec3& v : piece.cover) {
    h_lo = std::min(h_lo, dot(n, v - x));
    h_hi = std::max(h_hi, dot(n, v - x));
    r_max = std::max(r_max, norm(v - x));
  }
  if (!(h_hi > 0)) return {};  // the piece is behind x's tangent plane
  const double r_min = distance_point_polygon(x, piece.cover, f.normal) * (1 - kRounding);
  const auto& d = *p.luminaire->distribution;
  const photometry::IntensityRange i =
      intensity_over(d, difference_box(p.frame, std::span<const Vec3>(&x, 1), piece.cover));
  const double s = piece.weight * p.scale;
  // (a) I h / r^3 over the pair.
  Range out{h_lo > 0 ? s * i.min * h_lo / (r_max * r_max * r_max) * (1 - kRounding) : 0,
            r_min > 0 ? s * i.max * h_hi / (r_min * r_min * r_min) * (1 + kRounding)
                      : std::numeric_limits<double>::infinity(),
            0};
  // (b) pi F L, L = I r / (A height) between the inner and the covering polygon's F.
  const PointFormFactor outer =
      point_form_factor<double>(x, n, piece.cover, f.normal, Derivatives::kNone);
  if (!outer.singular) {
    const double l_max = i.max * r_max / (f.area * height) * p.scale;
    out.upper = std::min(out.upper, kPi * (outer.F + outer.abs_error) * l_max * (1 + kRounding));
    if (!piece.inner.empty()) {
      const PointFormFactor inner =
          point_form_factor<double>(x, n, piece.inner, f.normal, Derivatives::kNone);
      const double l_min = i.min * r_min / (f.area * height) * p.scale;
      if (!inner.singular) {
        out.lower = std::max(
            out.lower, kPi * std::max(0.0, inner.F - inner.abs_error) * l_min * (1 - kRounding));
      }
    }
  }
  out.upper = std::max(out.upper, out.lower);
  // The estimate: the midpoint rule at the piece's centre.
  const Vec3 to_x = x - piece.centre;
  const double r = norm(to_x);
  double visible = 1;
  switch (pair_visibility(std::span<const Vec3>(&x, 1), piece.cover, own)) {
    case Visibility::kHidden:
      return {};
    case Visibility::kUnknown:
      out.lower = 0;
      visible = point_visibility(x, piece.centre, own) == Visibility::kVisible ? 1 : 0;
      break;
    case Visibility::kVisible:
      break;
  }
  if (r > 0) {
    const TableAngles a = table_angles(p.frame, to_x / r);
    out.estimate =
        visible * s * d.at(a.azimuth, a.polar) * std::max(0.0, -dot(n, to_x)) / (r * r * r);
  }
  out.estimate = std::clamp(out.estimate, out.lower, out.upper);
  return out;
}

DirectLight::ElementRanges DirectLight::area_piece_over_element(const Placed& p,
                                                                const OpeningPiece& piece,
                                                                const ConvexPolygon& poly,
                                                                int own) const {
  const OpeningFrame& f = p.opening;
  double a_lo = std::numeric_limits<double>::infinity(), a_hi = -a_lo;
  for (const Vec3& x : poly.vertices) {
    a_lo = std::min(a_lo, dot(f.normal, x - f.centre));
    a_hi = std::max(a_hi, dot(f.normal, x - f.centre));
  }
  if (!(a_hi > 0)) return {};  // wholly behind the opening's plane
  double h_lo = std::numeric_limits<double>::infinity(), h_hi = -h_lo, r_max = 0;
  for (const Vec3& x : poly.vertices) {
    for (const Vec3& y : piece.cover) {
      h_lo = std::min(h_lo, dot(poly.normal, y - x));
      h_hi = std::max(h_hi, dot(poly.normal, y - x));
      r_max = std::max(r_max, norm(y - x));
    }
  }
  if (!(h_hi > 0)) return {};  // the piece is behind the element's plane
  const double r_min =
      distance_polygon_polygon(piece.cover, f.normal, poly.vertices, poly.normal) * (1 - kRounding);
  const photometry::IntensityRange i = intensity_over(
      *p.luminaire->distribution, difference_box(p.frame, poly.vertices, piece.cover));
  const double s = piece.weight * p.scale;
  ElementRanges out;
  out.at_points.lower =
      a_lo > 0 && h_lo > 0 ? s * i.min * h_lo / (r_max * r_max * r_max) * (1 - kRounding) : 0;
  out.at_points.upper = r_min > 0 ? s * i.max * h_hi / (r_min * r_min * r_min) * (1 + kRounding)
                                  : std::numeric_limits<double>::infinity();
  // The mean over the element: from every point of the piece the element subtends at most
  // a hemisphere.
  out.mean = out.at_points;
  out.mean.upper = std::min(out.mean.upper, s * i.max * 2 * kPi / poly.area * (1 + kRounding));
  switch (pair_visibility(poly.vertices, piece.cover, own)) {
    case Visibility::kHidden:
      return {};
    case Visibility::kUnknown:
      out.at_points.lower = out.mean.lower = 0;
      break;
    case Visibility::kVisible:
      break;
  }
  return out;
}

double DirectLight::area_estimate(const Placed& p, const Vec3& x, const Vec3& n, int own) const {
  // The midpoint rule over one split of the opening (a disk's sixteen sectors, a rectangle's
  // 4 x 4 cells), visibility from the opening's centre.
  const OpeningFrame& f = p.opening;
  if (!(dot(f.normal, x - f.centre) > 0)) return 0;
  std::vector<OpeningPiece> pieces{whole_opening(f)};
  for (int round = 0; round < (f.disk ? 1 : 4); ++round) {
    std::vector<OpeningPiece> next;
    for (const OpeningPiece& q : pieces)
      for (OpeningPiece& c : split_piece(f, q)) next.push_back(std::move(c));
    pieces = std::move(next);
  }
  const auto& d = *p.luminaire->distribution;
  double sum = 0;
  for (const OpeningPiece& q : pieces) {
    const Vec3 to_x = x - q.centre;
    const double r = norm(to_x), h = -dot(n, to_x);
    if (!(r > 0) || !(h > 0)) continue;
    const TableAngles a = table_angles(p.frame, to_x / r);
    sum += q.weight * d.at(a.azimuth, a.polar) * h / (r * r * r);
  }
  if (sum == 0 || point_visibility(x, f.centre, own) != Visibility::kVisible) return 0;
  return sum * p.scale;
}

Range DirectLight::area_at_point(const Placed& p, const Vec3& x, const Vec3& n, int own,
                                 const Subdivision& s) const {
  return refine(p.opening, s.pieces, s.relative, s.smallest, false,
                [&](const OpeningPiece& piece) {
                  const Range r = area_piece_at_point(p, piece, x, n, own);
                  return ElementRanges{r, r};
                })
      .at_points;
}

DirectLight::ElementRanges DirectLight::area_over_element(const Placed& p,
                                                          const ConvexPolygon& poly,
                                                          int own) const {
  ElementRanges out = refine(
      p.opening, kElementPieces, kElementRelative, poly.diameter / 2, true,
      [&](const OpeningPiece& piece) { return area_piece_over_element(p, piece, poly, own); });
  Vec3 centre{};
  for (const Vec3& x : poly.vertices) centre += x;
  centre = centre / static_cast<double>(poly.vertices.size());
  const double estimate = area_estimate(p, centre, poly.normal, own);
  out.at_points.estimate = std::clamp(estimate, out.at_points.lower, out.at_points.upper);
  out.mean.estimate = std::clamp(estimate, out.mean.lower, out.mean.upper);
  return out;
}

DirectLight::Subdivision DirectLight::point_subdivision() {
  return {kPointPieces, kPointRelative, 0};
}

}  // namespace luxbound

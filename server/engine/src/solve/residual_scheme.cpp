#include "src/solve/residual_scheme.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

#include "luxbound/form_factor.h"
#include "oneapi/tbb/parallel_for.h"
#include "src/bounds/kernel_derivatives.h"
#include "src/math/polygon_distance.h"
#include "src/solve/element_grid.h"
#include "src/solve/knapsack.h"
#include "src/solve/linear_field.h"

namespace luxbound {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The estimate's passes stop when no vertex value moves by more than this fraction of the
// largest; what is left only widens the ranges.
constexpr double kEstimateTolerance = 1e-6;
// The error sweeps stop when no bound moves by more than this fraction of the largest
// radiosity; every iterate is valid.
constexpr double kSweepTolerance = 1e-9;
constexpr int kMaxSweeps = 2000;
// Levels of midpoint subdivision of a source for its curvature bound (kernel_derivatives.h):
// on random pairs two levels halve the bound on average.
constexpr int kSourceSplits = 2;
// Outward allowance for the rounding of the sums below (each a few thousand terms at most
// of well-scaled products): far below any width a user asks for.
constexpr double kSumRounding = 1e-10;
// How far towards a receiver's centre a point on a contact line moves for its limit value.
constexpr double kContactNudge = 1e-7;

// A link's terms that scale with its true form factor F(y): the transfer of its source's error
// (F [e-, e+], 6c) plus, where bounded that way, the first-order moment (|g| F max |z - c|)
// and, for an occluded link, its whole b F. `hi` and `lo` are the extra per unit of F above
// and below.
struct ErrorItem {
  int source;
  double f_min, f_max;
  double hi = 0, lo = 0;
};

// max of sum f_i (v_i + extra_i) over f_min <= f <= f_max, sum f <= 1, the true form factors
// from a point to disjoint sources (values of either sign: a negative one is taken at f_min;
// MATH.md 6d, "the knapsack applies to the error terms"). With `upper` false, the same for
// -(v_i + lo_i): minus the smallest sum.
double largest_sum(std::span<const ErrorItem> items, const std::vector<double>& value, bool upper,
                   std::vector<KnapsackItem>& scratch) {
  scratch.clear();
  double fixed = 0;
  for (const ErrorItem& it : items) {
    const double v = upper ? value[it.source] + it.hi : -(value[it.source] + it.lo);
    if (v >= 0) {
      scratch.push_back({v, it.f_min, it.f_max});
    } else {
      fixed += it.f_min * v;
      scratch.push_back({0, it.f_min, it.f_min});
    }
  }
  return fixed + knapsack_upper(scratch).value;
}

// F from y on a receiver to a source, or, where y lies on the source's boundary or plane (a
// contact line, where F jumps), its limit from inside the receiver: F a hair's breadth
// towards `inside`. The estimate may use any values, and so may the split form's grid
// (6d: its enclosures hold for any corner values); the limit is what makes them fit.
PointFormFactor collocation_form_factor(const Vec3& y, const Vec3& normal,
                                        const ConvexPolygon& source, const Vec3& inside) {
  const PointFormFactor p = point_form_factor(y, normal, source, Derivatives::kNone);
  if (!p.singular) return p;
  return point_form_factor(y + (inside - y) * kContactNudge, normal, source, Derivatives::kNone);
}

class ResidualScheme {
 public:
  ResidualScheme(const ResidualInputs& in, const ResidualOptions& options)
      : in_(in), o_(options), el_(in.elements) {}

  ResidualRanges run();

 private:
  template <typename F>
  void parallel(size_t n, const F& f) {
    o_.arena->execute([&] { tbb::parallel_for(size_t{0}, n, f); });
  }
  template <typename F>
  void for_each_link(int leaf, const F& f) const {
    // A link hidden from its whole receiver (f_max = 0) carries nothing: its candidates were
    // dropped with its range, so it must not be mistaken for an unoccluded one.
    for (int a = leaf; a >= 0; a = el_[a].parent) {
      for (int li : in_.links_into[a]) {
        if (in_.links[li].f_max > 0) f(in_.links[li]);
      }
    }
  }
  bool stopped() const { return o_.stop && o_.stop(); }
  const Surface& surface_of(int e) const { return in_.scene.surfaces[el_[e].surface]; }
  void radiosity_from_irradiance();
  bool estimate();
  bool enclose_residuals();
  void residual_of_leaf(size_t k);
  void radiosity_errors();
  bool sweep();
  ResidualRanges ranges();
  Range point_range(size_t p) const;

  const ResidualInputs& in_;
  ResidualOptions o_;
  const std::vector<Element>& el_;
  std::vector<int> leaves_;
  std::vector<Vec3> centroid_;
  std::vector<double> radius_, polar_;  // per element: max |v - c|, the polar moment J
  std::vector<LinearField> h_, b_;      // irradiance (leaves) and radiosity estimates
  // Per leaf (index into leaves_): the residual and moment terms of 6d that do not scale with
  // a link's form factor, d_lo <= H - l_H - (the links' ErrorItem terms) <= d_hi; then H's
  // error bounds. Per leaf, its links' ErrorItems.
  std::vector<double> d_lo_, d_hi_, eh_lo_, eh_hi_, residual_width_;
  std::vector<std::vector<ErrorItem>> items_;
  std::vector<double> eb_lo_, eb_hi_;  // per element: B - l_B in [eb_lo, eb_hi]
  std::atomic<int64_t> evaluations_{0};
};

void ResidualScheme::radiosity_from_irradiance() {
  for (int e : leaves_) {
    const Surface& s = surface_of(e);
    LinearField& b = b_[e];
    b.c = centroid_[e];
    if (s.role != SurfaceRole::kNormal) {
      b.b = 0;
      b.g = {};
      continue;
    }
    b.b = s.exitance_lm_per_m2 + s.reflectance * h_[e].b;
    b.g = h_[e].g * s.reflectance;
  }
  // Children come after their parents: pull from the back.
  for (int e = static_cast<int>(el_.size()) - 1; e >= 0; --e) {
    if (el_[e].leaf()) continue;
    std::array<LinearField, 4> children;
    std::array<double, 4> areas{};
    for (int c = 0; c < 4; ++c) {
      children[c] = b_[el_[e].first_child + c];
      areas[c] = el_[el_[e].first_child + c].poly.area;
    }
    b_[e] = fit_to_children(el_[e].poly, centroid_[e], children, areas);
  }
}

// Collocation at the leaves' vertices (6b), Jacobi passes from the constant scheme's estimate.
bool ResidualScheme::estimate() {
  std::vector<double> moved(leaves_.size()), scale(leaves_.size());
  std::vector<LinearField> next(leaves_.size());
  for (int pass = 0; pass < o_.max_estimate_passes; ++pass) {
    parallel(leaves_.size(), [&](size_t k) {
      const int leaf = leaves_[k];
      const ConvexPolygon& r = el_[leaf].poly;
      const size_t nv = r.vertices.size();
      std::array<double, 4> value{};
      for_each_link(leaf, [&](const Link& l) {
        const double b = b_[l.source].b;
        for (size_t v = 0; v < nv; ++v) {
          double f = l.f_est;
          if (l.candidates.empty()) {
            const PointFormFactor p = collocation_form_factor(r.vertices[v], r.normal,
                                                              el_[l.source].poly, centroid_[leaf]);
            evaluations_.fetch_add(1, std::memory_order_relaxed);
            if (!p.singular) f = p.F;
          }
          value[v] += b * f;
        }
      });
      if (!in_.direct.empty())  // luminaires: their exact values at the vertices
        for (size_t v = 0; v < nv; ++v) value[v] += in_.direct[leaf].at_vertex[v];
      next[k] = fit_to_vertices(r, centroid_[leaf], std::span<const double>(value.data(), nv));
      moved[k] = scale[k] = 0;
      for (size_t v = 0; v < nv; ++v) {
        moved[k] = std::max(moved[k], std::fabs(value[v] - h_[leaf].at(r.vertices[v])));
        scale[k] = std::max(scale[k], std::fabs(value[v]));
      }
    });
    if (stopped()) return false;
    double change = 0, largest = 1e-300;
    for (size_t k = 0; k < leaves_.size(); ++k) {
      h_[leaves_[k]] = next[k];
      change = std::max(change, moved[k]);
      largest = std::max(largest, scale[k]);
    }
    radiosity_from_irradiance();
    if (change <= kEstimateTolerance * largest) break;
  }
  return true;
}

// The split form of 6d on one leaf: the summed residual at the grid points, plus per
// sub-triangle and per link a bound of F minus its interpolant; occluded links by their range.
// Where the scene is proven closed around the leaf (scene_closure.h), the sources' radiosities
// are centred on a constant c first: sum F = 1 - (the missing share m), so the transfer is
// c (1 - m) + sum (b - c) F and every per-link term scales with |b - c| (MATH.md 6d); c is
// the better of 0 and the leaf's F-weighted mean radiosity.
void ResidualScheme::residual_of_leaf(size_t k) {
  const int leaf = leaves_[k];
  const ConvexPolygon& r = el_[leaf].poly;
  const ElementGrid grid = element_grid(r, o_.grid);
  const size_t np = grid.points.size(), nt = grid.triangles.size();
  double missing = 1;
  if (in_.closure) {
    double& known = (*in_.missing_share)[leaf];  // this leaf's own entry: no race
    if (std::isnan(known)) known = in_.closure->missing_share_bound(r, el_[leaf].root_polygon);
    missing = known;
  }
  std::array<double, 2> centre{0, 0};
  int candidates = 1;
  if (missing < 1) {
    double weighted = 0, total = 0;
    for_each_link(leaf, [&](const Link& l) {
      weighted += b_[l.source].b * l.f_est;
      total += l.f_est;
    });
    if (total > 0 && weighted > 0) {
      centre[1] = weighted / total;
      candidates = 2;
    }
  }
  // Per grid point: the uncentred residual, its rounding, and the sums of F and of F's
  // rounding over the unoccluded links (what centring changes).
  std::vector<double> value(np), rounding(np, 0), f_sum(np, 0), f_rounding(np, 0), f_at(np),
      sigma2(nt);
  std::array<std::vector<double>, 2> tri_hi, tri_lo;
  std::array<double, 2> curvature{0, 0};
  for (int c = 0; c < candidates; ++c) {
    tri_hi[c].assign(nt, 0);
    tri_lo[c].assign(nt, 0);
  }
  for (size_t i = 0; i < np; ++i) value[i] = -h_[leaf].at(grid.points[i]);
  double sigma2_max = 0;
  for (size_t t = 0; t < nt; ++t) {
    sigma2[t] = interpolation_sigma2(grid_triangle(grid, static_cast<int>(t), r.normal));
    sigma2_max = std::max(sigma2_max, sigma2[t]);
  }
  double moment = 0, magnitude = 0;
  std::array<double, 2> ranged_width{0, 0};
  struct Ranged {
    int source;
    double f_min, f_max, b, per_f;
  };
  std::vector<Ranged> ranged;
  std::vector<ErrorItem>& items = items_[k];
  items.clear();
  for_each_link(leaf, [&](const Link& l) {
    const Element& s = el_[l.source];
    const double b = b_[l.source].b, slope = norm(b_[l.source].g);
    magnitude += std::fabs(b) * l.f_max + slope * l.f_max * radius_[l.source];
    // The first-order moment bound of 6c: |g . int K V (z - c)| <= |g| F max |z - c|, per
    // unit of F; for an occluded link, with its b F (the range stands for F).
    const double per_f = slope * radius_[l.source];
    // An occluded link by its range [f_min, f_max] (an ErrorItem once c is chosen).
    if (!l.candidates.empty()) {
      ranged.push_back({l.source, l.f_min, l.f_max, b, per_f});
      for (int c = 0; c < candidates; ++c) ranged_width[c] += l.f_max * std::fabs(b - centre[c]);
      return;
    }
    for (size_t i = 0; i < np; ++i) {
      const PointFormFactor p =
          collocation_form_factor(grid.points[i], r.normal, s.poly, centroid_[leaf]);
      f_at[i] = p.F;
      value[i] += b * p.F;
      rounding[i] += std::fabs(b) * p.abs_error;
      f_sum[i] += p.F;
      f_rounding[i] += p.abs_error;
    }
    evaluations_.fetch_add(static_cast<int64_t>(np), std::memory_order_relaxed);
    const PairExtent pair = pair_extent(r, s.poly);
    const double curvature_here = curvature_coefficient(r, s.poly, kSourceSplits);
    // The second-order moment bound where it is clearly better than the first-order one at
    // the link's largest F (which the knapsack usually cuts further).
    const double second_order =
        pair.smooth() ? slope * source_gradient_bound(pair) * polar_[l.source] : kInf;
    if (second_order < 0.5 * per_f * l.f_max) {
      moment += second_order;
      items.push_back({l.source, l.f_min, l.f_max, 0, 0});
    } else {
      items.push_back({l.source, l.f_min, l.f_max, per_f, -per_f});
    }
    // Far links: one curvature bound for the whole leaf (6d), unless the link's own range is
    // narrower, as it is for near links, where 1 / r^6 makes the curvature bound useless.
    if (curvature_here * sigma2_max <= l.f_max - l.f_min) {
      for (int c = 0; c < candidates; ++c)
        curvature[c] += std::fabs(b - centre[c]) * curvature_here;
      return;
    }
    // Near, touching or seen edge-on: per sub-triangle the narrower of the curvature bound
    // at its own distance (where smooth) and the range of F over it against its corner values
    // (from the bounds of section 2 on the sub-triangle, or the link's own range).
    for (size_t t = 0; t < nt; ++t) {
      const ConvexPolygon tri = grid_triangle(grid, static_cast<int>(t), r.normal);
      double corner_lo = kInf, corner_hi = -kInf;
      for (int c : grid.triangles[t]) {
        corner_lo = std::min(corner_lo, f_at[c]);
        corner_hi = std::max(corner_hi, f_at[c]);
      }
      double lo = l.f_min, hi = l.f_max;
      // sup and inf over the triangle of F - (interpolant of f_at), from F's range.
      double up = hi - corner_lo, down = lo - corner_hi;
      const double bend = curvature_coefficient(tri, s.poly, 1) * sigma2[t];
      if (!(bend <= 0.25 * (up - down))) {
        const auto fb = form_factor_bounds(tri, s.poly, o_.method);
        if (fb.ok()) {
          lo = std::max(lo, fb->min);
          hi = std::min(hi, fb->max);
          up = hi - corner_lo;
          down = lo - corner_hi;
        }
      }
      up = std::min(up, bend);
      down = std::max(down, -bend);
      for (int c = 0; c < candidates; ++c) {
        const double w = b - centre[c];
        tri_hi[c][t] += w >= 0 ? w * up : w * down;
        tri_lo[c][t] += w >= 0 ? w * down : w * up;
      }
    }
  });
  // Each candidate's enclosure of the residual; the narrowest (with its missing share and
  // occluded links) is kept.
  double best_score = kInf, best_hi = 0, best_lo = 0;
  int best = 0;
  for (int c = 0; c < candidates; ++c) {
    const double cc = centre[c];
    double hi = -kInf, lo = kInf;
    for (size_t t = 0; t < nt; ++t) {
      double corner_hi = -kInf, corner_lo = kInf;
      for (int i : grid.triangles[t]) {
        const double v = value[i] + cc * (1 - f_sum[i]);
        const double round = rounding[i] + cc * f_rounding[i];
        corner_hi = std::max(corner_hi, v + round);
        corner_lo = std::min(corner_lo, v - round);
      }
      hi = std::max(hi, corner_hi + curvature[c] * sigma2[t] + tri_hi[c][t]);
      lo = std::min(lo, corner_lo - curvature[c] * sigma2[t] + tri_lo[c][t]);
    }
    // The centred transfer is c (1 - m) + ...: -c m, m in [0, missing], on the low side.
    lo -= cc * missing;
    const double score = hi - lo + ranged_width[c];
    if (score < best_score) {
      best_score = score;
      best = c;
      best_hi = hi;
      best_lo = lo;
    }
  }
  const double cc = centre[best];
  for (const Ranged& o : ranged) {
    items.push_back({o.source, o.f_min, o.f_max, o.b - cc + o.per_f, o.b - cc - o.per_f});
  }
  const double margin = kSumRounding * (magnitude + std::fabs(h_[leaf].b) + cc);
  residual_width_[k] = best_hi - best_lo;
  // Luminaires: H - l_H gains their direct light, enclosed by its range over the leaf.
  const Range direct = in_.direct.empty() ? Range{} : in_.direct[leaf].range;
  d_hi_[k] = best_hi + moment + margin + direct.upper;
  d_lo_[k] = best_lo - moment - margin + direct.lower;
}

bool ResidualScheme::enclose_residuals() {
  d_lo_.assign(leaves_.size(), 0);
  d_hi_.assign(leaves_.size(), 0);
  residual_width_.assign(leaves_.size(), 0);
  items_.assign(leaves_.size(), {});
  constexpr size_t kBatch = 256;  // leaves between stop checks
  for (size_t first = 0; first < leaves_.size(); first += kBatch) {
    if (stopped()) return false;
    const size_t count = std::min(kBatch, leaves_.size() - first);
    parallel(count, [&](size_t i) { residual_of_leaf(first + i); });
  }
  return true;
}

// Radiosity errors from the leaves' irradiance errors, pulled up to interior elements (6a),
// each capped by the constant scheme's bounds (B - l_B <= b_max - min l_B, and so on).
void ResidualScheme::radiosity_errors() {
  for (size_t k = 0; k < leaves_.size(); ++k) {
    const int e = leaves_[k];
    const Surface& s = surface_of(e);
    const double rho = s.role == SurfaceRole::kNormal ? s.reflectance : 0;
    eb_hi_[e] = std::min(rho * eh_hi_[k], el_[e].b_max - b_[e].min_over(el_[e].poly));
    eb_lo_[e] = std::max(rho * eh_lo_[k], el_[e].b_min - b_[e].max_over(el_[e].poly));
  }
  for (int e = static_cast<int>(el_.size()) - 1; e >= 0; --e) {
    if (el_[e].leaf()) continue;
    double hi = -kInf, lo = kInf;
    for (int c = el_[e].first_child; c < el_[e].first_child + 4; ++c) {
      hi = std::max(hi, largest_deviation(b_[c], el_[c].poly, b_[e]) + eb_hi_[c]);
      lo = std::min(lo, smallest_deviation(b_[c], el_[c].poly, b_[e]) + eb_lo_[c]);
    }
    eb_hi_[e] = std::min(hi, el_[e].b_max - b_[e].min_over(el_[e].poly));
    eb_lo_[e] = std::max(lo, el_[e].b_min - b_[e].max_over(el_[e].poly));
  }
}

// e_H = d + (the sources' errors through the links), monotone from valid bounds (6d).
bool ResidualScheme::sweep() {
  eh_lo_.resize(leaves_.size());
  eh_hi_.resize(leaves_.size());
  for (size_t k = 0; k < leaves_.size(); ++k) {
    const Element& e = el_[leaves_[k]];
    eh_hi_[k] = e.h_max - h_[leaves_[k]].min_over(e.poly);
    eh_lo_[k] = e.h_min - h_[leaves_[k]].max_over(e.poly);
  }
  eb_lo_.assign(el_.size(), 0);
  eb_hi_.assign(el_.size(), 0);
  radiosity_errors();
  double scale = 1e-300;
  for (const Element& e : el_) scale = std::max(scale, e.b_max);
  std::vector<double> moved(leaves_.size());
  for (int it = 0; it < kMaxSweeps; ++it) {
    if (stopped()) return false;
    parallel(leaves_.size(), [&](size_t k) {
      thread_local std::vector<KnapsackItem> scratch;
      const double hi = d_hi_[k] + largest_sum(items_[k], eb_hi_, true, scratch);
      const double lo = d_lo_[k] - largest_sum(items_[k], eb_lo_, false, scratch);
      moved[k] = std::max(eh_hi_[k] - hi, lo - eh_lo_[k]);
      eh_hi_[k] = std::min(eh_hi_[k], hi);
      eh_lo_[k] = std::max(eh_lo_[k], lo);
    });
    radiosity_errors();
    const double change = *std::max_element(moved.begin(), moved.end());
    if (change <= kSweepTolerance * scale) break;
  }
  return true;
}

Range ResidualScheme::point_range(size_t p) const {
  const ResidualPoint& x = in_.points[p];
  Range r;
  std::vector<ErrorItem> items;
  for (int li : in_.links_of_point[p]) {
    const Link& l = in_.point_links[li];
    if (!(l.f_max > 0)) continue;
    const Element& s = el_[l.source];
    const double b = b_[l.source].b, slope = norm(b_[l.source].g);
    r.estimate += b * l.f_est;
    const double per_f = slope * radius_[l.source];
    // F is exact from a point where nothing occludes, so b F is a number, not a range.
    if (!l.candidates.empty() || l.f_max - l.f_min > 1e-9 * l.f_max) {
      items.push_back({l.source, l.f_min, l.f_max, b + per_f, b - per_f});
      continue;
    }
    r.lower += std::min(b * l.f_min, b * l.f_max);
    r.upper += std::max(b * l.f_min, b * l.f_max);
    const PairExtent pair = pair_extent(x.position, x.normal, s.poly);
    const double second_order =
        pair.smooth() ? slope * source_gradient_bound(pair) * polar_[l.source] : kInf;
    if (second_order < 0.5 * per_f * l.f_max) {
      r.lower -= second_order;
      r.upper += second_order;
      items.push_back({l.source, l.f_min, l.f_max, 0, 0});
    } else {
      items.push_back({l.source, l.f_min, l.f_max, per_f, -per_f});
    }
  }
  std::vector<KnapsackItem> scratch;
  r.upper += largest_sum(items, eb_hi_, true, scratch);
  r.lower -= largest_sum(items, eb_lo_, false, scratch);
  const double margin = kSumRounding * (std::fabs(r.upper) + std::fabs(r.lower));
  r.upper += margin;
  r.lower = std::max(0.0, r.lower - margin);
  return r;
}

ResidualRanges ResidualScheme::ranges() {
  ResidualRanges out;
  const size_t n = el_.size();
  out.irradiance.resize(n);
  out.mean_irradiance.resize(n);
  out.radiosity.resize(n);
  for (size_t k = 0; k < leaves_.size(); ++k) {
    const int e = leaves_[k];
    const Element& x = el_[e];
    const LinearField& h = h_[e];
    out.irradiance[e] = {h.min_over(x.poly) + eh_lo_[k], h.max_over(x.poly) + eh_hi_[k], h.b};
    out.mean_irradiance[e] = {h.b + eh_lo_[k], h.b + eh_hi_[k], h.b};
  }
  out.slope.resize(n);
  out.residual_width.assign(n, 0);
  for (size_t e = 0; e < n; ++e) out.slope[e] = norm(b_[e].g);
  for (size_t k = 0; k < leaves_.size(); ++k) out.residual_width[leaves_[k]] = residual_width_[k];
  for (size_t e = 0; e < n; ++e) {
    out.radiosity[e] = {b_[e].min_over(el_[e].poly) + eb_lo_[e],
                        b_[e].max_over(el_[e].poly) + eb_hi_[e], b_[e].b};
  }
  out.points.resize(in_.points.size());
  parallel(in_.points.size(), [&](size_t p) { out.points[p] = point_range(p); });
  out.form_factor_evaluations = evaluations_.load();
  int64_t terms = 0;
  for (const auto& items : items_) terms += static_cast<int64_t>(items.size());
  out.peak_bytes = terms * static_cast<int64_t>(sizeof(ErrorItem)) +
                   static_cast<int64_t>(n * (2 * sizeof(LinearField) + 6 * sizeof(double) +
                                             3 * sizeof(Range) + sizeof(std::vector<ErrorItem>)));
  out.complete = true;
  return out;
}

ResidualRanges ResidualScheme::run() {
  const size_t n = el_.size();
  centroid_.resize(n);
  radius_.resize(n);
  polar_.resize(n);
  h_.resize(n);
  b_.resize(n);
  for (size_t e = 0; e < n; ++e) {
    const ConvexPolygon& p = el_[e].poly;
    centroid_[e] = area_centroid(p);
    radius_[e] = 0;
    for (const Vec3& v : p.vertices) radius_[e] = std::max(radius_[e], norm(v - centroid_[e]));
    radius_[e] *= 1 + 1e-12;
    polar_[e] = polar_moment(p);
    h_[e] = {el_[e].h_est, {}, centroid_[e]};
    b_[e] = {el_[e].b_est, {}, centroid_[e]};
    if (el_[e].leaf()) leaves_.push_back(static_cast<int>(e));
  }
  if (!estimate() || !enclose_residuals() || !sweep()) return {};
  return ranges();
}

}  // namespace

ResidualRanges residual_ranges(const ResidualInputs& in, const ResidualOptions& options) {
  return ResidualScheme(in, options).run();
}

}  // namespace luxbound

#include "src/solve/residual_scheme.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

#include "luxbound/form_factor.h"
#include "luxbound/tangent_frame.h"
#include "oneapi/tbb/parallel_for.h"
#include "src/bounds/kernel_derivatives.h"
#include "src/formfactor/point_moment.h"
#include "src/luminaire/direct_light.h"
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
// (F [e-, e+], 6c) and, for an occluded link, its whole b F and the first-order moment
// (|g| F max |z - c|; unoccluded links carry b F + g.M exactly). `hi` and `lo` are the extra
// per unit of F above and below.
struct ErrorItem {
  int source;
  double f_min, f_max;
  double hi = 0, lo = 0;
  // The source's error through its leaves' own bounds, its fit deviation bounded apart.
  bool leaves = false;
};

// A source's error B - l_S (lm/m^2) in [lo, hi]: `full` against its own field l_S, `leaves`
// against the field of the leaf below it at each point (their bounds only).
struct SourceErrors {
  const std::vector<double>& full;
  const std::vector<double>& leaves;
  double at(const ErrorItem& it) const { return (it.leaves ? leaves : full)[it.source]; }
};

// max of sum f_i (v_i + extra_i) over f_min <= f <= f_max, sum f <= 1, the true form factors
// from a point to disjoint sources (values of either sign: a negative one is taken at f_min;
// MATH.md 6d, "the knapsack applies to the error terms"). With `upper` false, the same for
// -(v_i + lo_i): minus the smallest sum.
double largest_sum(std::span<const ErrorItem> items, const SourceErrors& value, bool upper,
                   std::vector<KnapsackItem>& scratch) {
  scratch.clear();
  double fixed = 0;
  for (const ErrorItem& it : items) {
    const double v = upper ? value.at(it) + it.hi : -(value.at(it) + it.lo);
    if (v >= 0) {
      scratch.push_back({v, it.f_min, it.f_max});
    } else {
      fixed += it.f_min * v;
      scratch.push_back({0, it.f_min, it.f_min});
    }
  }
  return fixed + knapsack_upper(scratch).value;
}

// A link's transfer to one point of its receiver, per collocation() below.
struct Collocation {
  double F = 0, F_error = 0;               // the form factor and its rounding
  double slope_part = 0, slope_error = 0;  // g.M and its rounding
};

// How a link's source slope g reaches its receiver's points: the exact first moment M of
// point_moment.h, or for a distant source its Taylor form g^T J grad_z K(y, c) (J the source's
// second moment about c: the integral of z - c vanishes), which errs by at most
// (1/2) |g| H_S R_S J_S (H_S the kernel's Hessian bound along the source over the pair,
// R_S = max |z - c|): 6c one order up, for a fraction of the exact moment's cost.
struct SlopePlan {
  double spread = 0;  // |g| R_S: |g.(z - c)| over the source, for the fallback
  bool taylor = false;
  double error = 0;           // the Taylor remainder bound, lm/m^2
  Vec3 u, v;                  // the source's plane
  double gu = 0, gv = 0;      // g in it
  std::array<double, 3> j{};  // J: xx, xy, yy
};

// Taylor only where its remainder is negligible next to what the link carries.
constexpr double kTaylorShare = 1e-4;

SlopePlan plan_slope(const PairExtent& pair, const ConvexPolygon& source, const LinearField& field,
                     double radius, double polar, double carried) {
  SlopePlan plan;
  const double slope = norm(field.g);
  plan.spread = slope * radius;
  if (!(slope > 0) || !pair.smooth()) return plan;
  plan.error = 0.5 * slope * source_hessian_bound(pair) * radius * polar;
  if (!(plan.error <= kTaylorShare * carried)) return plan;
  const TangentFrame frame = TangentFrame::from_normal(source.normal);
  plan.taylor = true;
  plan.u = frame.u;
  plan.v = frame.v;
  plan.gu = dot(field.g, frame.u);
  plan.gv = dot(field.g, frame.v);
  plan.j = second_moment(source, frame, field.c);
  return plan;
}

// The point y on a receiver and its form factor to a source or, where y lies on the source's
// boundary or plane (a contact line, where F jumps), the point a hair's breadth towards
// `inside` and its F: the limit from inside the receiver. The estimate may use any values, and
// so may the split form's grid (6d: its enclosures hold for any corner values); the limit is
// what makes them fit.
struct ContactFree {
  Vec3 at;
  PointFormFactor p;
};
ContactFree contact_free(const Vec3& y, const Vec3& normal, const ConvexPolygon& source,
                         const Vec3& inside) {
  ContactFree out{y, point_form_factor(y, normal, source, Derivatives::kNone)};
  if (out.p.singular) {
    out.at = y + (inside - y) * kContactNudge;
    out.p = point_form_factor(out.at, normal, source, Derivatives::kNone);
  }
  return out;
}

// What a source of linear radiosity b + g.(z - c) sends to a point y on a receiver, b F + g.M
// (6c), with its rounding, at contact_free(y).
Collocation collocation(const Vec3& y, const Vec3& normal, const ConvexPolygon& source,
                        const LinearField& radiosity, const SlopePlan& plan, const Vec3& inside) {
  const auto [at, p] = contact_free(y, normal, source, inside);
  Collocation out{p.F, p.abs_error};
  if (!(norm(radiosity.g) > 0)) return out;
  // Where the moment is not known, g.M is left out of the value and counts as its error,
  // |g.M| <= |g| R_S F (the first-order bound of 6c).
  const double unknown = plan.spread * (p.F + p.abs_error);
  if (p.singular) {
    out.slope_error = unknown;
    return out;
  }
  if (plan.taylor) {
    const double ku = kernel_source_derivative(at, normal, radiosity.c, source.normal, plan.u);
    const double kv = kernel_source_derivative(at, normal, radiosity.c, source.normal, plan.v);
    out.slope_part =
        plan.gu * (plan.j[0] * ku + plan.j[1] * kv) + plan.gv * (plan.j[1] * ku + plan.j[2] * kv);
    out.slope_error = plan.error + 1e-12 * std::fabs(out.slope_part);
    return out;
  }
  const PointMoment m = point_moment(at, normal, source, radiosity.c);
  if (m.singular) {
    out.slope_error = unknown;
    return out;
  }
  out.slope_part = dot(radiosity.g, m.moment);
  out.slope_error = norm(radiosity.g) * m.abs_error;
  return out;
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
  // Per leaf, its unoccluded links' share of the error transfer, pointwise (6d with exact F):
  // each link's F at the grid points (row after row) and how far F strays from their
  // interpolant over the leaf; sup over the leaf of sum F e_B is at most the largest grid-point
  // sum plus sum iota |e_B| (the knapsack over link ranges would let every link take its
  // largest F at once).
  struct GridLink {
    ErrorItem source;  // f_min, f_max unused
    double iota;
  };
  std::vector<std::vector<GridLink>> grid_links_;
  std::vector<size_t> first_occluded_;  // per leaf: items_ from here on are occluded links
  // The error transfer into leaf k: the narrower of the knapsack over all its links and the
  // grid form for the unoccluded ones with the knapsack over the occluded ones.
  double transfer(size_t k, bool upper, std::vector<KnapsackItem>& scratch) const;
  std::vector<std::vector<double>> grid_f_;
  double grid_sum(size_t k, const SourceErrors& e, bool upper) const;
  // The leaf's direct-light grid, computed on first use (each leaf is one task: no race).
  const DirectGrid& direct_grid(int leaf, const ElementGrid& grid) const;
  std::vector<double> eb_lo_, eb_hi_;  // per element: B - l_B in [eb_lo, eb_hi]
  // Per element: the same against the leaves' fields (their bounds' extremes below it), and
  // the largest |l_leaf - l_B| over the leaves below it (0 for a leaf).
  std::vector<double> leaf_eb_lo_, leaf_eb_hi_, deviation_;
  void fit_deviations();
  // What an unoccluded link from an interior source adds for the source's fit deviation
  // instead of carrying it in the source's error, when that is smaller (+inf if not).
  double deviation_term(const PairExtent& pair, const Link& l) const;
  SourceErrors upper_errors() const { return {eb_hi_, leaf_eb_hi_}; }
  SourceErrors lower_errors() const { return {eb_lo_, leaf_eb_lo_}; }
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
    std::array<ConvexPolygon, 4> shapes;
    for (int c = 0; c < 4; ++c) {
      children[c] = b_[el_[e].first_child + c];
      shapes[c] = el_[el_[e].first_child + c].poly;
    }
    b_[e] = fit_to_children(el_[e].poly, centroid_[e], children, shapes);
  }
}

const DirectGrid& ResidualScheme::direct_grid(int leaf, const ElementGrid& grid) const {
  DirectGrid& d = (*in_.direct_grids)[leaf];
  if (d.grid == o_.grid) return d;
  const Element& e = el_[leaf];
  d.at_points.resize(grid.points.size());
  d.over_triangles.resize(grid.triangles.size());
  for (size_t i = 0; i < grid.points.size(); ++i)
    d.at_points[i] =
        in_.direct_light->estimate_at_point(grid.points[i], e.poly.normal, e.root_polygon);
  for (size_t t = 0; t < grid.triangles.size(); ++t) {
    const ConvexPolygon tri = grid_triangle(grid, static_cast<int>(t), e.poly.normal);
    d.over_triangles[t] = in_.direct_light->over_element(tri, e.root_polygon).at_points;
  }
  d.grid = o_.grid;
  return d;
}

double ResidualScheme::transfer(size_t k, bool upper, std::vector<KnapsackItem>& scratch) const {
  const SourceErrors e = upper ? upper_errors() : lower_errors();
  const std::vector<ErrorItem>& items = items_[k];
  const double all = largest_sum(items, e, upper, scratch);
  const std::span<const ErrorItem> occluded(items.data() + first_occluded_[k],
                                            items.size() - first_occluded_[k]);
  const double grid = grid_sum(k, e, upper);
  const double split = (upper ? grid : -grid) + largest_sum(occluded, e, upper, scratch);
  return std::min(all, split);
}

double ResidualScheme::grid_sum(size_t k, const SourceErrors& e, bool upper) const {
  const std::vector<GridLink>& links = grid_links_[k];
  if (links.empty()) return 0;
  const std::vector<double>& f = grid_f_[k];
  const size_t np = f.size() / links.size();
  double best = upper ? -kInf : kInf, slack = 0;
  for (size_t i = 0; i < np; ++i) {
    double sum = 0;
    for (size_t l = 0; l < links.size(); ++l) sum += f[l * np + i] * e.at(links[l].source);
    best = upper ? std::max(best, sum) : std::min(best, sum);
  }
  for (const GridLink& l : links) slack += l.iota * std::fabs(e.at(l.source));
  return upper ? best + slack : best - slack;
}

// deviation_: walk each leaf's ancestors (their fields are fixed once the estimate is).
void ResidualScheme::fit_deviations() {
  deviation_.assign(el_.size(), 0);
  for (int leaf : leaves_) {
    const ConvexPolygon& p = el_[leaf].poly;
    for (int a = el_[leaf].parent; a >= 0; a = el_[a].parent) {
      const double d =
          std::max(largest_deviation(b_[leaf], p, b_[a]), -smallest_deviation(b_[leaf], p, b_[a]));
      deviation_[a] = std::max(deviation_[a], d * (1 + 1e-12));
    }
  }
}

// With l_S the L2 projection of the leaves' fields (linear_field.h), the deviation d = l_leaf
// - l_S is orthogonal to linear functions over S, so its transfer int K d = int (K - K_lin) d
// for K_lin the kernel's Taylor polynomial in z about c_S: at most (1/2) H_S J_S max |d|, H_S
// the kernel's Hessian bound along S (6c's argument one order up). Used where that beats
// F_max max |d|, what the source's full error carries.
double ResidualScheme::deviation_term(const PairExtent& pair, const Link& l) const {
  const double d = deviation_[l.source];
  if (!(d > 0)) return kInf;
  const double term = 0.5 * source_hessian_bound(pair) * polar_[l.source] * d;
  return term < l.f_max * d ? term : kInf;
}

// Collocation at the leaves' vertices (6b), Jacobi passes from the constant scheme's estimate.
bool ResidualScheme::estimate() {
  // What each unoccluded link sends to each vertex per unit of b and of g: F and the first
  // moment M (6c), geometry only, so computed once for all passes.
  struct VertexTransfer {
    std::array<double, 4> F{};
    std::array<Vec3, 4> M{};
  };
  std::vector<std::vector<VertexTransfer>> transfers(leaves_.size());
  parallel(leaves_.size(), [&](size_t k) {
    const int leaf = leaves_[k];
    const ConvexPolygon& r = el_[leaf].poly;
    for_each_link(leaf, [&](const Link& l) {
      if (l.may_be_occluded()) return;
      const ConvexPolygon& s = el_[l.source].poly;
      VertexTransfer t;
      for (size_t v = 0; v < r.vertices.size(); ++v) {
        const auto [y, p] = contact_free(r.vertices[v], r.normal, s, centroid_[leaf]);
        t.F[v] = p.F;
        const PointMoment m = point_moment(y, r.normal, s, centroid_[l.source]);
        if (!m.singular) t.M[v] = m.moment;
      }
      evaluations_.fetch_add(static_cast<int64_t>(r.vertices.size()), std::memory_order_relaxed);
      transfers[k].push_back(t);
    });
  });
  if (stopped()) return false;
  std::vector<double> moved(leaves_.size()), scale(leaves_.size());
  std::vector<LinearField> next(leaves_.size());
  for (int pass = 0; pass < o_.max_estimate_passes; ++pass) {
    parallel(leaves_.size(), [&](size_t k) {
      const int leaf = leaves_[k];
      const ConvexPolygon& r = el_[leaf].poly;
      const size_t nv = r.vertices.size();
      std::array<double, 4> value{};
      size_t next_transfer = 0;
      for_each_link(leaf, [&](const Link& l) {
        const LinearField& b = b_[l.source];
        if (l.may_be_occluded()) {  // occluded: the link's estimate, no slope
          for (size_t v = 0; v < nv; ++v) value[v] += b.b * l.f_est;
          return;
        }
        const VertexTransfer& t = transfers[k][next_transfer++];
        for (size_t v = 0; v < nv; ++v) value[v] += b.b * t.F[v] + dot(b.g, t.M[v]);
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
  // Luminaires' direct light: its estimates at the grid points in the values, and per
  // sub-triangle its range against their interpolant (the same for every centre).
  std::vector<double> direct_hi(nt, 0), direct_lo(nt, 0);
  if (in_.direct_light && in_.direct_grids) {
    const DirectGrid& d = direct_grid(leaf, grid);
    for (size_t i = 0; i < np; ++i) value[i] += d.at_points[i];
    for (size_t t = 0; t < nt; ++t) {
      double lo = kInf, hi = -kInf;
      for (int i : grid.triangles[t]) {
        lo = std::min(lo, d.at_points[i]);
        hi = std::max(hi, d.at_points[i]);
      }
      direct_hi[t] = d.over_triangles[t].upper - lo;
      direct_lo[t] = d.over_triangles[t].lower - hi;
    }
  }
  double sigma2_max = 0;
  for (size_t t = 0; t < nt; ++t) {
    sigma2[t] = interpolation_sigma2(grid_triangle(grid, static_cast<int>(t), r.normal));
    sigma2_max = std::max(sigma2_max, sigma2[t]);
  }
  double magnitude = 0, fixed_deviation = 0;
  std::array<double, 2> ranged_width{0, 0};
  struct Ranged {
    int source;
    double f_min, f_max, b, per_f;
  };
  std::vector<Ranged> ranged;
  std::vector<double> m_at(np);
  std::vector<ErrorItem>& items = items_[k];
  items.clear();
  std::vector<GridLink>& grid_links = grid_links_[k];
  std::vector<double>& grid_f = grid_f_[k];
  grid_links.clear();
  grid_f.clear();
  for_each_link(leaf, [&](const Link& l) {
    const Element& s = el_[l.source];
    const LinearField& field = b_[l.source];
    // |g.(z - c)| over the source: what its slope adds to or takes from b.
    const double b = field.b, spread = norm(field.g) * radius_[l.source];
    magnitude += (std::fabs(b) + spread) * l.f_max;
    // An occluded link by its range [f_min, f_max] (an ErrorItem once c is chosen), with the
    // first-order moment bound of 6c per unit of F: |g . int K V (z - c)| <= spread F.
    if (l.may_be_occluded()) {
      ranged.push_back({l.source, l.f_min, l.f_max, b, spread});
      for (int c = 0; c < candidates; ++c) ranged_width[c] += l.f_max * std::fabs(b - centre[c]);
      return;
    }
    // Unoccluded: b F + g.M exactly at the grid points (6c), so the slope adds no error term of
    // its own, only to the interpolation terms below.
    const PairExtent pair = pair_extent(r, s.poly);
    const SlopePlan plan = plan_slope(pair, s.poly, field, radius_[l.source], polar_[l.source],
                                      (std::fabs(b) + spread) * l.f_max);
    double f_error = 0;
    for (size_t i = 0; i < np; ++i) {
      const Collocation p =
          collocation(grid.points[i], r.normal, s.poly, field, plan, centroid_[leaf]);
      f_at[i] = p.F;
      f_error = std::max(f_error, p.F_error);
      m_at[i] = p.slope_part;
      value[i] += b * p.F + p.slope_part;
      rounding[i] += std::fabs(b) * p.F_error + p.slope_error;
      f_sum[i] += p.F;
      f_rounding[i] += p.F_error;
    }
    evaluations_.fetch_add(static_cast<int64_t>(np), std::memory_order_relaxed);
    const double deviation = deviation_term(pair, l);
    if (deviation < kInf) fixed_deviation += deviation;
    grid_f.insert(grid_f.end(), f_at.begin(), f_at.end());
    items.push_back({l.source, l.f_min, l.f_max, 0, 0, deviation < kInf});
    grid_links.push_back({items.back(), f_error});
    double& iota = grid_links.back().iota;
    const double curvature_here = curvature_coefficient(r, s.poly, kSourceSplits);
    // Far links: one curvature bound for the whole leaf (6d), weighted by the largest |B - c|
    // over the source, unless the link's own range is narrower, as it is for near links,
    // where 1 / r^6 makes the curvature bound useless.
    if (curvature_here * sigma2_max <= l.f_max - l.f_min) {
      for (int c = 0; c < candidates; ++c)
        curvature[c] += (std::fabs(b - centre[c]) + spread) * curvature_here;
      iota += curvature_here * sigma2_max;
      return;
    }
    // Near, touching or seen edge-on: per sub-triangle the narrower of the curvature bound
    // at its own distance (where smooth) and the range of the link's transfer over it against
    // its corner values, from the range of F over it (the bounds of section 2 on the
    // sub-triangle, or the link's own range): with B - c in [w_lo, w_hi] over the source, the
    // transfer lies between w_lo F and w_hi F.
    double triangle_iota = 0;
    for (size_t t = 0; t < nt; ++t) {
      const ConvexPolygon tri = grid_triangle(grid, static_cast<int>(t), r.normal);
      double corner_lo = kInf, corner_hi = -kInf;
      for (int c : grid.triangles[t]) {
        corner_lo = std::min(corner_lo, f_at[c]);
        corner_hi = std::max(corner_hi, f_at[c]);
      }
      double lo = l.f_min, hi = l.f_max;
      const double bend = curvature_coefficient(tri, s.poly, 1) * sigma2[t];
      if (!(bend <= 0.25 * ((hi - corner_lo) - (lo - corner_hi)))) {
        const auto fb = form_factor_bounds(tri, s.poly, o_.method);
        if (fb.ok()) {
          lo = std::max(lo, fb->min);
          hi = std::min(hi, fb->max);
        }
      }
      triangle_iota =
          std::max(triangle_iota, std::min(std::max(hi - corner_lo, corner_hi - lo), bend));
      for (int c = 0; c < candidates; ++c) {
        const double w = b - centre[c], w_lo = w - spread, w_hi = w + spread;
        double value_lo = kInf, value_hi = -kInf;
        for (int i : grid.triangles[t]) {
          value_lo = std::min(value_lo, w * f_at[i] + m_at[i]);
          value_hi = std::max(value_hi, w * f_at[i] + m_at[i]);
        }
        const double bent = bend * std::max(std::fabs(w_lo), std::fabs(w_hi));
        tri_hi[c][t] += std::min(std::max(w_hi * lo, w_hi * hi) - value_lo, bent);
        tri_lo[c][t] += std::max(std::min(w_lo * lo, w_lo * hi) - value_hi, -bent);
      }
    }
    iota += triangle_iota;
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
      hi = std::max(hi, corner_hi + curvature[c] * sigma2[t] + tri_hi[c][t] + direct_hi[t]);
      lo = std::min(lo, corner_lo - curvature[c] * sigma2[t] + tri_lo[c][t] + direct_lo[t]);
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
  first_occluded_[k] = items.size();
  for (const Ranged& o : ranged) {
    items.push_back({o.source, o.f_min, o.f_max, o.b - cc + o.per_f, o.b - cc - o.per_f});
  }
  const double margin = kSumRounding * (magnitude + std::fabs(h_[leaf].b) + cc);
  residual_width_[k] = best_hi - best_lo;
  // Luminaires without their grid: H - l_H gains their direct light, enclosed by its range
  // over the leaf.
  const Range direct = in_.direct.empty() || in_.direct_light ? Range{} : in_.direct[leaf].range;
  d_hi_[k] = best_hi + fixed_deviation + margin + direct.upper;
  d_lo_[k] = best_lo - fixed_deviation - margin + direct.lower;
}

bool ResidualScheme::enclose_residuals() {
  d_lo_.assign(leaves_.size(), 0);
  d_hi_.assign(leaves_.size(), 0);
  residual_width_.assign(leaves_.size(), 0);
  items_.assign(leaves_.size(), {});
  grid_links_.assign(leaves_.size(), {});
  first_occluded_.assign(leaves_.size(), 0);
  grid_f_.assign(leaves_.size(), {});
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
    leaf_eb_hi_[e] = eb_hi_[e];
    leaf_eb_lo_[e] = eb_lo_[e];
  }
  for (int e = static_cast<int>(el_.size()) - 1; e >= 0; --e) {
    if (el_[e].leaf()) continue;
    double hi = -kInf, lo = kInf, leaf_hi = -kInf, leaf_lo = kInf;
    for (int c = el_[e].first_child; c < el_[e].first_child + 4; ++c) {
      hi = std::max(hi, largest_deviation(b_[c], el_[c].poly, b_[e]) + eb_hi_[c]);
      lo = std::min(lo, smallest_deviation(b_[c], el_[c].poly, b_[e]) + eb_lo_[c]);
      leaf_hi = std::max(leaf_hi, leaf_eb_hi_[c]);
      leaf_lo = std::min(leaf_lo, leaf_eb_lo_[c]);
    }
    leaf_eb_hi_[e] = leaf_hi;
    leaf_eb_lo_[e] = leaf_lo;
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
  leaf_eb_lo_.assign(el_.size(), 0);
  leaf_eb_hi_.assign(el_.size(), 0);
  radiosity_errors();
  double scale = 1e-300;
  for (const Element& e : el_) scale = std::max(scale, e.b_max);
  std::vector<double> moved(leaves_.size());
  for (int it = 0; it < kMaxSweeps; ++it) {
    if (stopped()) return false;
    parallel(leaves_.size(), [&](size_t k) {
      thread_local std::vector<KnapsackItem> scratch;
      const double hi = d_hi_[k] + transfer(k, true, scratch);
      const double lo = d_lo_[k] - transfer(k, false, scratch);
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
    const LinearField& field = b_[l.source];
    const double b = field.b, per_f = norm(field.g) * radius_[l.source];
    // F is exact from a point where nothing occludes, and so is the slope's part g.M (6c):
    // b F + g.M is a number, not a range.
    if (l.may_be_occluded() || l.f_max - l.f_min > 1e-9 * l.f_max) {
      r.estimate += b * l.f_est;
      items.push_back({l.source, l.f_min, l.f_max, b + per_f, b - per_f});
      continue;
    }
    double slope_part = 0, slope_error = 0;
    if (per_f > 0) {
      const PointMoment m = point_moment(x.position, x.normal, s.poly, field.c);
      if (m.singular) {
        slope_error = per_f * l.f_max;
      } else {
        slope_part = dot(field.g, m.moment);
        slope_error = norm(field.g) * m.abs_error;
      }
    }
    const double deviation = deviation_term(pair_extent(x.position, x.normal, s.poly), l);
    if (deviation < kInf) slope_error += deviation;
    r.estimate += b * l.f_est + slope_part;
    r.lower += std::min(b * l.f_min, b * l.f_max) + slope_part - slope_error;
    r.upper += std::max(b * l.f_min, b * l.f_max) + slope_part + slope_error;
    items.push_back({l.source, l.f_min, l.f_max, 0, 0, deviation < kInf});
  }
  std::vector<KnapsackItem> scratch;
  r.upper += largest_sum(items, upper_errors(), true, scratch);
  r.lower -= largest_sum(items, lower_errors(), false, scratch);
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
  out.error_width.resize(n);
  for (size_t e = 0; e < n; ++e) {
    out.slope[e] = norm(b_[e].g);
    out.error_width[e] = eb_hi_[e] - eb_lo_[e];
  }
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
  for (const auto& f : grid_f_) terms += static_cast<int64_t>(f.size() / 4);  // 8 of 32 bytes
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
  if (!estimate()) return {};
  fit_deviations();
  if (!enclose_residuals() || !sweep()) return {};
  return ranges();
}

}  // namespace

ResidualRanges residual_ranges(const ResidualInputs& in, const ResidualOptions& options) {
  return ResidualScheme(in, options).run();
}

}  // namespace luxbound

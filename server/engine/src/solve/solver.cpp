// The solve driver (MATH.md 4-5): initial links, global lower/upper bound iterations, output
// ranges, and target-driven refinement until the targets are met or the budget is spent.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <new>
#include <numeric>
#include <optional>
#include <set>
#include <tuple>

#include "absl/strings/str_cat.h"
#include "luxbound/form_factor.h"
#include "luxbound/form_factor_bounds.h"
#include "luxbound/solve.h"
#include "oneapi/tbb/parallel_for.h"
#include "oneapi/tbb/task_arena.h"
#include "src/bounds/cluster_transfer_bound.h"
#include "src/bounds/kernel_derivatives.h"
#include "src/hierarchy/cluster_tree.h"
#include "src/hierarchy/element_tree.h"
#include "src/luminaire/area_opening_check.h"
#include "src/luminaire/direct_light.h"
#include "src/solve/cluster_walk.h"
#include "src/solve/knapsack.h"
#include "src/solve/leaf_gathering.h"
#include "src/solve/link.h"
#include "src/solve/residual_scheme.h"
#include "src/visibility/element_occlusion.h"
#include "src/visibility/occluder_bvh.h"
#include "src/visibility/point_occlusion.h"
#include "src/visibility/shaft.h"

namespace luxbound {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kMaxIterations = 2000;
// A point's links are refined only when their refinable uncertainty adds up to at least this
// share of the point's range width.
constexpr double kPointShare = 0.05;
// The bound iterations stop when no bound moves by more than this fraction of the largest:
// loosely between refinement rounds, tightly for the answer. Every iterate is valid;
// stopping earlier only leaves the ranges a little wider.
constexpr double kRoundTolerance = 1e-5;
constexpr double kFinalTolerance = 1e-9;
// The residual scheme's grid per element side (MATH.md 6d's m): coarser between rounds, where
// it only decides whether to go on and where to refine.
constexpr int kRoundResidualGrid = 3;
constexpr int kFinalResidualGrid = 6;
// An element link splits its source rather than its receiver when the source's diameter is
// more than this many times the receiver's (measured on the demo office against 1, 2, 8, 16
// and the old rule, larger area: 4 gave the narrowest work-plane ranges in the same time).
constexpr double kSourceSplitRatio = 4;
// The most links reserved ahead (72 bytes of address space each, see link_initial()).
constexpr int64_t kMaxReservedLinks = int64_t{1} << 25;
// Links are computed in batches of about this many (initial links, and each round's new
// links), with cancel (and, while linking, budget) checks between them.
constexpr size_t kLinkBatch = 1024;
// Cluster walks per batch of initial links, so that cancel and budget checks stay frequent.
constexpr int kMaxWalksPerBatch = 64;

struct OutputPoint {
  std::string id;
  Vec3 position, normal;
  int grid = -1;  // index into scene.grids, or -1 for a calculation point
};

BoundMethod method_for(Criterion c) {
  switch (c) {
    case Criterion::kExhaustive:
      return BoundMethod::kExhaustive;
    case Criterion::kExhaustiveLinear:
      return BoundMethod::kLinear;
    case Criterion::kCertified:
      return BoundMethod::kCertified;
    case Criterion::kSimple:
      return BoundMethod::kSimple;
    case Criterion::kHanrahan:
    case Criterion::kLischinskiSampled:
      return BoundMethod::kLischinski;
  }
  return BoundMethod::kExhaustive;
}

// A "Vm...:" entry of /proc/self/status, in bytes; 0 where there is no such file.
int64_t proc_status_bytes(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key, 0) == 0) return std::atoll(line.c_str() + std::strlen(key)) * 1024;
  }
  return 0;
}
int64_t peak_resident_bytes() { return proc_status_bytes("VmHWM:"); }
int64_t resident_bytes() { return proc_status_bytes("VmRSS:"); }

class Solver {
 public:
  Solver(const Scene& scene, const Targets& targets, const SolveOptions& options)
      : scene_(scene),
        targets_(targets),
        options_(options),
        tree_(scene),
        method_(method_for(targets.criterion)),
        guaranteed_(targets.criterion != Criterion::kHanrahan &&
                    targets.criterion != Criterion::kLischinskiSampled),
        arena_(std::max(1, options.threads)) {}

  absl::StatusOr<SolveResult> run();

 private:
  absl::Status select_outputs();
  // Links every root receiver and calculation point to every source (CANCELLED when asked).
  absl::Status link_initial();
  std::span<const Vec3> receiver_shape(const Link& l, bool point) const;
  // With cluster linking: the walk of the source clusters from `nodes` for a receiver root
  // element (or point), leaving at most `share` of form factor in cluster links, which it
  // installs; returns the source roots to link one by one.
  std::vector<int> walk_sources(int receiver, bool point, std::span<const int> nodes, double share);
  // Opens the cluster links chosen by a refinement round; false when none was.
  bool open_cluster_links(const std::vector<std::pair<int, bool>>& chosen);
  double cluster_share(const ClusterLink& c) const {
    return c.f_max * clusters_->nodes()[c.node].b_max;
  }
  // Sets the clusters' radiosity bounds from their members' roots: (b_min, b_max) of a root.
  template <class Get>
  void update_cluster_radiosity(const Get& radiosity_of_root) {
    std::vector<double> lo(cluster_root_.size()), hi(cluster_root_.size());
    for (size_t m = 0; m < cluster_root_.size(); ++m)
      std::tie(lo[m], hi[m]) = radiosity_of_root(cluster_root_[m]);
    clusters_->set_radiosity(lo, hi);
  }
  // A link's candidate occluders from the BVH: its polygons in boxes the link's shaft may meet.
  // With SolveOptions::max_link_candidates, more of them than that (for a link that could still
  // be split) marks the link visibility_deferred and returns none.
  std::vector<int> gather_candidates(const OccluderBvh& bvh, Link& l, bool point) const;
  // Whether refinement could split `l`: its source, or an element link's receiver, is at least
  // the minimum element size.
  bool splittable(const Link& l, bool point) const;
  void compute_link(Link& l, const std::vector<int>& parent_candidates, bool point) const;
  void iterate_bounds(double tolerance);
  // The residual scheme's ranges (MATH.md 6) on the current links, intersected with the
  // constant scheme's: elements' radiosity and irradiance bounds, and the points' ranges.
  // A coarser residual grid between rounds than for the answer (MATH.md 6d's m).
  void apply_residual_scheme(int grid);
  bool residual_scheme() const {
    return targets_.scheme == Scheme::kResidual && guaranteed_ && !linking_stop_ && !clusters_;
  }
  Range point_range(size_t p) const;  // irradiance at output point p, lux
  // Luminaires (issue 15): their direct light at the output points, and over every element
  // not yet given it (elements only get appended).
  void link_luminaires();
  void update_direct();
  SolveResult results() const;
  bool meets(const Range& r) const;
  bool refine_round(const SolveResult& current);
  std::vector<double> importance(const SolveResult& current,
                                 const std::set<std::string>& unmet_points,
                                 const std::set<std::string>& unmet_grids) const;
  // A link to be replaced by four children over the children of `side`.
  struct Split {
    int index = -1;  // into point_links_ or links_
    bool point = false;
    bool split_receiver = false;
    int side = -1;
  };
  // Decide which side splits and subdivide it (sequential: the tree grows); nullopt when the
  // link cannot be split.
  std::optional<Split> plan_point_split(int index);
  // The uncertainty f_max B_max - f_min B_min of a link, split as MATH.md 5 asks: the part
  // from its form-factor range (refining the link removes it) and the part of its source's
  // radiosity range that the leaves below the source already resolve (refining towards them
  // removes it). The rest is inherited from the leaves' own gathering; importance sends
  // refinement there instead.
  struct RefinableUncertainty {
    double form_factor = 0, source = 0;
  };
  RefinableUncertainty refinable(const Link& l) const;
  // The residual scheme's share of a link that splitting its source narrows: the source
  // moment |g| m1 of MATH.md 6c (6f).
  double residual_source_share(const Link& l) const;
  // What ranks element links for splitting: their refinable uncertainty, or with Hanrahan's
  // heuristic (MATH.md 4) what the link carries, F B, not how uncertain it is.
  double split_score(const Link& l) const;
  std::optional<Split> plan_element_split(int index);
  // The children of every planned split, computed in parallel and installed in plan order, so
  // the result does not depend on the number of threads.
  void apply_splits(const std::vector<Split>& splits);
  template <typename F>
  void parallel(size_t n, const F& f) {
    arena_.execute([&] { tbb::parallel_for(size_t{0}, n, f); });
  }
  // The budget limit that `planned_links` more links would reach, if any.
  std::optional<StopReason> spent_budget(int64_t planned_links = 0) const;
  bool budget_left(int64_t planned_links = 0) const { return !spent_budget(planned_links); }
  bool time_left() const;
  bool cancelled() const { return options_.cancel && options_.cancel->load(); }

  const Scene& scene_;
  const Targets& targets_;
  const SolveOptions& options_;
  ElementTree tree_;
  BoundMethod method_;
  bool guaranteed_;
  std::vector<OutputPoint> points_;
  std::vector<int> wanted_surfaces_;
  std::vector<bool> wanted_surface_;
  std::vector<Link> links_, point_links_;
  // Cluster linking (SolveOptions::cluster_linking): the tree over the source roots (null when
  // off), each member's root element, the occluder hierarchy kept for opening cluster links,
  // and the cluster links with their per-receiver lists (indices; opened ones leave the list).
  std::unique_ptr<ClusterTree> clusters_;
  std::vector<int> cluster_root_;
  std::unique_ptr<OccluderBvh> bvh_;
  std::vector<ClusterLink> cluster_links_, cluster_point_links_;
  std::vector<std::vector<int>> cluster_links_into_, cluster_links_of_point_;
  std::vector<std::vector<int>> links_into_;      // per element, indices into links_
  std::vector<std::vector<int>> links_of_point_;  // per point, indices into point_links_
  // Receivers left without links when the budget ran out during the initial linking: each may
  // see any source, so it gathers a form factor in [0, 1] from radiosity up to the ceiling.
  std::vector<bool> unlinked_root_, unlinked_point_;
  std::optional<StopReason> linking_stop_;
  double b_ceiling_ = 0;     // sup of B over the scene, E_max / (1 - rho_max) (MATH.md 4)
  LeafGathering gathering_;  // per leaf, what it gathers through links with linear bounds
  std::vector<Range> residual_points_;         // per point, the residual scheme's range (or none)
  std::unique_ptr<DirectLight> direct_;        // null without luminaires
  std::vector<ElementDirect> element_direct_;  // per element once update_direct() ran
  std::vector<DirectGrid> direct_grids_;       // the residual scheme's, per element
  std::vector<Range> element_direct_mean_;     // the range of its mean over each element
  std::vector<Range> point_direct_;            // per output point
  // Per element, from the last residual pass (MATH.md 6f): the slope of its radiosity
  // estimate and, for leaves, the width of their residual enclosure.
  std::vector<double> residual_slope_, residual_error_width_, residual_width_;
  int64_t residual_bytes_ = 0;           // what the last residual pass held at its peak
  std::optional<SceneClosure> closure_;  // built for the residual scheme
  std::vector<double> missing_share_;    // per element, from closure_ (NaN: not yet)
  SolveStats stats_;
  // Counted from parallel link computations; copied into the stats with the results.
  mutable std::atomic<int64_t> form_factor_evaluations_{0}, shaft_tests_{0}, links_deferred_{0};
  // Resident memory measured at the start of each refinement round, and the table sizes then.
  struct MemoryMark {
    int64_t resident_bytes = 0, elements = 0, links = 0, terms_per_element = 0;
    // Candidate lists beyond the few per link that link_bytes counts, added since the
    // measurement (the initial links of large polygons carry hundreds).
    int64_t candidate_bytes = 0;
  } memory_;
  double seconds_per_link_ = 0;        // wall time per new link in the last apply_splits()
  double seconds_last_iteration_ = 0;  // wall time of the last iterate_bounds()
  tbb::task_arena arena_;
  Clock::time_point start_ = Clock::now();
};

absl::Status Solver::select_outputs() {
  const Outputs& o = targets_.outputs;
  const bool defaults = o.surfaces.empty() && o.points.empty() && o.grids.empty();
  std::map<std::string, int> point_ids, grid_ids, surface_ids;
  for (int i = 0; i < static_cast<int>(scene_.points.size()); ++i)
    point_ids[scene_.points[i].id] = i;
  for (int i = 0; i < static_cast<int>(scene_.grids.size()); ++i) grid_ids[scene_.grids[i].id] = i;
  for (int i = 0; i < static_cast<int>(scene_.surfaces.size()); ++i)
    surface_ids[scene_.surfaces[i].id] = i;
  std::vector<int> pts, grids;
  if (defaults) {
    pts.resize(scene_.points.size());
    std::iota(pts.begin(), pts.end(), 0);
    grids.resize(scene_.grids.size());
    std::iota(grids.begin(), grids.end(), 0);
    if (pts.empty() && grids.empty()) {
      wanted_surfaces_.resize(scene_.surfaces.size());
      std::iota(wanted_surfaces_.begin(), wanted_surfaces_.end(), 0);
    }
  }
  auto lookup = [](const std::map<std::string, int>& ids, const std::vector<std::string>& names,
                   const char* field, std::vector<int>& out) -> absl::Status {
    for (size_t i = 0; i < names.size(); ++i) {
      auto it = ids.find(names[i]);
      if (it == ids.end()) {
        return absl::InvalidArgumentError(
            absl::StrCat("targets.outputs.", field, "[", i, "]: no such id \"", names[i], "\""));
      }
      out.push_back(it->second);
    }
    return absl::OkStatus();
  };
  if (auto s = lookup(point_ids, o.points, "points", pts); !s.ok()) return s;
  if (auto s = lookup(grid_ids, o.grids, "grids", grids); !s.ok()) return s;
  if (auto s = lookup(surface_ids, o.surfaces, "surfaces", wanted_surfaces_); !s.ok()) return s;
  for (int p : pts) {
    const CalculationPoint& c = scene_.points[p];
    points_.push_back({c.id, c.position, c.normal, -1});
  }
  for (int g : grids) {
    const CalculationGrid& grid = scene_.grids[g];
    for (int j = 0; j < grid.count_v; ++j) {
      for (int i = 0; i < grid.count_u; ++i) {
        const Vec3 p = grid.origin + grid.edge_u * ((i + 0.5) / grid.count_u) +
                       grid.edge_v * ((j + 0.5) / grid.count_v);
        points_.push_back({absl::StrCat(grid.id, "[", i, ",", j, "]"), p, grid.normal, g});
      }
    }
  }
  wanted_surface_.assign(scene_.surfaces.size(), false);
  for (int s : wanted_surfaces_) wanted_surface_[s] = true;
  return absl::OkStatus();
}

void Solver::compute_link(Link& l, const std::vector<int>& parent_candidates, bool point) const {
  const Element& src = tree_.elements()[l.source];
  const std::span<const Vec3> shape = receiver_shape(l, point);
  const int receiver_polygon = point ? -1 : tree_.elements()[l.receiver].root_polygon;
  for (int o : parent_candidates) {
    const Element& occ = tree_.elements()[o];
    if (occ.root_polygon == src.root_polygon || occ.root_polygon == receiver_polygon) continue;
    shaft_tests_.fetch_add(1, std::memory_order_relaxed);
    if (!separated_from_shaft(shape, src.poly.vertices, occ.poly.vertices, occ.poly.normal)) {
      l.candidates.push_back(o);
    }
  }
  form_factor_evaluations_.fetch_add(1, std::memory_order_relaxed);
  if (point) {
    const Vec3& at = points_[l.receiver].position;
    const PointFormFactor f =
        point_form_factor(at, points_[l.receiver].normal, src.poly, Derivatives::kNone);
    if (f.singular) {
      l.f_min = 0;
      l.f_max = 1;
      l.f_est = f.F;
      return;
    }
    if (l.visibility_deferred) {  // anything from hidden to wholly visible
      l.f_min = 0;
      l.f_max = f.F + f.abs_error;
      l.f_est = f.F / 2;
      return;
    }
    // From a point, each candidate's shadow on the source is exact (point_occlusion.h).
    std::vector<std::pair<int, const ConvexPolygon*>> occluders;
    for (int o : l.candidates) occluders.push_back({o, &tree_.elements()[o].poly});
    const PointVisibility v =
        point_visibility(at, points_[l.receiver].normal, src.poly, f.F, f.abs_error, occluders);
    l.f_min = v.f_min;
    l.f_max = v.f_max;
    l.f_est = l.candidates.empty() ? f.F : (v.f_min + v.f_max) / 2;
    l.candidates = v.blocking;
    return;
  }
  const Element& r = tree_.elements()[l.receiver];
  // Projections from the receiver's vertices drop occluders that hide nothing and find
  // sources hidden from the whole receiver (element_occlusion.h).
  std::vector<int> blocking;
  std::vector<std::vector<Vec3>> penumbras, umbras;
  bool unknown = false;
  for (int o : l.candidates) {
    std::vector<Vec3> penumbra, umbra;
    const ElementShadow shadow =
        element_shadow(r.poly, src.poly, tree_.elements()[o].poly, &penumbra, &umbra);
    if (shadow == ElementShadow::kFull) {
      l.f_min = l.f_max = l.f_est = 0;
      l.candidates.clear();
      return;
    }
    if (shadow == ElementShadow::kNone) continue;
    blocking.push_back(o);
    if (shadow == ElementShadow::kUnknown) unknown = true;
    if (shadow == ElementShadow::kPartial) {
      penumbras.push_back(std::move(penumbra));
      if (!umbra.empty()) umbras.push_back(std::move(umbra));
    }
  }
  l.candidates = std::move(blocking);
  const auto b = form_factor_bounds(r.poly, src.poly, method_);
  l.f_min = b.ok() ? b->min : 0;
  l.f_max = b.ok() ? b->max : 1;
  l.f_est = std::clamp(point_form_factor(r.centre, r.poly.normal, src.poly, Derivatives::kNone).F,
                       l.f_min, l.f_max);
  if (b.ok() && b->linear_error) {
    l.linear = std::make_unique<const FormFactorBounds>(*b);
    l.linear_lower = !l.may_be_occluded();
  }
  if (l.visibility_deferred) {
    l.f_min = 0;
    l.f_est /= 2;
    return;
  }
  if (!l.candidates.empty()) {
    // Possibly partly hidden (MATH.md 3): the upper bound from the maximal emitter, the
    // source without what every receiver point has in umbra; the lower bound from the
    // minimal emitter, visible from every receiver point, when every blocker's penumbra is
    // known.
    if (const auto outer = maximal_emitter(src.poly, umbras)) {
      const auto bo = form_factor_bounds(r.poly, *outer, method_);
      if (bo.ok()) l.f_max = std::min(l.f_max, bo->max);
    }
    l.f_min = 0;
    if (!unknown) {
      if (const auto inner = minimal_emitter(src.poly, penumbras)) {
        const auto bi = form_factor_bounds(r.poly, *inner, method_);
        if (bi.ok()) l.f_min = std::min(bi->min, l.f_max);
      }
    }
    l.f_est = (l.f_min + std::clamp(l.f_est, l.f_min, l.f_max)) / 2;
  }
}

std::span<const Vec3> Solver::receiver_shape(const Link& l, bool point) const {
  if (point) return std::span<const Vec3>(&points_[l.receiver].position, 1);
  return tree_.elements()[l.receiver].poly.vertices;
}

bool Solver::splittable(const Link& l, bool point) const {
  const auto& el = tree_.elements();
  const double min_size = options_.min_element_size_m;
  return el[l.source].poly.diameter >= min_size ||
         (!point && el[l.receiver].poly.diameter >= min_size);
}

std::vector<int> Solver::gather_candidates(const OccluderBvh& bvh, Link& l, bool point) const {
  if (options_.test_every_occluder) return bvh.ids();
  std::vector<int> out;
  int64_t box_tests = 0;
  const size_t limit = options_.max_link_candidates >= 0 && splittable(l, point)
                           ? static_cast<size_t>(options_.max_link_candidates)
                           : SIZE_MAX;
  l.visibility_deferred = !bvh.gather(
      ShaftAxes(receiver_shape(l, point), tree_.elements()[l.source].poly.vertices), out,
      box_tests, limit);
  shaft_tests_.fetch_add(box_tests, std::memory_order_relaxed);
  if (l.visibility_deferred) links_deferred_.fetch_add(1, std::memory_order_relaxed);
  return out;
}

std::vector<int> Solver::walk_sources(int receiver, bool point, std::span<const int> nodes,
                                      double share) {
  const auto& el = tree_.elements();
  // Visible bounds: every source is a normal surface, so the members block light themselves.
  std::function<double(const ClusterNode&)> bound;
  if (point) {
    const Vec3 x = points_[receiver].position, n = points_[receiver].normal;
    bound = [x, n](const ClusterNode& c) {
      const ClusterTransferBound b = point_cluster_transfer_bound(x, n, SourceCluster::of(c));
      return b.separated ? b.visible : -1.0;
    };
  } else {
    const ClusterReceiver region = ClusterReceiver::polygon(el[receiver].poly);
    bound = [region](const ClusterNode& c) {
      const ClusterTransferBound b = cluster_transfer_bound(region, SourceCluster::of(c));
      return b.separated ? b.visible : -1.0;
    };
  }
  const ClusterWalk walk = walk_clusters(*clusters_, nodes, share, bound);
  auto& table = point ? cluster_point_links_ : cluster_links_;
  auto& lists = point ? cluster_links_of_point_ : cluster_links_into_;
  for (const auto& [node, f_max] : walk.clusters) {
    lists[receiver].push_back(static_cast<int>(table.size()));
    table.push_back({receiver, node, f_max});
  }
  std::vector<int> out;
  for (int m : walk.members) out.push_back(cluster_root_[m]);
  std::sort(out.begin(), out.end());
  return out;
}

bool Solver::open_cluster_links(const std::vector<std::pair<int, bool>>& chosen) {
  auto& el = tree_.elements();
  // Walk below each chosen link (sequentially: the walks install their cluster links, which
  // only add to what a receiver gathers until the opened link leaves its list below).
  std::vector<Link> batch;
  std::vector<char> batch_point;
  std::vector<std::pair<int, bool>> opened;
  for (const auto& [index, point] : chosen) {
    if (!budget_left(static_cast<int64_t>(batch.size()))) break;
    const ClusterLink c = point ? cluster_point_links_[index] : cluster_links_[index];
    const int top = c.node;
    for (int s : walk_sources(c.receiver, point, std::span<const int>(&top, 1),
                              options_.cluster_opened_share * c.f_max)) {
      if (point || el[c.receiver].root_polygon != el[s].root_polygon) {
        batch.push_back(Link::between(c.receiver, s));
        batch_point.push_back(point);
      }
    }
    opened.push_back({index, point});
  }
  if (opened.empty()) return false;
  stats_.cluster_links_opened += static_cast<int64_t>(opened.size());
  for (size_t first = 0; first < batch.size(); first += kLinkBatch) {
    if (cancelled()) return true;  // the opened links are still listed: ranges stay valid
    const size_t count = std::min(kLinkBatch, batch.size() - first);
    parallel(count, [&](size_t k) {
      Link& l = batch[first + k];
      compute_link(l, gather_candidates(*bvh_, l, batch_point[first + k]), batch_point[first + k]);
    });
  }
  // Only now, with their replacements computed, do the opened links leave their lists.
  for (const auto& [index, point] : opened) {
    const ClusterLink& c = point ? cluster_point_links_[index] : cluster_links_[index];
    auto& list = point ? cluster_links_of_point_[c.receiver] : cluster_links_into_[c.receiver];
    list.erase(std::remove(list.begin(), list.end(), index), list.end());
  }
  links_into_.resize(el.size());
  for (size_t i = 0; i < batch.size(); ++i) {
    Link& l = batch[i];
    if (l.f_max <= 0) continue;
    if (batch_point[i]) {
      links_of_point_[l.receiver].push_back(static_cast<int>(point_links_.size()));
      point_links_.push_back(std::move(l));
    } else {
      gathering_.mark_changed(l.receiver);
      links_into_[l.receiver].push_back(static_cast<int>(links_.size()));
      links_.push_back(std::move(l));
    }
  }
  return true;
}

absl::Status Solver::link_initial() {
  auto& el = tree_.elements();
  std::vector<std::pair<int, const ConvexPolygon*>> occluding;
  for (int r : tree_.roots())
    if (el[r].is_occluder) occluding.push_back({r, &el[r].poly});
  bvh_ = std::make_unique<OccluderBvh>(occluding);
  const OccluderBvh& bvh = *bvh_;
  links_into_.assign(el.size(), {});
  links_of_point_.assign(points_.size(), {});
  unlinked_root_.assign(el.size(), false);
  unlinked_point_.assign(points_.size(), false);
  memory_ = {resident_bytes(), static_cast<int64_t>(el.size()), 0, 0, 0};
  // Room for every link the budget allows, in address space only (pages are touched as links
  // arrive): growing by reallocation moved each link about twice and cost a tenth of the solve.
  // Where the system refuses that much address space, the table grows as before.
  const Budget& b = targets_.budget;
  try {
    links_.reserve(static_cast<size_t>(std::clamp<int64_t>(
        std::min<int64_t>(b.max_links, b.max_memory_bytes / static_cast<int64_t>(sizeof(Link))), 0,
        kMaxReservedLinks)));
  } catch (const std::bad_alloc&) {
  }
  std::vector<int> sources, receivers;
  for (int r : tree_.roots()) {
    if (el[r].is_source) sources.push_back(r);
    if (el[r].is_source || wanted_surface_[el[r].surface]) receivers.push_back(r);
  }
  // The residual scheme does not see cluster links (MATH.md 6 has no cluster terms yet).
  if (options_.cluster_linking && targets_.scheme != Scheme::kResidual && !sources.empty()) {
    std::vector<const ConvexPolygon*> polygons;
    for (int s : sources) polygons.push_back(&el[s].poly);
    clusters_ = std::make_unique<ClusterTree>(polygons);
    cluster_root_ = sources;
    cluster_links_into_.assign(el.size(), {});
    cluster_links_of_point_.assign(points_.size(), {});
  }
  // Each receiver with all of its sources, in batches of kLinkBatch links. Before each batch
  // the cancel flag and the budget (its links at the last batch's rate) are checked; once the
  // budget is spent the receivers left, and the one cut off, keep valid ranges through
  // unlinked_root_ / unlinked_point_, and the solve stops at its first round.
  auto link_all = [&](size_t count, bool point, const auto& receiver_of,
                      std::vector<bool>& unlinked, std::vector<Link>& table,
                      std::vector<std::vector<int>>& lists) -> absl::Status {
    if (sources.empty()) return absl::OkStatus();
    // Each receiver's sources: all of them, or with clusters those its walk leaves to link one
    // by one (the walk installs its cluster links), walked once when the batches reach it.
    int walked_receiver = -1;
    std::vector<int> walked;
    int walks = 0;  // in the batch being filled: at most kMaxWalksPerBatch between checks
    auto sources_for = [&](size_t k) -> const std::vector<int>& {
      if (!clusters_) return sources;
      if (static_cast<int>(k) != walked_receiver) {
        walked_receiver = static_cast<int>(k);
        const int top = 0;
        walked = walk_sources(receiver_of(k), point, std::span<const int>(&top, 1),
                              options_.cluster_initial_share);
        ++walks;
      }
      return walked;
    };
    std::vector<Link> batch;
    // The next (receiver, source) pair to link; a large receiver spans several batches.
    size_t next = 0, next_source = 0;
    while (next < count) {
      if (linking_stop_) {
        for (; next < count; ++next) unlinked[receiver_of(next)] = true;
        break;
      }
      batch.clear();
      walks = 0;
      size_t end = next, end_source = next_source;
      while (end < count && batch.size() < kLinkBatch && walks < kMaxWalksPerBatch) {
        const std::vector<int>& list = sources_for(end);
        if (end_source >= list.size()) {  // a receiver its clusters cover entirely
          end_source = 0;
          ++end;
          continue;
        }
        const int r = receiver_of(end);
        const int s = list[end_source];
        if (point || el[r].root_polygon != el[s].root_polygon) batch.push_back(Link::between(r, s));
        if (++end_source == list.size()) {
          end_source = 0;
          ++end;
        }
      }
      if (cancelled()) return absl::CancelledError("solve cancelled");
      // A receiver cut off here keeps its links so far and gathers the rest as "anything".
      if ((linking_stop_ = spent_budget(static_cast<int64_t>(batch.size())))) continue;
      const auto t0 = Clock::now();
      parallel(batch.size(), [&](size_t i) {
        compute_link(batch[i], gather_candidates(bvh, batch[i], point), point);
      });
      if (!batch.empty()) {
        seconds_per_link_ = std::chrono::duration<double>(Clock::now() - t0).count() /
                            static_cast<double>(batch.size());
      }
      for (Link& l : batch) {
        if (l.f_max <= 0) continue;
        memory_.candidate_bytes +=
            static_cast<int64_t>(sizeof(int) * (std::max<size_t>(l.candidates.capacity(), 5) - 5));
        lists[l.receiver].push_back(static_cast<int>(table.size()));
        table.push_back(std::move(l));
      }
      next = end;
      next_source = end_source;
    }
    return absl::OkStatus();
  };
  if (auto s = link_all(
          receivers.size(), false, [&](size_t k) { return receivers[k]; }, unlinked_root_, links_,
          links_into_);
      !s.ok()) {
    return s;
  }
  return link_all(
      points_.size(), true, [](size_t k) { return static_cast<int>(k); }, unlinked_point_,
      point_links_, links_of_point_);
}

void Solver::iterate_bounds(double tolerance) {
  update_direct();
  auto& el = tree_.elements();
  const auto t0 = Clock::now();
  const double b_ceiling = b_ceiling_;
  // Only linear bounds make gather terms; the update would still walk every leaf's links.
  if (method_ == BoundMethod::kLinear) gathering_.update(tree_, links_, links_into_, arena_);
  std::vector<int> leaves;
  for (int i = 0; i < static_cast<int>(el.size()); ++i)
    if (el[i].leaf()) leaves.push_back(i);
  // Leaves below a root left unlinked (budget spent while linking): see unlinked_root_.
  std::vector<char> unlinked(leaves.size(), 0);
  if (linking_stop_) {
    for (size_t k = 0; k < leaves.size(); ++k) {
      int root = leaves[k];
      while (el[root].parent >= 0) root = el[root].parent;
      unlinked[k] = unlinked_root_[root];
    }
  }
  const KnapsackItem anything{b_ceiling, 0, 1};
  // Interior elements in child-before-parent order for the pulls.
  std::vector<int> interior;
  for (int i = static_cast<int>(el.size()) - 1; i >= 0; --i)
    if (!el[i].leaf()) interior.push_back(i);
  auto pull = [&] {
    for (int i : interior) {
      Element& e = el[i];
      double lo = std::numeric_limits<double>::infinity(), hi = 0, est = 0, width = 0, area = 0;
      for (int c = e.first_child; c < e.first_child + 4; ++c) {
        lo = std::min(lo, el[c].b_min);
        hi = std::max(hi, el[c].b_max);
        est += el[c].b_est * el[c].poly.area;
        width += el[c].b_leaf_width * el[c].poly.area;
        area += el[c].poly.area;
      }
      e.b_min = lo;
      e.b_max = hi;
      e.b_est = est / area;
      e.b_leaf_width = width / area;
    }
  };
  for (Element& e : el) {  // first pass, or elements new since the last round
    const Surface& s = scene_.surfaces[e.surface];
    const double emit = s.role == SurfaceRole::kNormal ? s.exitance_lm_per_m2 : 0;
    e.b_min = std::max(e.b_min, emit);
    if (e.b_max <= 0 || e.b_max > emit + s.reflectance * b_ceiling)
      e.b_max = emit + s.reflectance * b_ceiling;
  }
  // What the sweeps read, over and over, packed tight: each element's links without linear
  // bounds in one block (links_ is large and scattered), and the previous iterate's radiosity.
  struct ConstantGather {
    int source;
    double f_min, f_max, f_est;
  };
  std::vector<size_t> first_gather(el.size() + 1, 0);
  for (size_t i = 0; i < el.size(); ++i) {
    size_t count = 0;
    for (int li : links_into_[i]) count += !links_[li].linear;
    first_gather[i + 1] = first_gather[i] + count;
  }
  std::vector<ConstantGather> gathers(first_gather.back());
  parallel(el.size(), [&](size_t i) {
    size_t at = first_gather[i];
    for (int li : links_into_[i]) {
      const Link& l = links_[li];
      if (!l.linear) gathers[at++] = {l.source, l.f_min, l.f_max, l.f_est};
    }
  });
  struct Radiosity {
    double b_min, b_max, b_est;
  };
  std::vector<Radiosity> radiosity(el.size());
  auto snapshot = [&] {
    parallel(el.size(), [&](size_t i) { radiosity[i] = {el[i].b_min, el[i].b_max, el[i].b_est}; });
    if (clusters_) {
      update_cluster_radiosity([&](int root) {
        return std::pair{radiosity[root].b_min, radiosity[root].b_max};
      });
    }
  };
  snapshot();
  // Jacobi sweeps: every leaf gathers from the previous iterate, so the order of the leaves,
  // and with it the number of threads, cannot change the result.
  struct Next {
    double h_min, h_max, h_est, h_mean_min, h_mean_max, b_min, b_max, b_est;
  };
  std::vector<Next> next(leaves.size());
  std::vector<double> moved(leaves.size());  // how far each leaf's bounds moved in a sweep
  // Per leaf, the dual knapsack threshold, exact at the first sweep.
  std::vector<double> threshold(leaves.size(), 0);
  for (int it = 0; it < kMaxIterations; ++it) {
    parallel(leaves.size(), [&](size_t k) {
      const Element& e = el[leaves[k]];
      const Surface& s = scene_.surfaces[e.surface];
      const size_t nv = e.poly.vertices.size();
      // Links into the leaf and its ancestors, walked rather than listed per leaf (a link high
      // up serves every leaf below it), with one range for the whole receiver; those with
      // linear bounds through the leaf's own terms, affine over the leaf.
      auto visit = [&](const auto& constant, const auto& affine) {
        for (int a = leaves[k]; a >= 0; a = el[a].parent) {
          for (size_t g = first_gather[a]; g < first_gather[a + 1]; ++g) {
            const ConstantGather& l = gathers[g];
            constant(radiosity[l.source], l.f_min, l.f_max, l.f_est);
          }
          // Cluster links: F in [0, f_max] from radiosity up to the members' ceiling; they
          // leave the estimate out.
          if (static_cast<size_t>(a) < cluster_links_into_.size()) {
            for (int ci : cluster_links_into_[a]) {
              const ClusterLink& c = cluster_links_[ci];
              const ClusterNode& node = clusters_->nodes()[c.node];
              constant(Radiosity{node.b_min, node.b_max, 0}, 0, c.f_max, 0);
            }
          }
        }
        for (const GatherTerm& t : gathering_.terms(leaves[k])) affine(radiosity[t.source], t);
      };
      // The upper sum is the knapsack's Lagrangian dual at a threshold found exactly at the
      // first sweep (on the terms' means over the leaf); the dual holds for any threshold and
      // is affine in the terms, so its largest value over the leaf is at a vertex.
      if (it == 0) {
        thread_local std::vector<KnapsackItem> items;
        items.clear();
        visit(
            [&](const Radiosity& src, double f_min, double f_max, double) {
              items.push_back({src.b_max, f_min, f_max});
            },
            [&](const Radiosity& src, const GatherTerm& t) {
              double lo = 0, hi = 0;
              for (size_t v = 0; v < nv; ++v) {
                lo += t.lower[v] / static_cast<double>(nv);
                hi += t.upper[v] / static_cast<double>(nv);
              }
              items.push_back({src.b_max, lo, hi});
            });
        if (unlinked[k]) items.push_back(anything);
        threshold[k] = knapsack_upper(items).threshold;
      }
      const double lambda = threshold[k];
      double h_est = 0, lower = 0, dual = lambda;
      if (unlinked[k]) dual += knapsack_dual_term(anything, lambda);
      std::array<double, 4> lower_at{}, dual_at{};
      visit(
          [&](const Radiosity& src, double f_min, double f_max, double f_est) {
            lower += f_min * src.b_min;
            h_est += f_est * src.b_est;
            dual += knapsack_dual_term({src.b_max, f_min, f_max}, lambda);
          },
          [&](const Radiosity& src, const GatherTerm& t) {
            h_est += t.f_est * src.b_est;
            const double excess = src.b_max - lambda;
            const auto& f = excess > 0 ? t.upper : t.lower;
            for (size_t v = 0; v < nv; ++v) {
              lower_at[v] += t.lower[v] * src.b_min;
              dual_at[v] += f[v] * excess;
            }
          });
      const double h_min =
          std::max(0.0, lower + *std::min_element(lower_at.begin(), lower_at.begin() + nv));
      const double h_max = dual + *std::max_element(dual_at.begin(), dual_at.begin() + nv);
      Next& n = next[k];
      // Luminaires' direct light, which no link carries.
      const Range direct = direct_ ? element_direct_[leaves[k]].range : Range{};
      const Range mean = direct_ ? element_direct_mean_[leaves[k]] : Range{};
      n.h_min = h_min + direct.lower;
      n.h_max = std::max(h_min, h_max) + direct.upper;
      n.h_mean_min = h_min + mean.lower;
      n.h_mean_max = std::max(h_min, h_max) + mean.upper;
      n.h_est = std::clamp(h_est + mean.estimate, n.h_mean_min, n.h_mean_max);
      n.b_min = e.b_min;
      n.b_max = e.b_max;
      n.b_est = e.b_est;
      if (s.role != SurfaceRole::kNormal) return;
      const double emit = s.exitance_lm_per_m2;
      // Lower bounds only grow and upper bounds only shrink: each iterate stays valid.
      n.b_min = std::max(e.b_min, emit + s.reflectance * n.h_min);
      n.b_max = std::max(n.b_min, std::min(e.b_max, emit + s.reflectance * n.h_max));
      n.b_est = std::clamp(emit + s.reflectance * n.h_est, n.b_min, n.b_max);
    });
    parallel(leaves.size(), [&](size_t k) {
      Element& e = el[leaves[k]];
      const Next& n = next[k];
      moved[k] = std::max(n.b_min - e.b_min, e.b_max - n.b_max);
      e.h_min = n.h_min;
      e.h_max = n.h_max;
      e.h_est = n.h_est;
      e.h_mean_min = n.h_mean_min;
      e.h_mean_max = n.h_mean_max;
      e.b_min = n.b_min;
      e.b_max = n.b_max;
      e.b_est = n.b_est;
      e.b_leaf_width = n.b_max - n.b_min;
    });
    double change = 0, scale = 1e-300;
    for (size_t k = 0; k < leaves.size(); ++k) {
      change = std::max(change, moved[k]);
      scale = std::max(scale, next[k].b_max);
    }
    pull();
    snapshot();
    if (change <= tolerance * scale || !time_left() || cancelled()) break;
  }
  seconds_last_iteration_ = std::chrono::duration<double>(Clock::now() - t0).count();
  stats_.seconds_iterate += seconds_last_iteration_;
}

void Solver::apply_residual_scheme(int grid) {
  const auto t0 = Clock::now();
  auto& el = tree_.elements();
  std::vector<ResidualPoint> points;
  for (const OutputPoint& p : points_) points.push_back({p.position, p.normal});
  ResidualOptions o;
  o.method = method_;
  o.grid = grid;
  o.arena = &arena_;
  o.stop = [this] { return cancelled() || !time_left(); };
  if (!closure_) closure_.emplace(scene_, method_);
  missing_share_.resize(el.size(), std::numeric_limits<double>::quiet_NaN());
  direct_grids_.resize(el.size());
  const ResidualRanges r =
      residual_ranges({scene_, el, links_, links_into_, point_links_, links_of_point_, points,
                       &*closure_, &missing_share_, element_direct_, direct_.get(), &direct_grids_},
                      o);
  form_factor_evaluations_.fetch_add(r.form_factor_evaluations, std::memory_order_relaxed);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  seconds_last_iteration_ += seconds;
  stats_.seconds_iterate += seconds;
  if (!r.complete) return;  // stopped: the constant scheme's ranges stand alone
  // Each side only tightens, and never past the other: both ranges hold.
  auto tighten = [](double& lo, double& hi, const Range& q) {
    lo = std::max(lo, std::min(q.lower, hi));
    hi = std::max(lo, std::min(hi, q.upper));
  };
  for (size_t e = 0; e < el.size(); ++e) {
    Element& x = el[e];
    tighten(x.b_min, x.b_max, r.radiosity[e]);
    x.b_est = std::clamp(r.radiosity[e].estimate, x.b_min, x.b_max);
    if (!x.leaf()) continue;
    tighten(x.h_min, x.h_max, r.irradiance[e]);
    x.h_mean_min = std::max(x.h_mean_min, x.h_min);
    x.h_mean_max = std::min(x.h_mean_max, x.h_max);
    tighten(x.h_mean_min, x.h_mean_max, r.mean_irradiance[e]);
    x.h_est = std::clamp(r.mean_irradiance[e].estimate, x.h_mean_min, x.h_mean_max);
    x.b_leaf_width = x.b_max - x.b_min;
  }
  residual_points_ = r.points;
  residual_bytes_ = r.peak_bytes;
  residual_slope_ = r.slope;
  residual_error_width_ = r.error_width;
  residual_width_ = r.residual_width;
}

// What splitting a link's source would narrow in the residual scheme (6f): the part of the
// source's radiosity error that its children do not have (how far B is from one linear field
// across it), and for an occluded link the first-order moment of 6c, which halves with the
// source's size (unoccluded links carry the slope exactly).
double Solver::residual_source_share(const Link& l) const {
  if (static_cast<size_t>(l.source) >= residual_slope_.size()) return 0;
  const auto& el = tree_.elements();
  const Element& s = el[l.source];
  double share = 0;
  // (Children made since the last residual pass have no error width yet.)
  if (!s.leaf() && static_cast<size_t>(s.first_child + 3) < residual_error_width_.size()) {
    double children = 0;
    for (int c = s.first_child; c < s.first_child + 4; ++c)
      children = std::max(children, residual_error_width_[c]);
    share += l.f_max * std::max(0.0, residual_error_width_[l.source] - children);
  }
  if (l.may_be_occluded()) {
    double radius = 0;
    for (const Vec3& v : s.poly.vertices) radius = std::max(radius, norm(v - s.centre));
    share += residual_slope_[l.source] * l.f_max * radius;
  }
  return share;
}

bool Solver::meets(const Range& r) const { return meets_targets(r, targets_); }

Range ratio_range(const Range& num, const Range& den) {
  Range r;
  r.lower = den.upper > 0 ? num.lower / den.upper : 0;
  r.upper = den.lower > 0 ? num.upper / den.lower : 1;
  r.upper = std::min(r.upper, 1.0);  // E_min <= E_avg
  r.estimate = den.estimate > 0 ? std::clamp(num.estimate / den.estimate, r.lower, r.upper) : 0;
  return r;
}

Range Solver::point_range(size_t p) const {
  const auto& el = tree_.elements();
  std::vector<KnapsackItem> items;
  Range r;
  for (int li : links_of_point_[p]) {
    const Link& l = point_links_[li];
    const Element& s = el[l.source];
    r.lower += l.f_min * s.b_min;
    r.estimate += l.f_est * s.b_est;
    items.push_back({s.b_max, l.f_min, l.f_max});
  }
  if (p < cluster_links_of_point_.size()) {
    for (int ci : cluster_links_of_point_[p]) {
      const ClusterLink& c = cluster_point_links_[ci];
      items.push_back({clusters_->nodes()[c.node].b_max, 0, c.f_max});
    }
  }
  if (unlinked_point_[p]) items.push_back({b_ceiling_, 0, 1});  // it may see any source
  r.upper = std::max(r.lower, knapsack_upper(items).value);
  if (p < residual_points_.size()) {  // both ranges hold: so does their intersection
    const Range& q = residual_points_[p];
    r.lower = std::max(r.lower, q.lower);
    r.upper = std::max(r.lower, std::min(r.upper, q.upper));
    r.estimate = q.estimate;
  }
  if (direct_) {  // both schemes' ranges leave out the luminaires' direct light
    r.lower += point_direct_[p].lower;
    r.upper += point_direct_[p].upper;
    r.estimate += point_direct_[p].estimate;
  }
  r.estimate = std::clamp(r.estimate, r.lower, r.upper);
  return r;
}

void Solver::link_luminaires() {
  if (scene_.luminaires.empty()) return;
  std::vector<std::pair<int, ConvexPolygon>> occluders;
  for (int r : tree_.roots()) {
    const Element& e = tree_.elements()[r];
    if (e.is_occluder) occluders.push_back({e.root_polygon, e.poly});
  }
  direct_ = std::make_unique<DirectLight>(scene_, std::move(occluders));
  point_direct_.resize(points_.size());
  parallel(points_.size(), [&](size_t p) {
    point_direct_[p] = direct_->at_point(points_[p].position, points_[p].normal);
  });
  update_direct();
}

void Solver::update_direct() {
  if (!direct_) return;
  const auto& el = tree_.elements();
  const size_t first = element_direct_.size();
  element_direct_.resize(el.size());
  element_direct_mean_.resize(el.size());
  parallel(el.size() - first, [&](size_t k) {
    const Element& e = el[first + k];
    ElementDirect& d = element_direct_[first + k];
    const DirectLight::ElementRanges r = direct_->over_element(e.poly, e.root_polygon);
    d.range = r.at_points;
    element_direct_mean_[first + k] = r.mean;
    for (size_t v = 0; v < e.poly.vertices.size() && v < 4; ++v)
      d.at_vertex[v] =
          direct_->estimate_at_point(e.poly.vertices[v], e.poly.normal, e.root_polygon);
  });
}

SolveResult Solver::results() const {
  const auto& el = tree_.elements();
  SolveResult out;
  std::vector<Range> point_ranges(points_.size());
  for (size_t p = 0; p < points_.size(); ++p) point_ranges[p] = point_range(p);
  // A range valid over a part (a leaf or a grid cell), the range of its mean, its area.
  struct Part {
    Range range, mean;
    double area;
  };
  auto summarize = [&](const std::vector<Part>& parts, Range& e_min, Range& e_avg, Range& e_max,
                       Range& u0) {
    double area = 0;
    e_min = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity()};
    e_max = {0, 0, 0};
    e_avg = {0, 0, 0};
    for (const auto& [r, mean, a] : parts) {
      e_min = {std::min(e_min.lower, r.lower), std::min(e_min.upper, r.upper),
               std::min(e_min.estimate, r.estimate)};
      e_max = {std::max(e_max.lower, r.lower), std::max(e_max.upper, r.upper),
               std::max(e_max.estimate, r.estimate)};
      e_avg = {e_avg.lower + a * mean.lower, e_avg.upper + a * mean.upper,
               e_avg.estimate + a * mean.estimate};
      area += a;
    }
    if (parts.empty()) e_min = {0, 0, 0};
    if (area > 0) e_avg = {e_avg.lower / area, e_avg.upper / area, e_avg.estimate / area};
    u0 = ratio_range(e_min, e_avg);
  };
  bool all_met = true;
  for (size_t p = 0; p < points_.size(); ++p) {
    if (points_[p].grid >= 0) continue;
    const bool met = meets(point_ranges[p]);
    all_met &= met;
    out.points.push_back({points_[p].id, point_ranges[p], met, guaranteed_});
  }
  std::map<int, GridResult> grids;
  std::map<int, std::vector<Part>> grid_parts;
  for (size_t p = 0; p < points_.size(); ++p) {
    if (points_[p].grid < 0) continue;
    grids[points_[p].grid].cells.push_back(point_ranges[p]);
    grid_parts[points_[p].grid].push_back({point_ranges[p], point_ranges[p], 1.0});
  }
  for (auto& [g, gr] : grids) {
    gr.id = scene_.grids[g].id;
    gr.count_u = scene_.grids[g].count_u;
    gr.count_v = scene_.grids[g].count_v;
    summarize(grid_parts[g], gr.e_min_lux, gr.e_avg_lux, gr.e_max_lux, gr.uniformity);
    gr.target_met =
        std::all_of(gr.cells.begin(), gr.cells.end(), [&](const Range& r) { return meets(r); });
    all_met &= gr.target_met;
    out.grids.push_back(std::move(gr));
  }
  // Requested surfaces, and the others that take part in the light transport (their leaves
  // are iterated, so their ranges hold too): reported, but only requested ones are targets.
  const size_t surface_count = scene_.surfaces.size();
  std::vector<std::vector<Part>> parts(surface_count);
  std::vector<double> area(surface_count, 0);
  for (const Element& e : el) {
    if (!e.leaf() || !(wanted_surface_[e.surface] || e.is_source)) continue;
    parts[e.surface].push_back(
        {{e.h_min, e.h_max, e.h_est}, {e.h_mean_min, e.h_mean_max, e.h_est}, e.poly.area});
    area[e.surface] += e.poly.area;
  }
  for (size_t s = 0; s < surface_count; ++s) {
    if (!wanted_surface_[s] && parts[s].empty()) continue;
    SurfaceResult sr;
    sr.id = scene_.surfaces[s].id;
    sr.area_m2 = area[s];
    sr.requested = wanted_surface_[s];
    summarize(parts[s], sr.e_min_lux, sr.e_avg_lux, sr.e_max_lux, sr.uniformity);
    sr.target_met = meets(sr.e_min_lux) && meets(sr.e_avg_lux) && meets(sr.e_max_lux);
    if (sr.requested) all_met &= sr.target_met;
    out.surfaces.push_back(std::move(sr));
  }
  out.all_targets_met = all_met;
  out.stats = stats_;
  out.stats.form_factor_evaluations = form_factor_evaluations_.load();
  out.stats.shaft_tests = shaft_tests_.load();
  out.stats.links_deferred = links_deferred_.load();
  for (const auto* table : {&links_, &point_links_})
    for (const Link& l : *table) out.stats.links_deferred_left += l.visibility_deferred;
  out.stats.elements = static_cast<int64_t>(el.size());
  // Cluster links still listed (opened ones stay in their tables, off every list).
  for (const auto* lists : {&cluster_links_into_, &cluster_links_of_point_})
    for (const std::vector<int>& list : *lists) out.stats.cluster_links += list.size();
  out.stats.links =
      static_cast<int64_t>(links_.size() + point_links_.size()) + out.stats.cluster_links;
  return out;
}

bool Solver::time_left() const {
  return std::chrono::duration<double>(Clock::now() - start_).count() < targets_.budget.max_seconds;
}

std::optional<StopReason> Solver::spent_budget(int64_t planned_links) const {
  const Budget& b = targets_.budget;
  const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  const int64_t elements = static_cast<int64_t>(tree_.elements().size());
  const int64_t links = static_cast<int64_t>(links_.size() + point_links_.size() +
                                             cluster_links_.size() + cluster_point_links_.size()) +
                        planned_links;
  // Memory: the growth since the last measurement, estimated from the big tables (each
  // element has its vertices, link list and gather terms, each link a few candidates, a list
  // entry, its packed copy for the bound sweeps and, with linear bounds, a copy of them; the
  // sweeps also copy each element's radiosity).
  const int64_t element_bytes =
      sizeof(Element) + 4 * sizeof(Vec3) + 3 * sizeof(std::vector<int>) + 4 * sizeof(double) +
      memory_.terms_per_element * static_cast<int64_t>(sizeof(GatherTerm));
  const int64_t link_bytes = sizeof(Link) + 5 * sizeof(int) + 4 * sizeof(double) +
                             (method_ == BoundMethod::kLinear ? sizeof(FormFactorBounds) + 16 : 0);
  // The residual scheme's pass frees what it holds, so it is not in the resident size measured
  // between rounds; it grows with the links, like the last pass's.
  const int64_t bytes = memory_.resident_bytes + (elements - memory_.elements) * element_bytes +
                        (links - memory_.links) * link_bytes + memory_.candidate_bytes +
                        residual_bytes_;
  // Time: what the planned links will take to compute, at the last round's rate per link, and
  // the bound iterations still to come: the final, tighter one (about two of a round's) and,
  // with planned links, the next round's.
  const double planned_seconds = static_cast<double>(planned_links) * seconds_per_link_ +
                                 (planned_links > 0 ? 3 : 2) * seconds_last_iteration_;
  if (elements >= b.max_elements) return StopReason::kMaxElements;
  if (links >= b.max_links) return StopReason::kMaxLinks;
  if (bytes >= b.max_memory_bytes) return StopReason::kMaxMemory;
  if (seconds + planned_seconds >= b.max_seconds) return StopReason::kMaxSeconds;
  return std::nullopt;
}

std::optional<Solver::Split> Solver::plan_point_split(int index) {
  const int source = point_links_[index].source;
  auto& el = tree_.elements();
  if (el[source].leaf()) {
    if (el[source].poly.diameter < options_.min_element_size_m || !tree_.subdivide(source))
      return std::nullopt;
  }
  return Split{index, true, false, source};
}

Solver::RefinableUncertainty Solver::refinable(const Link& l) const {
  const auto& el = tree_.elements();
  const Element& s = el[l.source];
  RefinableUncertainty u;
  // With linear bounds, the elements below the receiver see only the linear error plus their
  // own spread of F, which splitting them (not the link) removes: see refine_round().
  const double width = l.f_max - l.f_min;
  u.form_factor = (l.linear ? std::min(width, *l.linear->linear_error) : width) * s.b_max;
  if (!s.leaf()) u.source = l.f_min * std::max(0.0, s.b_max - s.b_min - s.b_leaf_width);
  return u;
}

double Solver::split_score(const Link& l) const {
  if (targets_.criterion == Criterion::kHanrahan) return l.f_est * tree_.elements()[l.source].b_est;
  const RefinableUncertainty u = refinable(l);
  // The ranges are the intersection of both schemes': refine for both.
  const double residual = residual_scheme() ? residual_source_share(l) : 0;
  return u.form_factor + u.source + residual;
}

std::optional<Solver::Split> Solver::plan_element_split(int index) {
  auto& el = tree_.elements();
  const Link& parent = links_[index];
  const Element& r = el[parent.receiver];
  const Element& s = el[parent.source];
  // Split the receiver: its form-factor range over the receiver is mostly F's spread across it,
  // which halves with the receiver's size, while splitting the source leaves the sum of the
  // children's ranges about the same. Split the source instead when it is much larger than
  // the receiver (its size is then what loosens the bounds), when its children's tighter
  // radiosity bounds are what this link is missing, or when the receiver is at the minimum
  // size. (MATH.md 4 leaves the rule open; "the larger side" wasted links on sources.)
  const double min_size = options_.min_element_size_m;
  const bool r_ok = r.poly.diameter >= min_size, s_ok = s.poly.diameter >= min_size;
  if (!r_ok && !s_ok) return std::nullopt;
  const RefinableUncertainty u = refinable(parent);
  // With the residual scheme, splitting the source narrows its share of 6f.
  const double residual = residual_scheme() ? residual_source_share(parent) : 0;
  const bool split_receiver =
      r_ok && (!s_ok || (u.source + residual <= u.form_factor &&
                         kSourceSplitRatio * r.poly.diameter >= s.poly.diameter));
  const int side = split_receiver ? parent.receiver : parent.source;
  if (el[side].leaf() && !tree_.subdivide(side)) return std::nullopt;
  return Split{index, false, split_receiver, side};
}

void Solver::apply_splits(const std::vector<Split>& splits) {
  const auto& el = tree_.elements();
  links_into_.resize(el.size());
  std::vector<std::array<Link, 4>> children(splits.size());
  const auto t0 = Clock::now();
  // In batches, so that a cancel reaches a long round within one batch (the solve then ends
  // without installing anything).
  for (size_t first = 0; first < splits.size(); first += kLinkBatch / 4) {
    if (cancelled()) return;
    const size_t count = std::min(kLinkBatch / 4, splits.size() - first);
    parallel(4 * count, [&](size_t k) {
      const size_t i = first + k / 4;
      const Split& sp = splits[i];
      const int child = el[sp.side].first_child + static_cast<int>(k % 4);
      const Link& parent = sp.point ? point_links_[sp.index] : links_[sp.index];
      Link l = sp.point || !sp.split_receiver ? Link::between(parent.receiver, child)
                                              : Link::between(child, parent.source);
      compute_link(l,
                   parent.visibility_deferred ? gather_candidates(*bvh_, l, sp.point)
                                              : parent.candidates,
                   sp.point);
      children[i][k % 4] = std::move(l);
    });
  }
  if (!splits.empty()) {
    seconds_per_link_ = std::chrono::duration<double>(Clock::now() - t0).count() /
                        static_cast<double>(4 * splits.size());
  }
  for (size_t i = 0; i < splits.size(); ++i) {
    const Split& sp = splits[i];
    if (sp.point) {
      const int receiver = point_links_[sp.index].receiver;
      point_links_[sp.index] = std::move(children[i][0]);
      for (int c = 1; c < 4; ++c) {
        links_of_point_[receiver].push_back(static_cast<int>(point_links_.size()));
        point_links_.push_back(std::move(children[i][c]));
      }
      continue;
    }
    // The children take the parent's place in its receiver's list.
    gathering_.mark_changed(links_[sp.index].receiver);
    auto& list = links_into_[links_[sp.index].receiver];
    list.erase(std::remove(list.begin(), list.end(), sp.index), list.end());
    for (int c = 0; c < 4; ++c) {
      int slot = sp.index;
      if (c == 0) {
        links_[slot] = std::move(children[i][c]);
      } else {
        slot = static_cast<int>(links_.size());
        links_.push_back(std::move(children[i][c]));
      }
      links_into_[links_[slot].receiver].push_back(slot);
      gathering_.mark_changed(links_[slot].receiver);
    }
  }
}

// One round of refinement where a requested answer is still too uncertain. Point links are
// split when their refinable uncertainty (see refinable()) is a noticeable share of the
// point's range; element links are ranked by their refinable uncertainty times the importance
// of their receiver for the unmet answers, and the top of that ranking is split.
bool Solver::refine_round(const SolveResult& current) {
  const auto t0 = Clock::now();
  std::set<std::string> unmet_points;
  for (const PointResult& p : current.points)
    if (!p.target_met) unmet_points.insert(p.id);
  std::set<int> unmet_grids;
  for (size_t g = 0; g < current.grids.size(); ++g)
    if (!current.grids[g].target_met) unmet_grids.insert(static_cast<int>(g));
  std::set<std::string> unmet_grid_ids;
  for (int g : unmet_grids) unmet_grid_ids.insert(current.grids[g].id);
  std::vector<Split> splits;
  std::vector<std::pair<int, bool>> opens;  // cluster links to open: (index, point)
  int mesh_splits = 0;
  for (size_t p = 0; p < points_.size(); ++p) {
    const bool unmet = points_[p].grid < 0
                           ? unmet_points.count(points_[p].id) > 0
                           : unmet_grid_ids.count(scene_.grids[points_[p].grid].id) > 0;
    if (!unmet) continue;
    const Range range = point_range(p);
    if (meets(range)) continue;  // a cell of an unmet grid that is fine by itself
    double worst = 0, total = 0;
    std::vector<std::pair<double, int>> u;
    for (int li : links_of_point_[p]) {
      const RefinableUncertainty r = refinable(point_links_[li]);
      const double share = r.form_factor + r.source +
                           (residual_scheme() ? residual_source_share(point_links_[li]) : 0);
      worst = std::max(worst, share);
      total += share;
      u.push_back({share, li});
    }
    if (p < cluster_links_of_point_.size()) {
      for (int ci : cluster_links_of_point_[p]) {  // its whole width is refinable
        const double share = cluster_share(cluster_point_links_[ci]);
        worst = std::max(worst, share);
        total += share;
        u.push_back({share, -1 - ci});
      }
    }
    // Only when refining the point's links would narrow its range noticeably; otherwise its
    // width comes from the sources' radiosity bounds, which importance refines.
    if (!(total >= kPointShare * range.width())) continue;
    for (auto [unc, li] : u) {
      if (!(unc >= 0.25 * worst) || !budget_left(3 * splits.size())) continue;
      if (li < 0) {
        opens.push_back({-1 - li, true});
        continue;
      }
      if (auto sp = plan_point_split(li)) splits.push_back(*sp);
    }
  }
  // Element links: refine where the unmet answers are sensitive (importance, below).
  const std::vector<double> weight = importance(current, unmet_points, unmet_grid_ids);
  std::vector<double> link_score(links_.size());
  parallel(links_.size(),
           [&](size_t i) { link_score[i] = weight[links_[i].receiver] * split_score(links_[i]); });
  double largest = 0;
  std::vector<std::pair<double, int>> scored;
  for (size_t i = 0; i < links_.size(); ++i) {
    if (!(link_score[i] > 0)) continue;
    largest = std::max(largest, link_score[i]);
    scored.push_back({link_score[i], static_cast<int>(i)});
  }
  // Cluster links into elements, after the element links in the ranking's indices.
  const int cluster_base = static_cast<int>(links_.size());
  for (size_t e = 0; e < cluster_links_into_.size(); ++e) {
    for (int ci : cluster_links_into_[e]) {
      const double score = weight[e] * cluster_share(cluster_links_[ci]);
      if (!(score > 0)) continue;
      largest = std::max(largest, score);
      scored.push_back({score, cluster_base + ci});
    }
  }
  // Leaves under links with linear bounds: splitting the leaf narrows what it gathers from
  // those links without new links (index -1 - leaf in the ranking).
  if (residual_scheme()) {
    // Leaves whose residual enclosure is wide: splitting one narrows it about fourfold (6d).
    const auto& el = tree_.elements();
    for (size_t e = 0; e < el.size() && e < residual_width_.size(); ++e) {
      if (!el[e].leaf() || !(weight[e] > 0)) continue;
      const double score = weight[e] * 0.75 * residual_width_[e];
      if (!(score > 0)) continue;
      largest = std::max(largest, score);
      scored.push_back({score, -1 - static_cast<int>(e)});
    }
  }
  if (direct_) {
    // Leaves whose luminaire range is wide: splitting narrows the cone of directions, the
    // spread of h / r^3 and the partly visible part.
    const auto& el = tree_.elements();
    for (size_t e = 0; e < el.size() && e < element_direct_.size(); ++e) {
      if (!el[e].leaf() || !(weight[e] > 0)) continue;
      const double score = weight[e] * 0.75 * element_direct_[e].range.width();
      if (!(score > 0)) continue;
      largest = std::max(largest, score);
      scored.push_back({score, -1 - static_cast<int>(e)});
    }
  }
  if (method_ == BoundMethod::kLinear) {
    const auto& el = tree_.elements();
    for (size_t e = 0; e < el.size(); ++e) {
      if (!el[e].leaf() || !(weight[e] > 0)) continue;
      // What splitting the leaf removes: about half the spread of its upper sum over its
      // vertices (the terms' affine parts; their bands stay).
      std::array<double, 4> upper{};
      const size_t nv = el[e].poly.vertices.size();
      for (const GatherTerm& t : gathering_.terms(static_cast<int>(e)))
        for (size_t v = 0; v < nv; ++v) upper[v] += t.upper[v] * el[t.source].b_max;
      const auto [lo, hi] = std::minmax_element(upper.begin(), upper.begin() + nv);
      const double score = weight[e] * (*hi - *lo) / 2;
      if (!(score > 0)) continue;
      largest = std::max(largest, score);
      scored.push_back({score, -1 - static_cast<int>(e)});
    }
  }
  // The top of the uncertainty: the candidates within a factor of 8 of the largest, but at
  // least 1/16 and at most 1/3 of the number of links per round, so that each round (a bound
  // iteration over every link) buys a proportionate step. Only that prefix is sorted (pairs
  // order totally, so it is the prefix a full sort would give).
  const size_t floor_count = std::max<size_t>(64, links_.size() / 16);
  const size_t cap = std::max<size_t>(floor_count, links_.size() / 3);
  const size_t within_8 = static_cast<size_t>(std::count_if(
      scored.begin(), scored.end(), [&](const auto& c) { return !(c.first < largest / 8); }));
  const auto prefix =
      scored.begin() +
      static_cast<std::ptrdiff_t>(std::min({cap, std::max(within_8, floor_count), scored.size()}));
  std::nth_element(scored.begin(), prefix, scored.end(), std::greater<>());
  std::sort(scored.begin(), prefix, std::greater<>());
  for (size_t k = 0; k < scored.size() && k < cap; ++k) {
    if ((scored[k].first < largest / 8 && k >= floor_count) || !budget_left(3 * splits.size()))
      break;
    if (scored[k].second >= cluster_base) {
      opens.push_back({scored[k].second - cluster_base, false});
      continue;
    }
    if (scored[k].second < 0) {
      const int leaf = -1 - scored[k].second;
      if (tree_.elements()[leaf].poly.diameter >= options_.min_element_size_m &&
          tree_.subdivide(leaf)) {
        ++mesh_splits;
      }
      continue;
    }
    if (auto sp = plan_element_split(scored[k].second)) splits.push_back(*sp);
  }
  apply_splits(splits);
  const bool opened = open_cluster_links(opens);
  stats_.seconds_refine += std::chrono::duration<double>(Clock::now() - t0).count();
  return !splits.empty() || mesh_splits > 0 || opened;
}

// Importance of each element (MATH.md 5, "model only what a scene needs"): how much one lux of
// irradiance uncertainty at its points widens the unmet answers. Seeded by unmet points (their
// links pass a source's radiosity width on with weight f_max) and unmet surfaces (area share),
// and carried backwards through reflection (rho) and links (f_max) for a few bounces. The
// result is summed over each subtree, since a link at an element serves all points below it.
std::vector<double> Solver::importance(const SolveResult& current,
                                       const std::set<std::string>& unmet_points,
                                       const std::set<std::string>& unmet_grids) const {
  const auto& el = tree_.elements();
  const size_t n = el.size();
  // Children always come after their parent: forward passes go down, backward ones up.
  auto push_down = [&](std::vector<double>& w) {
    for (size_t e = 0; e < n; ++e) {
      if (el[e].leaf() || w[e] == 0) continue;
      for (int c = el[e].first_child; c < el[e].first_child + 4; ++c)
        w[c] += w[e] * el[c].poly.area / el[e].poly.area;
      w[e] = 0;
    }
  };
  auto sum_up = [&](std::vector<double>& w) {
    for (size_t e = n; e-- > 0;) {
      if (el[e].leaf()) continue;
      w[e] = 0;
      for (int c = el[e].first_child; c < el[e].first_child + 4; ++c) w[e] += w[c];
    }
  };
  std::vector<double> delta_b(n, 0), delta_h(n, 0), w_h(n, 0);
  for (size_t p = 0; p < points_.size(); ++p) {
    const bool unmet = points_[p].grid < 0
                           ? unmet_points.count(points_[p].id) > 0
                           : unmet_grids.count(scene_.grids[points_[p].grid].id) > 0;
    if (!unmet) continue;
    for (int li : links_of_point_[p]) delta_b[point_links_[li].source] += point_links_[li].f_max;
  }
  for (const SurfaceResult& sr : current.surfaces) {
    if (!sr.requested || sr.target_met || !(sr.area_m2 > 0)) continue;
    for (size_t e = 0; e < n; ++e) {
      if (el[e].leaf() && scene_.surfaces[el[e].surface].id == sr.id)
        delta_h[e] += el[e].poly.area / sr.area_m2;
    }
  }
  constexpr int kBounces = 4;
  for (int bounce = 0; bounce < kBounces; ++bounce) {
    push_down(delta_b);  // a source's radiosity width is the spread over its leaves
    for (size_t e = 0; e < n; ++e) {
      if (!el[e].leaf()) continue;
      delta_h[e] += scene_.surfaces[el[e].surface].reflectance * delta_b[e];
      w_h[e] += delta_h[e];
    }
    sum_up(delta_h);  // a link at an element serves every point below it
    std::fill(delta_b.begin(), delta_b.end(), 0.0);
    for (const Link& l : links_) delta_b[l.source] += delta_h[l.receiver] * l.f_max;
    std::fill(delta_h.begin(), delta_h.end(), 0.0);
  }
  sum_up(w_h);
  return w_h;
}

absl::StatusOr<SolveResult> Solver::run() {
  if (auto s = select_outputs(); !s.ok()) return s;
  double e_max = 0, rho_max = 0;
  for (const Surface& s : scene_.surfaces) {
    if (s.role != SurfaceRole::kNormal) continue;
    e_max = std::max(e_max, s.exitance_lm_per_m2);
    rho_max = std::max(rho_max, s.reflectance);
  }
  // Luminaires add at most the largest direct irradiance of any root element.
  link_luminaires();
  double direct_max = 0;
  for (size_t e = 0; e < element_direct_.size(); ++e) {
    if (scene_.surfaces[tree_.elements()[e].surface].role == SurfaceRole::kNormal)
      direct_max = std::max(direct_max, element_direct_[e].range.upper);
  }
  b_ceiling_ = (e_max + rho_max * direct_max) / (1 - rho_max);
  if (auto s = link_initial(); !s.ok()) return s;
  SolveResult current;
  for (int round = 0;; ++round) {
    iterate_bounds(kRoundTolerance);
    // With the budget spent this round is the last: the final pass below replaces this one.
    if (residual_scheme() && !spent_budget()) apply_residual_scheme(kRoundResidualGrid);
    current = results();
    current.stats.refinement_rounds = round;
    double widest = 0, worst_relative = 0;
    int met = 0, total = 0;
    auto widen = [&](const Range& r) {
      widest = std::max(widest, r.width());
      const double relative = r.upper > 0 ? r.width() / r.upper : (r.width() > 0 ? 1 : 0);
      worst_relative = std::max(worst_relative, relative);
    };
    for (const auto& p : current.points) {
      widen(p.illuminance_lux);
      met += p.target_met;
      ++total;
    }
    for (const auto& g : current.grids) {
      for (const auto& c : g.cells) widen(c);
      met += g.target_met;
      ++total;
    }
    for (const auto& s : current.surfaces) {
      if (!s.requested) continue;
      widen(s.e_avg_lux);
      met += s.target_met;
      ++total;
    }
    if (options_.on_progress) {
      options_.on_progress({round == 0 ? "linking" : "refining", current.stats.elements,
                            current.stats.links, widest, worst_relative,
                            total ? double(met) / total : 1.0});
    }
    if (cancelled()) return absl::CancelledError("solve cancelled");
    memory_ = {resident_bytes(), current.stats.elements, current.stats.links,
               gathering_.term_count() / std::max<int64_t>(1, current.stats.elements), 0};
    std::optional<StopReason> stop;
    if (current.all_targets_met) {
      stop = StopReason::kTargetsMet;
    } else if (linking_stop_) {
      stop = linking_stop_;  // no refinement on an unfinished linking
    } else if (!(stop = spent_budget()) && !refine_round(current)) {
      // No split planned: the budget ran out meanwhile, or none would narrow a missed range.
      stop = spent_budget().value_or(StopReason::kNoFurtherRefinement);
    }
    if (cancelled()) return absl::CancelledError("solve cancelled");
    if (stop) {
      iterate_bounds(kFinalTolerance);
      if (residual_scheme()) apply_residual_scheme(kFinalResidualGrid);
      current = results();
      current.stats.refinement_rounds = round;
      current.stats.stop_reason = *stop;
      break;
    }
  }
  if (options_.keep_elements) {
    for (const Element& e : tree_.elements()) {
      if (!e.leaf()) continue;
      current.elements.push_back({e.surface, e.poly.vertices, {e.h_min, e.h_max, e.h_est}});
    }
  }
  current.stats.seconds_total = std::chrono::duration<double>(Clock::now() - start_).count();
  current.stats.peak_memory_bytes = peak_resident_bytes();
  return current;
}

absl::Status validate(const Scene& scene, const Targets& targets) {
  auto bad = [](const std::string& field, const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": ", why));
  };
  std::set<std::string> ids;
  for (size_t i = 0; i < scene.surfaces.size(); ++i) {
    const Surface& s = scene.surfaces[i];
    const std::string f = absl::StrCat("surfaces[", i, "]");
    if (!ids.insert(s.id).second) return bad(f + ".id", "duplicate id \"" + s.id + "\"");
    if (!(s.reflectance >= 0 && s.reflectance < 1))
      return bad(f + ".reflectance", absl::StrCat(s.reflectance, " is outside [0, 1)"));
    if (!(s.exitance_lm_per_m2 >= 0 && std::isfinite(s.exitance_lm_per_m2)))
      return bad(f + ".exitance_lm_per_m2", absl::StrCat(s.exitance_lm_per_m2, " is not >= 0"));
    if (s.polygons.empty()) return bad(f + ".polygons", "no polygons");
  }
  // Ranges are computed for unit normals: any other length would scale them silently.
  auto unit = [](const Vec3& n) { return std::fabs(norm(n) - 1) <= 1e-9; };
  for (size_t i = 0; i < scene.points.size(); ++i) {
    if (!unit(scene.points[i].normal))
      return bad(absl::StrCat("points[", i, "].normal"),
                 absl::StrCat("not a unit vector (length ", norm(scene.points[i].normal), ")"));
  }
  for (size_t i = 0; i < scene.grids.size(); ++i) {
    const CalculationGrid& g = scene.grids[i];
    if (g.count_u < 1 || g.count_v < 1)
      return bad(absl::StrCat("grids[", i, "]"), "counts must be >= 1");
    if (!unit(g.normal))
      return bad(absl::StrCat("grids[", i, "].normal"),
                 absl::StrCat("not a unit vector (length ", norm(g.normal), ")"));
  }
  if (!(scene.maintenance_factor > 0 && scene.maintenance_factor <= 1))
    return bad("maintenance_factor", absl::StrCat(scene.maintenance_factor, " is outside (0, 1]"));
  std::set<std::string> luminaire_ids;
  for (size_t i = 0; i < scene.luminaires.size(); ++i) {
    const Luminaire& l = scene.luminaires[i];
    const std::string f = absl::StrCat("luminaires[", i, "]");
    if (!luminaire_ids.insert(l.id).second) return bad(f + ".id", "duplicate id \"" + l.id + "\"");
    if (!l.distribution) return bad(f, "no photometry");
    if (l.model == LuminaireModel::kArea) {
      if (auto s = check_area_opening(scene, i); !s.ok()) return s;
    }
    auto finite = [](const Vec3& v) {
      return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    if (!finite(l.position)) return bad(f + ".position", "not finite");
    if (!finite(l.aim) || !(norm(l.aim) > 0)) return bad(f + ".aim", "not a finite direction");
    if (!finite(l.c0) || !(norm(l.c0) > 0)) return bad(f + ".c0", "not a finite direction");
    if (!(norm(cross(l.aim, l.c0)) > 1e-6 * norm(l.aim) * norm(l.c0)))
      return bad(f + ".c0", "parallel to aim");
    if (!(l.multiplier > 0 && std::isfinite(l.multiplier)))
      return bad(f + ".multiplier", absl::StrCat(l.multiplier, " is not > 0"));
  }
  if (targets.max_width_lux && !(*targets.max_width_lux > 0))
    return bad("targets.max_width_lux", "must be > 0");
  if (targets.max_relative_width &&
      !(*targets.max_relative_width > 0 && *targets.max_relative_width <= 1))
    return bad("targets.max_relative_width", "must be in (0, 1]");
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<SolveResult> solve(const Scene& scene, const Targets& targets,
                                  const SolveOptions& options) {
  if (auto s = validate(scene, targets); !s.ok()) return s;
  Solver solver(scene, targets, options);
  return solver.run();
}

bool meets_targets(const Range& range, const Targets& targets) {
  // An overflowed (infinite) or NaN bound guarantees nothing: never a met target.
  if (!std::isfinite(range.lower) || !std::isfinite(range.upper)) return false;
  const double w = range.width();
  if (targets.max_width_lux && w > *targets.max_width_lux) return false;
  const double relative = targets.max_relative_width ? *targets.max_relative_width
                          : targets.max_width_lux    ? 1e300
                                                     : kDefaultRelativeWidth;
  return w <= relative * range.upper;
}

}  // namespace luxbound

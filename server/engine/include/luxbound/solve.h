// Bounded hierarchical radiosity: guaranteed illuminance ranges for a scene (MATH.md 4-5).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "luxbound/scene.h"
#include "luxbound/vec3.h"

namespace luxbound {

// A guaranteed range [lower, upper] in lux (when `guaranteed` on its owner), with the
// solver's best single estimate inside it.
struct Range {
  double lower = 0, upper = 0, estimate = 0;
  double width() const { return upper - lower; }
};

struct PointResult {
  std::string id;
  Range illuminance_lux;
  bool target_met = false;
  bool guaranteed = true;
};

struct SurfaceResult {
  std::string id;
  double area_m2 = 0;
  Range e_min_lux, e_avg_lux, e_max_lux, uniformity;
  bool target_met = false;
  // Asked for in Targets::outputs (or by default). Other surfaces that reflect or emit are
  // reported too, with valid ranges, but they are not targets: they neither drive refinement
  // nor count in SolveResult::all_targets_met.
  bool requested = false;
};

struct GridResult {
  std::string id;
  std::vector<Range> cells;      // row-major, u fastest
  int count_u = 0, count_v = 0;  // the grid's shape
  Range e_min_lux, e_avg_lux, e_max_lux, uniformity;
  bool target_met = false;
};

// A leaf element of the final hierarchy with its irradiance range: what maps are drawn from.
struct ElementSolution {
  int surface = -1;            // index into Scene::surfaces
  std::vector<Vec3> vertices;  // 3 or 4, counter-clockwise seen from the front, m
  Range irradiance_lux;        // valid at every point of the element (but see contact bounds)
};

// Why refinement stopped: the targets were met, a limit of Targets::budget was reached, or no
// split was left that could narrow a missed range (elements at the minimum size).
enum class StopReason {
  kTargetsMet,
  kMaxSeconds,
  kMaxElements,
  kMaxLinks,
  kMaxMemory,
  kNoFurtherRefinement,
};

struct SolveStats {
  int64_t elements = 0, links = 0, form_factor_evaluations = 0, shaft_tests = 0;
  int refinement_rounds = 0;
  // With SolveOptions::cluster_linking: the links (counted in `links`) that still join a
  // receiver to a whole cluster, and how many were opened by refinement.
  int64_t cluster_links = 0, cluster_links_opened = 0;
  // Links made with their visibility deferred (SolveOptions::max_link_candidates), and how
  // many of those are still in the hierarchy unresolved.
  int64_t links_deferred = 0, links_deferred_left = 0;
  double seconds_total = 0, seconds_refine = 0, seconds_iterate = 0;
  // The process's peak resident memory when the solve ended (Linux VmHWM; 0 where unknown).
  // It covers the whole process, so in a server it includes other jobs.
  int64_t peak_memory_bytes = 0;
  // Always set by solve(); unset only in a result read back from a server that did not say.
  std::optional<StopReason> stop_reason;
};

struct SolveResult {
  std::vector<PointResult> points;
  std::vector<GridResult> grids;
  std::vector<SurfaceResult> surfaces;
  SolveStats stats;
  bool all_targets_met = false;
  // Every leaf element of every surface, when SolveOptions::keep_elements is set.
  std::vector<ElementSolution> elements;
};

struct Progress {
  std::string phase;
  int64_t elements = 0, links = 0;
  double widest_range_lux = 0;
  // The largest width / upper bound over the requested points, grid cells and surface
  // averages (1 for a range [0, 0+] of zero upper bound).
  double worst_relative_width = 0;
  double fraction_met = 0;
};

struct SolveOptions {
  std::function<void(const Progress&)> on_progress;  // called between rounds
  const std::atomic<bool>* cancel = nullptr;         // checked between rounds
  double min_element_size_m = 1e-3;                  // elements are not split below this diameter
  int threads = 1;  // oneTBB worker threads for this solve (>= 1); results do not depend on it
  bool keep_elements = false;  // fill SolveResult::elements (for maps)
  // Test every occluder against each initial link instead of gathering its candidates through
  // the occluder hierarchy (the solver before it, kept for side-by-side benchmarks). Fewer
  // candidates can only remove occluders proven to block nothing; the ranges hold either way.
  bool test_every_occluder = false;
  // Link each receiver to clusters of sources where their transfer bound is small, instead of
  // to every source polygon (issue 14, server/engine/README.md "Clusters"): a cluster link
  // gathers [0, its bound] times its members' radiosity ceiling, and refinement opens it where
  // it matters. Not with the residual scheme (it does not see such links).
  bool cluster_linking = true;
  // With cluster_linking: the form factor each receiver may leave in cluster links at first
  // (their bounds' sum; by default only clusters without a bound, whose boxes touch the
  // receiver's, are opened at first: against a share of 1 on bench/scaling.cpp's offices, the
  // same widths after 60 s and the first answer 7 to 15 times sooner), and the share of an
  // opened cluster link's bound its walk may leave.
  double cluster_initial_share = std::numeric_limits<double>::infinity();
  double cluster_opened_share = 0.25;
  // A link whose shaft may meet more than this many occluders (boxes the occluder hierarchy
  // cannot separate from it) is not resolved when made: its range is [0, the unoccluded upper
  // bound] until refinement splits it and its children gather their own, fewer, occluders
  // (a link to a whole floor or ceiling through a furnished room would otherwise test every
  // piece of furniture; 16 measured best of 8 to 128 on bench/scaling.cpp's offices). A link
  // that cannot be split is always resolved; negative: every link is resolved when made.
  int max_link_candidates = 16;
};

// The relative width (width / upper) a range must meet when the targets give neither width.
inline constexpr double kDefaultRelativeWidth = 0.1;

// Whether `range` meets the targets' widths: max_width_lux and/or max_relative_width, or
// kDefaultRelativeWidth when neither is set. A range with a non-finite bound never does.
bool meets_targets(const Range& range, const Targets& targets);

// Errors: INVALID_ARGUMENT for scenes or targets the solver cannot take (with the field),
// CANCELLED when `cancel` was set. Running out of budget is not an error: the result has
// target_met = false where a target was missed, with the best guaranteed ranges so far.
absl::StatusOr<SolveResult> solve(const Scene& scene, const Targets& targets,
                                  const SolveOptions& options = {});

}  // namespace luxbound

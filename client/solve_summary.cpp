#include "client/solve_summary.h"

#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "client/criterion_names.h"
#include "client/range_format.h"
#include "client/text_table.h"
#include "server/api/text_escape.h"

namespace luxbound::client {
namespace {

// Illuminance is never negative and U0 lies in [0, 1]: clamping keeps every range valid and
// drops the rounding-level overshoot of the bounds from the display.
Range illuminance(const Range& r) {
  return {std::max(r.lower, 0.0), std::max(r.upper, 0.0), std::max(r.estimate, 0.0)};
}
Range uniformity(const Range& r) {
  return {std::clamp(r.lower, 0.0, 1.0), std::clamp(r.upper, 0.0, 1.0),
          std::clamp(r.estimate, 0.0, 1.0)};
}

std::string lux(const Range& r) { return format_range(illuminance(r)); }
std::string u0(const Range& r) { return format_range(uniformity(r)); }

std::string plural(int64_t n, const char* one, const char* many) {
  return absl::StrCat(n, " ", n == 1 ? one : many);
}

std::string describe_targets(const SummaryContext& targets) {
  std::vector<std::string> parts;
  if (targets.max_width_lux) {
    parts.push_back(absl::StrCat("width <= ", *targets.max_width_lux, " lx"));
  }
  if (targets.max_relative_width) {
    parts.push_back(absl::StrCat("width / upper <= ", *targets.max_relative_width));
  }
  if (parts.empty()) return "the engine's default relative width";
  return absl::StrJoin(parts, " and ");
}

// Why a solve that missed a target stopped, naming the flag that sets the limit.
std::string why_stopped(std::optional<StopReason> reason) {
  switch (reason.value_or(StopReason::kTargetsMet)) {
    case StopReason::kMaxSeconds:
      return "the time budget ran out (--max-seconds)";
    case StopReason::kMaxElements:
      return "the element budget ran out (--max-elements)";
    case StopReason::kMaxLinks:
      return "the link budget ran out (--max-links)";
    case StopReason::kMaxMemory:
      return "the memory budget ran out (--max-memory-mib)";
    case StopReason::kNoFurtherRefinement:
      return "no split was left that would narrow the missed ranges (elements at the minimum "
             "size)";
    case StopReason::kTargetsMet:  // a result that does not say (from an older server)
      break;
  }
  return "the solver ran out of budget (--max-seconds, --max-elements, --max-links, "
         "--max-memory-mib) or could refine no further";
}

struct Worst {
  std::string what;  // "point desk" or "grid workplane cell (3, 0)"
  std::optional<Vec3> position;
  Range range;
};

std::string format_position(const Vec3& p) {
  return absl::StrFormat("(%.2f, %.2f, %.2f) m", p.x, p.y, p.z);
}

// The point or grid cell furthest from the target: the largest width / upper, or the largest
// width when the target is in lux only; without points and grids, the requested surfaces'
// ranges the same way.
std::optional<Worst> find_worst(const Scene* scene, const SolveResult& result,
                                bool by_relative_width) {
  std::optional<Worst> worst;
  auto badness = [&](const Range& r) {
    if (!by_relative_width) return r.width();
    return r.upper > 0 ? r.width() / r.upper : 0.0;
  };
  auto consider = [&](const Range& range, auto describe) {
    if (!worst || badness(range) > badness(worst->range)) {
      worst = describe();
      worst->range = range;
    }
  };
  std::map<std::string_view, const CalculationPoint*> points;
  std::map<std::string_view, const CalculationGrid*> grids;
  if (scene != nullptr) {
    for (const CalculationPoint& p : scene->points) points[p.id] = &p;
    for (const CalculationGrid& g : scene->grids) grids[g.id] = &g;
  }
  for (const PointResult& p : result.points) {
    consider(p.illuminance_lux, [&] {
      Worst w{absl::StrCat("point ", p.id), std::nullopt, {}};
      if (auto it = points.find(p.id); it != points.end()) w.position = it->second->position;
      return w;
    });
  }
  for (const GridResult& g : result.grids) {
    const auto it = grids.find(g.id);
    const CalculationGrid* grid = it == grids.end() ? nullptr : it->second;
    for (size_t k = 0; k < g.cells.size(); ++k) {
      consider(g.cells[k], [&] {
        if (grid == nullptr) {  // from a server: the shape without the geometry
          if (g.count_u <= 0) return Worst{absl::StrCat("grid ", g.id, " cell ", k), {}, {}};
          const int i = static_cast<int>(k) % g.count_u, j = static_cast<int>(k) / g.count_u;
          return Worst{absl::StrCat("grid ", g.id, " cell (", i, ", ", j, ")"), {}, {}};
        }
        const int i = static_cast<int>(k) % grid->count_u, j = static_cast<int>(k) / grid->count_u;
        const Vec3 position = grid->origin + grid->edge_u * ((i + 0.5) / grid->count_u) +
                              grid->edge_v * ((j + 0.5) / grid->count_v);
        return Worst{absl::StrCat("grid ", g.id, " cell (", i, ", ", j, ")"), position, {}};
      });
    }
  }
  if (worst) return worst;
  for (const SurfaceResult& s : result.surfaces) {
    if (!s.requested) continue;
    consider(s.e_min_lux, [&] { return Worst{absl::StrCat("surface ", s.id, " E_min"), {}, {}}; });
    consider(s.e_avg_lux, [&] { return Worst{absl::StrCat("surface ", s.id, " E_avg"), {}, {}}; });
    consider(s.e_max_lux, [&] { return Worst{absl::StrCat("surface ", s.id, " E_max"), {}, {}}; });
  }
  return worst;
}

}  // namespace

void print_solve_summary(const SummaryContext& context, const SolveResult& result,
                         std::ostream& out) {
  const Scene* scene = context.scene;
  const size_t surfaces = scene ? scene->surfaces.size() : result.surfaces.size();
  const size_t grid_count = scene ? scene->grids.size() : result.grids.size();
  const size_t point_count = scene ? scene->points.size() : result.points.size();
  int64_t grid_points = 0;
  if (scene != nullptr) {
    for (const CalculationGrid& g : scene->grids) grid_points += int64_t{g.count_u} * g.count_v;
  } else {
    for (const GridResult& g : result.grids) grid_points += static_cast<int64_t>(g.cells.size());
  }
  out << "scene \"" << api::escape_control_characters(context.scene_name)
      << "\": " << (scene ? "" : "results for ") << plural(surfaces, "surface", "surfaces") << ", "
      << plural(grid_count, "grid", "grids") << " (" << plural(grid_points, "point", "points")
      << "), " << plural(point_count, "calculation point", "calculation points") << "\n";
  const SolveStats& st = result.stats;
  const std::string rounds = absl::StrCat(", ", st.refinement_rounds, " refinement rounds");
  out << absl::StrFormat(
      "solved with criterion %s in %.*f s: %d elements, %d links%s, %d form-factor evaluations, "
      "peak memory%s %.0f MiB\n",
      criterion_name(context.criterion), st.seconds_total < 10 ? 2 : 1, st.seconds_total,
      st.elements, st.links, rounds, st.form_factor_evaluations,
      context.from_server ? " of the server" : "", st.peak_memory_bytes / 1048576.0);
  if (criterion_is_guaranteed(context.criterion)) {
    out << "ranges are guaranteed: the exact value lies inside every lo\u2013hi range (rounded "
           "outward)\n";
  } else {
    out << "ranges are ESTIMATES, not guaranteed: " << criterion_name(context.criterion)
        << " is a baseline criterion\n";
  }

  if (!result.surfaces.empty()) {
    out << "\nsurfaces (illuminance in lx):\n";
    TextTable table({"surface", "area m2", "E_min", "E_avg", "E_max", "U0", "target"});
    for (const SurfaceResult& s : result.surfaces) {
      table.add({s.id, absl::StrFormat("%.2f", s.area_m2), lux(s.e_min_lux), lux(s.e_avg_lux),
                 lux(s.e_max_lux), u0(s.uniformity),
                 !s.requested   ? "-"
                 : s.target_met ? "met"
                                : "missed"});
    }
    table.print(out);
  }

  if (!result.grids.empty()) {
    out << "\ngrids (illuminance in lx):\n";
    std::map<std::string_view, const CalculationGrid*> grids;
    if (scene != nullptr) {
      for (const CalculationGrid& g : scene->grids) grids[g.id] = &g;
    }
    for (const GridResult& g : result.grids) {
      std::string shape;
      if (auto it = grids.find(g.id); it != grids.end()) {
        shape = absl::StrFormat(" (%d x %d points)", it->second->count_u, it->second->count_v);
      }
      const int64_t met = std::count_if(g.cells.begin(), g.cells.end(), [&](const Range& r) {
        return range_meets_targets(r, context.max_width_lux, context.max_relative_width);
      });
      out << "  " << api::escape_control_characters(g.id) << shape << ": E_min " << lux(g.e_min_lux)
          << ", E_avg " << lux(g.e_avg_lux) << " (estimate "
          << absl::StrFormat("%.*f", range_decimals(0, g.e_avg_lux.upper),
                             illuminance(g.e_avg_lux).estimate)
          << "), E_max " << lux(g.e_max_lux) << ", U0 " << u0(g.uniformity) << "; target "
          << (g.target_met ? "met" : "missed");
      if (!g.target_met && (context.max_width_lux || context.max_relative_width)) {
        out << " (" << met << " of " << g.cells.size() << " points meet it)";
      }
      out << "\n";
    }
  }

  if (!result.points.empty()) {
    double lowest = result.points[0].illuminance_lux.lower;
    double highest = result.points[0].illuminance_lux.upper;
    int64_t met = 0;
    for (const PointResult& p : result.points) {
      lowest = std::min(lowest, p.illuminance_lux.lower);
      highest = std::max(highest, p.illuminance_lux.upper);
      met += p.target_met;
    }
    out << "\n"
        << plural(result.points.size(), "calculation point", "calculation points")
        << ": illuminance within " << lux({lowest, highest, lowest}) << " lx; " << met << " of "
        << result.points.size() << " meet the target (each point's range is in "
        << (context.from_server ? "--format json or csv" : "the --out JSON") << ")\n";
  }

  out << "\n";
  // The engine's default target is relative, as is a --target-relative.
  const bool by_relative_width = context.max_relative_width || !context.max_width_lux;
  if (const std::optional<Worst> worst = find_worst(scene, result, by_relative_width)) {
    const Range r = illuminance(worst->range);
    out << "worst point: " << api::escape_control_characters(worst->what);
    if (worst->position) out << " at " << format_position(*worst->position);
    out << ": " << lux(worst->range) << " lx (width "
        << format_rounded(r.width(), range_decimals(0, r.width()), /*round_up=*/true) << " lx";
    if (r.upper > 0)
      out << absl::StrFormat(", %.1f%% of its upper bound", 100 * r.width() / r.upper);
    out << ")\n";
  }
  out << "targets (" << describe_targets(context) << "): ";
  if (result.all_targets_met) {
    out << "all met\n";
  } else {
    out << "NOT all met: " << why_stopped(result.stats.stop_reason)
        << (criterion_is_guaranteed(context.criterion) ? "; the ranges above are still guaranteed"
                                                       : "")
        << "\n";
  }
}

void print_solve_summary(const Scene& scene, const Targets& targets, const SolveResult& result,
                         std::ostream& out) {
  SummaryContext context;
  context.scene_name = scene.name;
  context.scene = &scene;
  context.criterion = targets.criterion;
  context.max_width_lux = targets.max_width_lux;
  context.max_relative_width = targets.max_relative_width;
  print_solve_summary(context, result, out);
}

bool range_meets_targets(const Range& range, std::optional<double> max_width_lux,
                         std::optional<double> max_relative_width) {
  Targets targets;
  targets.max_width_lux = max_width_lux;
  targets.max_relative_width = max_relative_width;
  return meets_targets(range, targets);
}

}  // namespace luxbound::client

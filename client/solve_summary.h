// The readable summary that `luxbound solve` prints after a solve and `luxbound result` prints
// for a job.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "luxbound/scene.h"
#include "luxbound/solve.h"

namespace luxbound::client {

// What a summary shows beside the result.
struct SummaryContext {
  std::string scene_name;
  // The scene the result was solved from, for its counts, the grids' shapes and the points'
  // positions. Null for a result from the server, which knows none of them: the counts are
  // then the result's, and the worst point has no position.
  const luxbound::Scene* scene = nullptr;
  luxbound::Criterion criterion = luxbound::Criterion::kExhaustive;
  std::optional<double> max_width_lux, max_relative_width;
  // A result from the server (`luxbound result`): the peak memory is the server process's.
  bool from_server = false;
};

// Writes to `out`: what was solved and what it cost; a table of the surfaces in `result`
// (id, area, E_min, E_avg, E_max and U0 as "lo–hi" ranges, target met); one line per grid
// with its E_min, E_avg, E_max and U0 ranges; a line for the calculation points; the worst
// point (the point or grid cell with the widest range, with its position); and whether every
// target was met. Ranges are rounded outward to about 3 significant digits and say whether
// they are guaranteed (every criterion but the hanrahan and lischinski baselines).
void print_solve_summary(const SummaryContext& context, const luxbound::SolveResult& result,
                         std::ostream& out);

// The same for a local solve: `scene` and `targets` are the ones `result` was solved from.
void print_solve_summary(const luxbound::Scene& scene, const luxbound::Targets& targets,
                         const luxbound::SolveResult& result, std::ostream& out);

// Whether `range` meets the targets as the engine decides it (with neither target, the
// engine's default relative width 0.1 applies, as in server/engine/src/solve/solver.cpp).
bool range_meets_targets(const luxbound::Range& range, std::optional<double> max_width_lux,
                         std::optional<double> max_relative_width);

}  // namespace luxbound::client

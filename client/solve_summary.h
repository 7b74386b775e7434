// The readable summary that `luxbound solve` prints after a solve.
#pragma once

#include <ostream>

#include "luxbound/scene.h"
#include "luxbound/solve.h"

namespace luxbound::client {

// Writes to `out`: what was solved and what it cost; a table of the surfaces in `result`
// (id, area, E_min, E_avg, E_max and U0 as "lo–hi" ranges, target met); one line per grid
// with its E_min, E_avg, E_max and U0 ranges; a line for the calculation points; the worst
// point (the point or grid cell with the widest range, with its position); and whether every
// target was met. Ranges are rounded outward to about 3 significant digits and say whether
// they are guaranteed (every criterion but the hanrahan and lischinski baselines).
// `scene` and `targets` are the ones `result` was solved from.
void print_solve_summary(const luxbound::Scene& scene, const luxbound::Targets& targets,
                         const luxbound::SolveResult& result, std::ostream& out);

}  // namespace luxbound::client

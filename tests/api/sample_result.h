// An engine result with every field set to a distinct value, for the conversion tests.
#pragma once

#include "luxbound/solve.h"

namespace luxbound::api::testing {

inline SolveResult sample_result() {
  SolveResult r;
  r.points.push_back({"desk", {512, 538.25, 525}, true, true});
  r.points.push_back({"corner", {0, 1e-3, 5e-4}, false, false});
  GridResult grid;
  grid.id = "workplane";
  grid.count_u = 3;
  grid.count_v = 1;
  grid.cells = {{100, 110, 105}, {200, 230, 215}, {300, 301, 300.5}};
  grid.e_min_lux = {100, 110, 105};
  grid.e_avg_lux = {200, 213.7, 206.8};
  grid.e_max_lux = {300, 301, 300.5};
  grid.uniformity = {0.46, 0.55, 0.5};
  grid.target_met = true;
  r.grids.push_back(grid);
  SurfaceResult surface;
  surface.id = "floor";
  surface.area_m2 = 24;
  surface.e_min_lux = {1, 2, 1.5};
  surface.e_avg_lux = {3, 4, 3.5};
  surface.e_max_lux = {5, 6, 5.5};
  surface.uniformity = {0.1, 0.6, 0.4};
  surface.target_met = false;
  surface.requested = true;
  r.surfaces.push_back(surface);
  r.stats = {.elements = 1234,
             .links = 56789,
             .form_factor_evaluations = 987654,
             .shaft_tests = 4321,
             .refinement_rounds = 7,
             .seconds_total = 1.5,
             .seconds_refine = 1.0,
             .seconds_iterate = 0.25,
             .peak_memory_bytes = 1 << 20,
             .stop_reason = StopReason::kMaxSeconds};
  r.all_targets_met = false;
  return r;
}

}  // namespace luxbound::api::testing

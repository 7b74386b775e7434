// What a result reports besides its ranges: each photometric luminaire as it was read, and the
// EN 12464-1 check of the scene's requirements (server/api/lighting_requirements.h), decided on
// the result's ranges.
#pragma once

#include "luxbound/scene.h"
#include "luxbound/v1/scene.pb.h"

namespace luxbound::api {

// Fills `result.luminaires` and `result.maintenance_factor` from `engine_scene` (the
// conversion of `scene`) and, when `scene` has requirements, `result.verdict` from `result`'s
// grids and surfaces. `guaranteed` says whether the result's ranges are (every criterion but
// the baselines).
void add_lighting_report(const luxbound::v1::Scene& scene, const luxbound::Scene& engine_scene,
                         bool guaranteed, luxbound::v1::SolveResult& result);

}  // namespace luxbound::api

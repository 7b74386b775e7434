// The built-in demo scene of `luxbound solve --demo`: a small office, also written out as
// scenes/demo-office.json (`luxbound solve --demo --dump-scene FILE`).
#pragma once

#include <string_view>

#include "luxbound/v1/scene.pb.h"

namespace luxbound::api {

// The id of the demo's work-plane grid.
inline constexpr std::string_view kDemoWorkplaneId = "workplane";

// A 6 m x 4 m x 3 m room (x in [0, 6], y in [0, 4], z in [0, 3]; floor reflectance 0.2,
// walls 0.5, ceiling 0.7, every side one polygon facing into the room), lit by four
// 0.6 m x 0.6 m ceiling panels (pure emitters, 1e-3 m below the ceiling, facing down) for
// about 500 lx on the work plane. A 1.6 m x 0.8 m desk top at 0.75 m (reflectance 0.4) near
// the middle, as two surfaces: its top facing up and its underside facing down. The grid
// kDemoWorkplaneId: 12 x 7 points at 0.8 m over the room less a 0.5 m margin to the walls,
// facing up (an EN 12464-1 task area).
luxbound::v1::Scene demo_office_scene();

}  // namespace luxbound::api

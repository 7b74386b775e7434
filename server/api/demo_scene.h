// The built-in demo scene of `luxbound solve --demo` and `make demo`: a small office lit by
// photometric luminaires, with an EN 12464-1 check of its task area, surrounding band, walls
// and ceiling. Also written out as scenes/demo-office.json (`luxbound solve --demo
// --dump-scene FILE`).
#pragma once

#include <string_view>

#include "luxbound/v1/scene.pb.h"

namespace luxbound::api {

// The id of the demo's work-plane grid (its task area).
inline constexpr std::string_view kDemoWorkplaneId = "workplane";

// A 6 m x 4 m x 3 m room (x in [0, 6], y in [0, 4], z in [0, 3]; floor reflectance 0.2,
// walls 0.5, ceiling 0.7, every side one polygon facing into the room) with a 1.6 m x 0.8 m
// desk top at 0.75 m (reflectance 0.4, two surfaces: its top facing up and its underside
// facing down). Lit by six recessed LED panels in a 3 x 2 array, 1 cm below the ceiling,
// aimed down: the synthetic photometry of scenes/luminaires/recessed-panel.ies at a 4000 lm
// package (flux override), maintenance factor 0.8. Grids at 0.8 m, facing up: the task area
// kDemoWorkplaneId (12 x 7 points over the room less a 0.5 m margin to the walls) and the
// surrounding band in that margin as four strips ("band_south", "band_north", "band_west",
// "band_east", points every 0.25 m). Requirements: offices (500 lx, U0 0.6; band 300 lx, 0.4;
// walls 75 lx, ceiling 50 lx, U0 0.1).
luxbound::v1::Scene demo_office_scene();

}  // namespace luxbound::api

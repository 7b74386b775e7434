// The EN 12464-1 requirements a scene names (luxbound.v1.LightingRequirements): their
// defaults, their validation, and the outputs they add to a solve.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "luxbound/scene.h"
#include "luxbound/v1/scene.pb.h"
#include "server/api/field_violation.h"

namespace luxbound::api {

// EN 12464-1's scale of maintained illuminances, lx (the steps between requirements).
inline constexpr double kIlluminanceScale[] = {20,  30,  50,   75,   100,  150,  200, 300,
                                               500, 750, 1000, 1500, 2000, 3000, 5000};
// Defaults: offices (writing, typing, reading, data processing), EN 12464-1:2021.
inline constexpr double kDefaultTaskLux = 500;
inline constexpr double kDefaultTaskUniformity = 0.6;
inline constexpr double kDefaultWallLux = 75;
inline constexpr double kDefaultCeilingLux = 50;
// Fixed by the standard for every task.
inline constexpr double kSurroundingUniformity = 0.4;
inline constexpr double kWallCeilingUniformity = 0.1;

// A scene's requirements with the defaults filled in.
struct Requirements {
  std::vector<std::string> task_grids, surrounding_grids, wall_surfaces, ceiling_surfaces;
  double task_lux = kDefaultTaskLux;
  double task_uniformity = kDefaultTaskUniformity;
  double surrounding_lux = 300;  // one step below task_lux on the scale
  double wall_lux = kDefaultWallLux;
  double ceiling_lux = kDefaultCeilingLux;
};

// The step below `task_lux` on kIlluminanceScale (the scale's least value for its least).
double surrounding_lux(double task_lux);

// The problems of `scene.requirements()`, with paths from "requirements": ids that name no
// grid or surface of the scene or repeat, a task_lux off the scale, a uniformity outside
// (0, 1], non-finite or negative illuminances.
std::vector<FieldViolation> validate_requirements(const luxbound::v1::Scene& scene);

// The requirements of a validated scene.
Requirements resolve_requirements(const luxbound::v1::LightingRequirements& requirements);

// `outputs` with the grids and surfaces the requirements name added (they are always solved).
// Empty outputs mean the engine's default (every point and grid, and every surface when the
// scene has neither); that default is spelt out before adding, so that it still holds.
luxbound::Outputs with_requirement_outputs(luxbound::Outputs outputs,
                                           const luxbound::v1::Scene& scene);

}  // namespace luxbound::api

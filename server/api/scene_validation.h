// Checks of a luxbound.v1.Scene and its Targets against the rules written in
// proto/luxbound/v1/scene.proto and the limits of client/scene_limits.h.
#pragma once

#include <vector>

#include "luxbound/v1/scene.pb.h"
#include "server/api/field_violation.h"

namespace luxbound::api {

// Every problem of `scene`, in field order, each with its field path relative to the Scene
// (e.g. "surfaces[2].polygons[0]: vertex 3 is reflex, the polygon is not convex"). Empty means
// the scene is valid and to_engine_scene will accept it. A scene without any luminaire is
// valid (every illuminance is then 0). Lists at most kMaxViolations problems plus one entry
// (with an empty field) counting the rest.
std::vector<FieldViolation> validate_scene(const luxbound::v1::Scene& scene);

// Every problem of `targets` (paths relative to the Targets, e.g. "budget.max_seconds"); the
// output ids must name surfaces, points and grids of `scene`. Does not validate the scene.
std::vector<FieldViolation> validate_targets(const luxbound::v1::Targets& targets,
                                             const luxbound::v1::Scene& scene);

}  // namespace luxbound::api

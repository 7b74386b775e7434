// luxbound.v1 Scene and Targets to the engine's model (luxbound/scene.h), after validation.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "luxbound/scene.h"
#include "luxbound/v1/scene.pb.h"
#include "server/api/field_violation.h"

namespace luxbound::api {

// Validates `scene` (validate_scene) and converts it: mesh faces become polygons after the
// surface's own polygons, normals are normalised, an unspecified role is kNormal. A scene with
// violations gives INVALID_ARGUMENT whose message lists them one per line as
// "field: description"; when `violations` is not null it receives them too (for a
// BadRequest), and is cleared on success.
absl::StatusOr<luxbound::Scene> to_engine_scene(const luxbound::v1::Scene& scene,
                                                std::vector<FieldViolation>* violations = nullptr);

// Validates `targets` against `scene` (validate_targets) and converts them, as
// to_engine_scene does: an unspecified criterion is kExhaustive, a budget field of 0 takes
// the engine's default (luxbound::Budget).
absl::StatusOr<luxbound::Targets> to_engine_targets(
    const luxbound::v1::Targets& targets, const luxbound::v1::Scene& scene,
    std::vector<FieldViolation>* violations = nullptr);

// The engine's criterion for an API one (CRITERION_UNSPECIFIED is kExhaustive).
Criterion to_engine_criterion(v1::Criterion criterion);

}  // namespace luxbound::api

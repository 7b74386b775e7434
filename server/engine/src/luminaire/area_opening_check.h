// What an AREA luminaire needs before its light can be bounded: an opening of non-zero area,
// and no surface touching it on its emitting side (there the illuminance has no finite bound:
// it grows like log(1 / distance) towards the opening's edge).
#pragma once

#include <cstddef>

#include "absl/status/status.h"
#include "luxbound/scene.h"

namespace luxbound {

// INVALID_ARGUMENT naming luminaires[i].model or luminaires[i].position.
absl::Status check_area_opening(const Scene& scene, size_t i);

}  // namespace luxbound

// What a camera sees of a photometric luminaire (which is not scene geometry): its luminous
// opening as a flat polygon facing along its aim, so that camera maps show where the light
// comes from.
#pragma once

#include <vector>

#include "luxbound/scene.h"
#include "luxbound/vec3.h"

namespace luxbound::render {

// Side of the square drawn for a luminaire whose file gives no opening, m.
inline constexpr double kLuminaireMarkerSide = 0.1;

// The opening centred at the photometric centre in the plane perpendicular to `aim`: a
// rectangle (length along the part of c0 perpendicular to aim, width across it), a disk as a
// 24-gon, or a kLuminaireMarkerSide square when the opening has no size. Counter-clockwise
// seen from its front, whose normal is `aim`.
std::vector<Vec3> luminaire_outline(const Luminaire& luminaire);

}  // namespace luxbound::render

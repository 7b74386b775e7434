// A scene's surfaces as an OBJ file and its MTL materials (bench/scaling --write-obj): what a
// CAD export of the generated offices would look like, for measuring `luxbound import` and
// the solves and maps on what it makes (issue 14). One group and one material per surface;
// Kd is the reflectance in grey, Ke the exitance over `exitance_per_ke` (the import's
// --scale-exitance). Points and grids have no OBJ form and are left out.
#pragma once

#include <filesystem>

#include "luxbound/v1/scene.pb.h"

namespace luxbound::bench {

// Writes `obj_path` and, beside it, the same name with the extension .mtl. False when a file
// cannot be written.
bool write_scene_obj(const luxbound::v1::Scene& scene, const std::filesystem::path& obj_path,
                     double exitance_per_ke = 1000);

}  // namespace luxbound::bench

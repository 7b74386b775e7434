// Scene files may name a luminaire's photometric file (ies_file, ldt_file) instead of holding
// its text; the command line reads them, relative to the scene file, and inlines them before
// solving or submitting (the service takes only text).
#pragma once

#include <string>

#include "absl/status/status.h"
#include "luxbound/v1/scene.pb.h"

namespace luxbound::client {

// Replaces every ies_file / ldt_file of `scene` by the file's text (ies / ldt). Errors are
// INVALID_ARGUMENT and name the field and the path: "luminaires[2].ies_file: cannot read
// \"downlight.ies\" (scenes/luminaires/downlight.ies): No such file or directory".
absl::Status inline_photometry_files(const std::string& scene_path, v1::Scene* scene);

}  // namespace luxbound::client

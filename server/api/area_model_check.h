// MODEL_AREA's own checks on a luminaire whose photometry parses: its file must give a flat
// luminous opening of non-zero area (an LM-63 rectangle or disk, an EULUMDAT luminous area).
#pragma once

#include <optional>
#include <string>

#include "luxbound/v1/scene.pb.h"

namespace luxbound::api {

// The reason to refuse `luminaires[i].model`, or nullopt when AREA can be used.
std::optional<std::string> area_model_problem(const v1::Luminaire& l);

}  // namespace luxbound::api

// The engine's solve result (luxbound/solve.h) as the API's luxbound.v1.SolveResult.
#pragma once

#include "luxbound/solve.h"
#include "luxbound/v1/scene.pb.h"

namespace luxbound::api {

// Every field of `result`, in the same order; the v1 stat that the engine does not count
// (shadow_rays) is 0.
luxbound::v1::SolveResult to_proto_result(const luxbound::SolveResult& result);

}  // namespace luxbound::api

// The engine's solve result (luxbound/solve.h) as the API's luxbound.v1.SolveResult.
#pragma once

#include "luxbound/solve.h"
#include "luxbound/v1/scene.pb.h"

namespace luxbound::client {

// Every field of `result`, in the same order. The engine's stats.refinement_rounds has no v1
// field and is dropped; the v1 stats that the engine does not count (shadow_rays,
// peak_memory_bytes) are 0.
luxbound::v1::SolveResult to_proto_result(const luxbound::SolveResult& result);

}  // namespace luxbound::client

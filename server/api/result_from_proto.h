// The API's luxbound.v1.SolveResult back to the engine's result type, so that a result from
// the server prints with the same summary and verdict code as a local solve.
#pragma once

#include "luxbound/solve.h"
#include "luxbound/v1/scene.pb.h"

namespace luxbound::api {

// The inverse of to_proto_result; no leaf elements come back (GetResult carries none).
luxbound::SolveResult from_proto_result(const luxbound::v1::SolveResult& result);

}  // namespace luxbound::api

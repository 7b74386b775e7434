// The lighting report of a result (server/api/lighting_report.h) for the terminal: each
// photometric luminaire as read, and the EN 12464-1 verdict with the ranges that decided it.
// `luxbound solve` and `luxbound result` print it after the summary.
#pragma once

#include <ostream>

#include "luxbound/v1/scene.pb.h"

namespace luxbound::client {

// Nothing for a result without luminaires and without a verdict.
void print_lighting_report(const luxbound::v1::SolveResult& result, std::ostream& out);

}  // namespace luxbound::client

// Evaluation of one validated luxbound-ff request, and its JSON output object.
#pragma once

#include "absl/status/statusor.h"
#include "ff_request.h"
#include "nlohmann/json.hpp"

namespace luxbound::ff {

// {"points": [{"F", "grad", "hessian", "singular"}...],
//  "bounds": {"min", "max", "linear_error", "path", "guaranteed"}}, keys in that order;
// "bounds" only when the request has a receiver. Errors are those of form_factor_bounds.
absl::StatusOr<nlohmann::ordered_json> evaluate(const FfRequest& request);

}  // namespace luxbound::ff

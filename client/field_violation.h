// One problem found in a request: which field, and what is wrong with it. The service turns a
// list of these into a google.rpc.BadRequest (AIP-193); the CLI prints them.
#pragma once

#include <span>
#include <string>

#include "absl/status/status.h"

namespace luxbound::client {

struct FieldViolation {
  // Path of the offending field relative to the validated message, e.g.
  // "surfaces[3].reflectance" or "outputs.points[0]"; empty for the message as a whole.
  std::string field;
  // What is wrong, e.g. "1.2 is outside [0, 1)".
  std::string description;

  bool operator==(const FieldViolation&) const = default;
};

// "field: description" (just the description when the field is empty).
std::string to_string(const FieldViolation& violation);

// INVALID_ARGUMENT whose message lists the violations one per line, in order, as
// to_string does. `violations` must not be empty.
absl::Status invalid_argument_error(std::span<const FieldViolation> violations);

}  // namespace luxbound::client

// One problem found in a request: which field, and what is wrong with it. The service turns a
// list of these into a google.rpc.BadRequest (AIP-193); the CLI prints them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"

namespace luxbound::api {

struct FieldViolation {
  // Path of the offending field relative to the validated message, e.g.
  // "surfaces[3].reflectance" or "outputs.points[0]"; empty for the message as a whole.
  std::string field;
  // What is wrong, e.g. "1.2 is outside [0, 1)".
  std::string description;

  bool operator==(const FieldViolation&) const = default;
};

// `v` in its shortest round-trip form, with JSON's names for the non-finite values ("NaN",
// "Infinity", "-Infinity"): what descriptions quote, so that 1.0000001e9 is not "1e+09".
std::string json_number(double v);

// "field: description" (just the description when the field is empty).
std::string to_string(const FieldViolation& violation);

// The entry that stands for `count` problems left out of a list: no field, the description
// "and {count} more problems not listed".
FieldViolation omitted_violations(int64_t count);

// The count of an entry made by omitted_violations (whatever its field, which a caller may
// have prefixed), else 0.
int64_t omitted_count(const FieldViolation& violation);

// The first of `violations`, at most `max_listed` and, after the first, at most `max_bytes` of
// field and description text in all, then, if any were left out, one omitted_violations entry
// counting them (with what an omitted_violations entry among them counted). So a huge list
// fits a bounded answer: a gRPC trailer, a terminal.
std::vector<FieldViolation> capped_violations(std::span<const FieldViolation> violations,
                                              size_t max_listed, size_t max_bytes = SIZE_MAX);

// INVALID_ARGUMENT whose message lists the violations one per line, in order, as
// to_string does. `violations` must not be empty.
absl::Status invalid_argument_error(std::span<const FieldViolation> violations);

}  // namespace luxbound::api

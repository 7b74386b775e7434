// Where a scene file's JSON has the wrong kind of value for a field: an array where an object
// (a message) belongs, an object or array where a number belongs, a single value where a list
// belongs. protobuf's JSON parser reports these, but at the wrong place: it flattens a nested
// array into the outer one, so an array at "vertices[0]" with 3 numbers is reported at
// "vertices[2]".
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "google/protobuf/descriptor.h"

namespace luxbound::api {

// The first field, in document order, whose JSON value is of a kind that cannot be read as
// that field, as "path: why", e.g.
// "surfaces[0].polygons[0].vertices[0]: is an array, but a luxbound.v1.Vec3 is a JSON object".
// Paths use the proto field names. Nothing when the shapes fit, when `json` is not valid JSON
// or nests deeper than 100 levels (the protobuf parser's own error is then the one to show).
// Unknown fields, null values and scalar values are protobuf's to judge.
std::optional<std::string> json_shape_problem(std::string_view json,
                                              const google::protobuf::Descriptor& message);

}  // namespace luxbound::api

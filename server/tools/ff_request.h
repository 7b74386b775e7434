// One luxbound-ff input line: parsing and validation of its JSON object into engine types.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "luxbound/form_factor_bounds.h"
#include "luxbound/polygon.h"
#include "luxbound/vec3.h"
#include "nlohmann/json.hpp"

namespace luxbound::ff {

// Most points one line may ask for (the line-length limit alone would allow ~150000).
inline constexpr std::size_t kMaxPointsPerLine = 100000;

struct FfRequest {
  ConvexPolygon emitter;
  std::optional<ConvexPolygon> receiver;  // a validated triangle or quad
  std::vector<Vec3> points;
  // Unit receiver normal at the points: the given "normal", else the receiver's normal.
  // Absent only when there is neither, which is allowed only without points.
  std::optional<Vec3> normal;
  BoundMethod method = BoundMethod::kExhaustive;
};

// Validates one parsed line. Errors are INVALID_ARGUMENT with a message that starts with the
// offending field's path, e.g. "points[2]: expected 3 numbers, got an array of 2" or
// "emitter: vertex 2 is reflex, the polygon is not convex".
absl::StatusOr<FfRequest> parse_request(const nlohmann::json& line);

}  // namespace luxbound::ff

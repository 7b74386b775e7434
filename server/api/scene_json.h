// Scene files: the proto3 JSON mapping of luxbound.v1.Scene, read with protobuf's own JSON
// parser (snake_case and lowerCamelCase field names both work; unknown fields are errors),
// and scenes and results written as JSON.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "luxbound/v1/scene.pb.h"

namespace luxbound::api {

// Parses a scene. Malformed JSON, unknown fields and wrongly typed values are
// INVALID_ARGUMENT with the parser's message, which names the field, e.g.
// "(surfaces[0]) bogus: Cannot find field.". A leading UTF-8 byte-order mark is skipped.
// Does not validate (see validate_scene).
absl::StatusOr<luxbound::v1::Scene> scene_from_json(std::string_view json);

// Reads and parses a scene file. A file that cannot be read gives the status of its errno
// (NOT_FOUND, PERMISSION_DENIED, ...); every message starts with the path.
absl::StatusOr<luxbound::v1::Scene> scene_from_file(const std::filesystem::path& path);

// A scene file: pretty-printed JSON with the proto field names (snake_case) and every
// primitive field, which scene_from_json reads back to an equal message. Empty only if
// protobuf's printer fails.
std::string scene_to_json(const luxbound::v1::Scene& scene);

// Pretty-printed JSON with the proto field names (snake_case) and every primitive field,
// zeros and falses included. Empty only if protobuf's printer fails, which it does not for
// messages that a parser could have produced.
std::string result_to_json(const luxbound::v1::SolveResult& result);

}  // namespace luxbound::api

// Fuzz target: a scene file's bytes through what `luxbound solve` and the service do before
// solving: JSON decoding, validation with field paths, conversion to the engine's scene, and
// the scene written back as JSON. Checks that validation and conversion agree, that a scene
// read back from its own JSON is the same scene, and that the JSON printed piece by piece
// (server/api/json_stream.h) is protobuf's, byte for byte.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/deterministic_bytes.h"
#include "fuzz/fuzz_check.h"
#include "google/protobuf/util/json_util.h"
#include "server/api/field_violation.h"
#include "server/api/json_stream.h"
#include "server/api/scene_conversion.h"
#include "server/api/scene_json.h"
#include "server/api/scene_validation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace api = luxbound::api;
  const std::string_view json(reinterpret_cast<const char*>(data), size);
  const absl::StatusOr<luxbound::v1::Scene> scene = api::scene_from_json(json);
  if (!scene.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(scene.status()), "a bad file is the caller's fault");
    FUZZ_CHECK(!scene.status().message().empty(), "every error says what is wrong");
    return 0;
  }
  const std::vector<api::FieldViolation> violations = api::validate_scene(*scene);
  std::vector<api::FieldViolation> conversion_violations;
  const absl::StatusOr<luxbound::Scene> engine_scene =
      api::to_engine_scene(*scene, &conversion_violations);
  FUZZ_CHECK(engine_scene.ok() == violations.empty(),
             "to_engine_scene accepts exactly the scenes validate_scene finds nothing in");
  FUZZ_CHECK(conversion_violations == violations, "both list the same problems");
  if (engine_scene.ok()) {
    const luxbound::v1::Targets no_targets;
    (void)api::to_engine_targets(no_targets, *scene);
  }

  const std::string written = api::scene_to_json(*scene);
  FUZZ_CHECK(!written.empty(), "a parsed scene can be printed");
  const absl::StatusOr<luxbound::v1::Scene> reread = api::scene_from_json(written);
  FUZZ_CHECK(reread.ok(), "a written scene can be read back");
  FUZZ_CHECK(luxbound::fuzz::exact_bytes(*reread) == luxbound::fuzz::exact_bytes(*scene),
             "a scene read back from its JSON is the same scene");
  // The piecewise printer behind scene_to_json against protobuf's own, with pieces of one and
  // two elements so that every long field of a small input goes through the splicing.
  std::string protobuf_json;
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  FUZZ_CHECK(google::protobuf::util::MessageToJsonString(*scene, &protobuf_json, options).ok(),
             "protobuf prints a parsed scene");
  FUZZ_CHECK(written == protobuf_json, "scene_to_json prints protobuf's bytes");
  for (int chunk : {1, 2}) {
    std::ostringstream pieces;
    FUZZ_CHECK(api::write_message_json(*scene, pieces, chunk).ok(), "the pieces print");
    FUZZ_CHECK(pieces.str() == protobuf_json, "printed in pieces, the same bytes");
  }
  return 0;
}

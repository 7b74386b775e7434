// Fuzz target: a scene file's bytes through what `luxbound solve` and the service do before
// solving: JSON decoding, validation with field paths, conversion to the engine's scene, and
// the scene written back as JSON. Checks that validation and conversion agree and that a
// scene read back from its own JSON is the same scene.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/deterministic_bytes.h"
#include "fuzz/fuzz_check.h"
#include "server/api/field_violation.h"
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
  return 0;
}

#include "client/scene_source.h"

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "client/exit_codes.h"
#include "server/api/demo_scene.h"
#include "server/api/scene_json.h"

namespace luxbound::client {

std::string describe(const SceneSource& source) {
  return source.demo ? "the built-in demo scene" : source.path;
}

int read_scene(const SceneSource& source, v1::Scene* scene, std::ostream& err) {
  if (source.demo) {
    *scene = api::demo_office_scene();
    return kExitOk;
  }
  if (source.path.empty()) {
    err << "luxbound: give a SCENE file or --demo (see --help)\n";
    return kExitInvalidInput;
  }
  absl::StatusOr<v1::Scene> read = api::scene_from_file(source.path);
  if (read.ok()) {
    *scene = *std::move(read);
    return kExitOk;
  }
  // Unreadable JSON is an invalid scene; a file that cannot be opened is not.
  if (absl::IsInvalidArgument(read.status())) {
    err << "luxbound: invalid scene: " << read.status().message() << "\n";
    return kExitInvalidInput;
  }
  err << "luxbound: " << read.status().message() << "\n";
  return kExitError;
}

}  // namespace luxbound::client

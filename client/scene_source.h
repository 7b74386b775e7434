// Where a command's scene comes from: a scene file or the built-in demo (`solve`, `submit`).
#pragma once

#include <ostream>
#include <string>

#include "luxbound/v1/scene.pb.h"

namespace luxbound::client {

struct SceneSource {
  std::string path;   // a scene file (proto3 JSON of luxbound.v1.Scene)
  bool demo = false;  // api::demo_office_scene() instead of a file
};

// How messages name the source: the path, or "the built-in demo scene".
std::string describe(const SceneSource& source);

// Reads the scene into `scene` and returns kExitOk, or prints why not to `err` and returns
// the exit code: kExitInvalidInput for unreadable JSON or no source at all, kExitError for a
// file that cannot be read.
int read_scene(const SceneSource& source, luxbound::v1::Scene* scene, std::ostream& err);

}  // namespace luxbound::client

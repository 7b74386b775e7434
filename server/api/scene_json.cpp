#include "server/api/scene_json.h"

#include <cerrno>
#include <cstdio>
#include <memory>
#include <sstream>
#include <utility>

#include "absl/strings/str_cat.h"
#include "google/protobuf/util/json_util.h"
#include "server/api/json_shape.h"
#include "server/api/json_stream.h"

namespace luxbound::api {
namespace {

namespace pbutil = google::protobuf::util;

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// Pretty-printed, proto field names, every primitive field; empty if the printer fails.
std::string message_to_json(const google::protobuf::Message& message) {
  std::ostringstream json;
  if (!write_message_json(message, json).ok()) return "";
  return std::move(json).str();
}

}  // namespace

absl::StatusOr<v1::Scene> scene_from_json(std::string_view json) {
  // Editors on Windows start UTF-8 files with a byte-order mark, which JSON parsers may skip
  // (RFC 8259, section 8.1) and protobuf's does not.
  if (json.starts_with(kUtf8ByteOrderMark)) json.remove_prefix(kUtf8ByteOrderMark.size());
  v1::Scene scene;
  pbutil::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const pbutil::Status status = pbutil::JsonStringToMessage(
      google::protobuf::StringPiece(json.data(), json.size()), &scene, options);
  if (!status.ok()) {
    // protobuf misplaces a value of the wrong kind (see json_shape.h): name the right field.
    if (auto problem = json_shape_problem(json, *v1::Scene::descriptor())) {
      return absl::InvalidArgumentError(*problem);
    }
    return absl::InvalidArgumentError(status.message().ToString());
  }
  return scene;
}

absl::StatusOr<v1::Scene> scene_from_file(const std::filesystem::path& path) {
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (file == nullptr)
    return absl::ErrnoToStatus(errno, absl::StrCat(path.string(), ": cannot open"));
  std::string json;
  char buffer[1 << 16];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) json.append(buffer, n);
  if (std::ferror(file.get())) {
    return absl::ErrnoToStatus(errno, absl::StrCat(path.string(), ": cannot read"));
  }
  absl::StatusOr<v1::Scene> scene = scene_from_json(json);
  if (!scene.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path.string(), ": ", std::string(scene.status().message())));
  }
  return scene;
}

std::string scene_to_json(const v1::Scene& scene) { return message_to_json(scene); }

std::string result_to_json(const v1::SolveResult& result) { return message_to_json(result); }

}  // namespace luxbound::api

// Fuzz target: `luxbound import` on an OBJ file and its MTL file. The input is the OBJ text,
// optionally followed by a line "#--mtl--" and the text of model.mtl, written beside it (so
// "mtllib model.mtl" finds it). Checks the importer's promises: what it imports is a valid
// scene, and what the strict pre-scan refuses is never imported.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

#include "client/obj_import.h"
#include "client/obj_text_check.h"
#include "fuzz/fuzz_check.h"
#include "fuzz/scratch_dir.h"
#include "server/api/scene_validation.h"

namespace {

constexpr std::string_view kMtlSeparator = "\n#--mtl--\n";

void write_file(const std::filesystem::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  FUZZ_CHECK(out.good(), "the scratch folder is writable");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace client = luxbound::client;
  namespace api = luxbound::api;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const size_t separator = input.find(kMtlSeparator);
  const std::string_view obj = input.substr(0, separator);
  const std::string_view mtl = separator == std::string_view::npos
                                   ? std::string_view()
                                   : input.substr(separator + kMtlSeparator.size());

  const std::filesystem::path& dir = luxbound::fuzz::scratch_dir();
  const std::filesystem::path obj_path = dir / "model.obj";
  write_file(obj_path, obj);
  const std::filesystem::path mtl_path = dir / "model.mtl";
  if (separator == std::string_view::npos) {
    std::filesystem::remove(mtl_path);
  } else {
    write_file(mtl_path, mtl);
    (void)client::check_mtl_text(mtl, "model.mtl");
  }

  const absl::StatusOr<client::ObjTextCheck> text_check = client::check_obj_text(obj, "model.obj");
  const absl::StatusOr<client::ObjImport> imported = client::import_obj_file(obj_path);
  if (!text_check.ok()) {
    FUZZ_CHECK(!imported.ok(), "what the pre-scan refuses is not imported");
  }
  if (!imported.ok()) {
    FUZZ_CHECK(!imported.status().message().empty(), "every error says what is wrong");
    return 0;
  }
  FUZZ_CHECK(api::validate_scene(imported->scene).empty(), "an imported scene is valid");
  FUZZ_CHECK(imported->stats.polygons > 0, "an import has at least one polygon");
  return 0;
}

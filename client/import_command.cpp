#include "client/import_command.h"

#include <cmath>

#include "CLI/CLI.hpp"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "client/solve_command.h"
#include "client/text_file.h"
#include "server/api/json_stream.h"
#include "server/api/text_escape.h"

namespace luxbound::client {
namespace {

// A finite number above `min` (or at least `min` when `inclusive`).
CLI::Validator number_check(double min, bool inclusive, const std::string& description) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        double x = 0;
        const bool ok = CLI::detail::lexical_cast(value, x) && std::isfinite(x) &&
                        (inclusive ? x >= min : x > min);
        return ok ? "" : "must be a number " + description + ", got " + value;
      },
      description, "NUMBER");
}

// "1 surface", "2 surfaces".
std::string count(int n, const char* noun) { return absl::StrCat(n, " ", noun, n == 1 ? "" : "s"); }

}  // namespace

CLI::App* add_import_subcommand(CLI::App& app, ImportCommandOptions& options) {
  CLI::App* import = app.add_subcommand(
      "import",
      "Convert an OBJ file and its MTL materials to a scene file: each object or group (split "
      "by material) becomes a surface, Kd its reflectance and Ke its exitance. Add calculation "
      "grids or points to the JSON by hand.");
  import->footer(
      "Exit status: 0 imported (warnings or not), 1 a file that cannot be read or written, 2 an "
      "OBJ file that cannot be imported or a bad flag.");
  import->add_option("FILE", options.obj_path, "the OBJ file (MTL files are read beside it)")
      ->required();
  import
      ->add_option("--out", options.out_path,
                   "write the scene (JSON of luxbound.v1.Scene) to SCENE.json instead of stdout")
      ->type_name("SCENE.json");
  import
      ->add_option("--scale-exitance", options.import.exitance_per_ke,
                   "luminous exitance per unit of Ke luminance (0.2126 R + 0.7152 G + 0.0722 B), "
                   "lm/m^2")
      ->type_name("S")
      ->check(number_check(0, /*inclusive=*/true, ">= 0"))
      ->capture_default_str();
  import
      ->add_option("--unit-scale", options.import.unit_scale,
                   "metres per OBJ unit, e.g. 0.001 for a file in millimetres")
      ->type_name("M")
      ->check(number_check(0, /*inclusive=*/false, "> 0"))
      ->capture_default_str();
  return import;
}

int run_import_command(const ImportCommandOptions& options, std::ostream& out, std::ostream& err) {
  absl::StatusOr<ObjImport> imported = import_obj_file(options.obj_path, options.import);
  if (!imported.ok()) {
    // An OBJ file the reader rejects is invalid input; one that cannot be opened is not.
    if (absl::IsInvalidArgument(imported.status())) {
      err << "luxbound: invalid OBJ file: " << imported.status().message() << "\n";
      return kExitInvalidInput;
    }
    err << "luxbound: " << imported.status().message() << "\n";
    return kExitError;
  }
  // Warnings quote group and material names as the file has them, control characters too.
  for (const std::string& warning : imported->warnings) {
    err << "luxbound: warning: " << api::escape_control_characters(warning) << "\n";
  }
  const absl::Status written = options.out_path.empty()
                                   ? api::write_message_json(imported->scene, out)
                                   : write_json_file(options.out_path, imported->scene);
  if (!written.ok()) {
    err << "luxbound: " << written.message() << "\n";
    return kExitError;
  }
  const ObjImportStats& stats = imported->stats;
  err << "luxbound: imported " << options.obj_path << ": "
      << count(imported->scene.surfaces_size(), "surface") << " (" << stats.emitting_surfaces
      << " emitting), " << count(stats.polygons, "polygon") << " from "
      << count(stats.faces_read, "face") << " (" << stats.faces_triangulated << " triangulated, "
      << stats.faces_skipped << " degenerate skipped)";
  if (!options.out_path.empty()) err << "; wrote " << options.out_path;
  err << "\n";
  return kExitOk;
}

}  // namespace luxbound::client

#include "client/solve_command.h"

#include <string_view>
#include <vector>

#include "CLI/CLI.hpp"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "client/lighting_report_text.h"
#include "client/solve_summary.h"
#include "client/text_file.h"
#include "luxbound/solve.h"
#include "server/api/field_violation.h"
#include "server/api/lighting_report.h"
#include "server/api/result_conversion.h"
#include "server/api/scene_conversion.h"

namespace luxbound::client {
namespace {

// Problems printed at most: a screenful, then a count of the rest.
constexpr size_t kMaxPrintedViolations = 50;

void print_violations(std::string_view header, const std::vector<api::FieldViolation>& violations,
                      std::ostream& err) {
  err << "luxbound: " << header << "\n";
  for (const api::FieldViolation& v : api::capped_violations(violations, kMaxPrintedViolations)) {
    err << "  " << to_string(v) << "\n";
  }
}

}  // namespace

CLI::App* add_solve_subcommand(CLI::App& app, SolveCommandOptions& options) {
  CLI::App* solve = app.add_subcommand(
      "solve",
      "Solve a scene in-process (no server) and print per-surface and per-grid E_min, E_avg, "
      "E_max and U0 ranges, the worst point and whether the targets were met. The ranges are "
      "guaranteed bounds except with the baseline criteria hanrahan and lischinski.");
  CLI::Option* scene = solve->add_option("SCENE", options.scene.path,
                                         "scene file: the proto3 JSON of luxbound.v1.Scene "
                                         "(proto/luxbound/v1/scene.proto)");
  CLI::Option* demo = solve->add_flag(
      "--demo", options.scene.demo,
      "solve the built-in demo office instead: 6 m x 4 m x 3 m, six photometric recessed "
      "panels, a desk, a 12 x 7 work-plane grid at 0.8 m and its surrounding band, with the "
      "EN 12464-1 verdict on maintained values");
  scene->excludes(demo);
  solve
      ->add_option("--dump-scene", options.dump_scene_path,
                   "with --demo: write the demo scene as a scene file (JSON) to FILE and exit "
                   "without solving (this is how scenes/demo-office.json is made)")
      ->type_name("FILE")
      ->needs(demo);
  add_target_flags(*solve, options.targets);
  solve
      ->add_option("--threads", options.threads,
                   "oneTBB worker threads for the solve (the result is the same for any count; "
                   "default: the machine's hardware threads)")
      ->type_name("N")
      ->check(positive_number())
      ->capture_default_str();
  solve->add_flag("--no-clusters", options.no_clusters,
                  "link each receiver to every source polygon instead of to clusters of distant "
                  "ones (the solver before cluster linking, for comparisons; the ranges are "
                  "guaranteed either way)");
  solve
      ->add_option("--out", options.out_path,
                   "write the result (JSON of luxbound.v1.SolveResult, proto field names) to FILE")
      ->type_name("FILE");
  return solve;
}

int run_solve_command(const SolveCommandOptions& options, std::ostream& out, std::ostream& err) {
  const std::string source = describe(options.scene);
  v1::Scene scene;
  if (const int code = read_scene(options.scene, &scene, err); code != kExitOk) return code;

  if (!options.dump_scene_path.empty()) {
    if (absl::Status s = write_json_file(options.dump_scene_path, scene); !s.ok()) {
      err << "luxbound: " << s.message() << "\n";
      return kExitError;
    }
    err << "luxbound: wrote " << source << " to " << options.dump_scene_path << "\n";
    return kExitOk;
  }

  std::vector<api::FieldViolation> violations;
  absl::StatusOr<Scene> engine_scene = api::to_engine_scene(scene, &violations);
  if (!engine_scene.ok()) {
    if (violations.empty()) {
      err << "luxbound: " << engine_scene.status().message() << "\n";
      return kExitError;
    }
    print_violations(absl::StrCat("invalid scene: ", source), violations, err);
    return kExitInvalidInput;
  }
  absl::StatusOr<Targets> targets =
      api::to_engine_targets(make_targets(options.targets), scene, &violations);
  if (!targets.ok()) {
    if (violations.empty()) {
      err << "luxbound: " << targets.status().message() << "\n";
      return kExitError;
    }
    for (api::FieldViolation& v : violations) v.field = flag_of(v.field);
    print_violations("invalid options:", violations, err);
    return kExitInvalidInput;
  }

  SolveOptions solve_options;
  solve_options.threads = options.threads;
  solve_options.cluster_linking = !options.no_clusters;
  int round = 0;
  solve_options.on_progress = [&](const Progress& p) {
    err << absl::StrFormat(
               "round %d: %d elements, %d links, widest range %.4g lx, %.0f%% of outputs meet "
               "the target",
               round++, p.elements, p.links, p.widest_range_lux, 100 * p.fraction_met)
        << std::endl;
  };
  absl::StatusOr<SolveResult> result = solve(*engine_scene, *targets, solve_options);
  if (!result.ok()) {
    if (absl::IsInvalidArgument(result.status())) {
      err << "luxbound: invalid scene: " << source << "\n  " << result.status().message() << "\n";
      return kExitInvalidInput;
    }
    err << "luxbound: solve failed: " << result.status() << "\n";
    return kExitError;
  }

  v1::SolveResult proto_result = api::to_proto_result(*result);
  api::add_lighting_report(scene, *engine_scene, criterion_is_guaranteed(targets->criterion),
                           proto_result);
  int exit_code = kExitOk;
  if (!options.out_path.empty()) {
    if (absl::Status s = write_json_file(options.out_path, proto_result); !s.ok()) {
      err << "luxbound: " << s.message() << "\n";
      exit_code = kExitError;
    }
  }
  print_solve_summary(*engine_scene, *targets, *result, out);
  print_lighting_report(proto_result, out);
  if (exit_code == kExitOk && !options.out_path.empty()) {
    out << "result written to " << options.out_path << "\n";
  }
  return exit_code;
}

}  // namespace luxbound::client

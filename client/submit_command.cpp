#include "client/submit_command.h"

#include <algorithm>
#include <vector>

#include "CLI/CLI.hpp"
#include "absl/strings/match.h"
#include "client/exit_codes.h"
#include "client/watch_command.h"
#include "luxbound/v1/service.grpc.pb.h"
#include "server/api/field_violation.h"

namespace luxbound::client {
namespace {

constexpr char kTargetsPrefix[] = "targets.";

// Request fields as the command line spells them: targets as flags, request_id as
// --request-id; scene paths stay as the server wrote them ("scene.surfaces[0]...").
std::string command_line_field(const std::string& field) {
  if (absl::StartsWith(field, kTargetsPrefix)) {
    const std::string flag = flag_of(field.substr(sizeof kTargetsPrefix - 1));
    if (absl::StartsWith(flag, "--")) return flag;
  }
  if (field == "request_id") return "--request-id";
  return field;
}

int report_rejection(const grpc::Status& status, const SubmitCommandOptions& options,
                     const ServiceConnection& connection, std::ostream& err) {
  const std::vector<api::FieldViolation> violations = field_violations(status);
  if (violations.empty()) return connection.report(status, "submit the job", err);
  const bool scene_only = std::all_of(violations.begin(), violations.end(), [](const auto& v) {
    return v.field == "scene" || absl::StartsWith(v.field, "scene.");
  });
  err << "luxbound: " << (scene_only ? "invalid scene: " : "invalid request: ")
      << describe(options.scene) << " (rejected by the server at " << connection.address() << ")\n";
  for (api::FieldViolation v : violations) {
    v.field = command_line_field(v.field);
    err << "  " << to_string(v) << "\n";
  }
  return kExitInvalidInput;
}

}  // namespace

CLI::App* add_submit_subcommand(CLI::App& app, SubmitCommandOptions& options) {
  CLI::App* submit = app.add_subcommand(
      "submit",
      "Queue a solve of a scene on the server and print its job name (jobs/{id}) as the first "
      "line; with --wait, follow it as `watch` does until it ends. The targets apply to every "
      "point and grid of the scene (to every surface when it has neither), as with `solve`.");
  submit->footer(
      "Exit status: 0 the job was stored (with --wait: it SUCCEEDED), 1 an error (or with "
      "--wait: it FAILED or was CANCELLED), 2 invalid input (the server's field violations are "
      "printed).");
  CLI::Option* scene = submit->add_option("SCENE", options.scene.path,
                                          "scene file: the proto3 JSON of luxbound.v1.Scene "
                                          "(proto/luxbound/v1/scene.proto)");
  CLI::Option* demo = submit->add_flag("--demo", options.scene.demo,
                                       "submit the built-in demo office (see `solve --demo`)");
  scene->excludes(demo);
  add_target_flags(*submit, options.targets);
  submit
      ->add_option("--request-id", options.request_id,
                   "idempotency key, e.g. a UUID (1 to 128 printable ASCII characters, no "
                   "spaces): a retry with the same key returns the first job instead of "
                   "queuing another")
      ->type_name("ID");
  submit->add_flag("--wait", options.wait,
                   "follow the job until it ends (progress on stderr, outcome on stdout)");
  add_server_flag(*submit, options.service);
  return submit;
}

int run_submit_command(const SubmitCommandOptions& options, std::ostream& out, std::ostream& err) {
  v1::SubmitJobRequest request;
  if (const int code = read_scene(options.scene, request.mutable_scene(), err); code != kExitOk) {
    return code;
  }
  *request.mutable_targets() = make_targets(options.targets);
  request.set_request_id(options.request_id);

  const ServiceConnection connection(options.service);
  if (!connection.setup().ok()) return connection.report_setup(err);
  auto stub = v1::LightingAnalysis::NewStub(connection.channel());
  grpc::ClientContext context;
  ServiceConnection::set_unary_deadline(&context);
  v1::Job job;
  const grpc::Status status = stub->SubmitJob(&context, request, &job);
  if (status.error_code() == grpc::StatusCode::INVALID_ARGUMENT) {
    return report_rejection(status, options, connection, err);
  }
  if (!status.ok()) return connection.report(status, "submit the job", err);
  out << job.name() << std::endl;  // flushed: scripts read it while --wait runs
  if (!options.wait) return kExitOk;
  return watch_job(connection, job.name(), progress_style_for_stderr(), out, err);
}

}  // namespace luxbound::client

#include "client/job_commands.h"

#include "CLI/CLI.hpp"
#include "absl/strings/str_format.h"
#include "absl/time/time.h"
#include "client/exit_codes.h"
#include "client/job_format.h"
#include "luxbound/v1/service.grpc.pb.h"
#include "server/api/text_escape.h"

namespace luxbound::client {
namespace {

CLI::Option* add_job_argument(CLI::App& command, std::string& job) {
  return command.add_option("JOB", job, "the job name, jobs/{id}")->required();
}

std::string created(const v1::Job& job) {
  const absl::Time t = absl::FromUnixSeconds(job.create_time().seconds());
  return absl::FormatTime("%Y-%m-%d %H:%M:%SZ", t, absl::UTCTimeZone());
}

// "42% met, round 3" while a job has progress; the outcome's share once it ended.
std::string progress_cell(const v1::Job& job) {
  if (!job.has_progress() || job.progress().phase() == v1::JobProgress::PHASE_UNSPECIFIED) {
    return "-";
  }
  return absl::StrFormat("%.0f%% met, round %d", 100 * job.progress().fraction_met(),
                         job.progress().round());
}

}  // namespace

CLI::App* add_cancel_subcommand(CLI::App& app, JobCommandOptions& options) {
  CLI::App* cancel = app.add_subcommand(
      "cancel",
      "Cancel a job: a QUEUED one ends CANCELLED at once, a RUNNING one at the solver's next "
      "round (`watch` shows when).");
  add_job_argument(*cancel, options.job);
  add_server_flag(*cancel, options.service);
  return cancel;
}

CLI::App* add_delete_subcommand(CLI::App& app, JobCommandOptions& options) {
  CLI::App* remove = app.add_subcommand(
      "delete",
      "Delete a finished job (SUCCEEDED, FAILED or CANCELLED) with its scene and result.");
  add_job_argument(*remove, options.job);
  add_server_flag(*remove, options.service);
  return remove;
}

CLI::App* add_list_subcommand(CLI::App& app, ListCommandOptions& options) {
  CLI::App* list = app.add_subcommand(
      "list",
      "List the server's jobs, oldest first: name, state (RUNNING* = cancel requested), "
      "creation time (UTC), progress and scene name.");
  list->add_option_function<std::vector<std::string>>(
          "--state",
          [&options](const std::vector<std::string>& names) {
            for (const std::string& name : names) {
              if (auto state = state_from_name(name)) options.states.push_back(*state);
            }
          },
          "only jobs in this state: queued, running, succeeded, failed or cancelled (repeat "
          "for several)")
      ->type_name("STATE")
      ->check(CLI::Validator(
          [](std::string& name) -> std::string {
            return state_from_name(name) ? "" : "is not a job state: " + name;
          },
          ""));
  list->add_option("--page-size", options.page_size, "jobs per page, 1 to 1000 (default 50)")
      ->type_name("N")
      ->check(CLI::Range(1, 1000));
  list->add_flag("--all", options.all, "every page, not just the first");
  add_server_flag(*list, options.service);
  return list;
}

int run_cancel_command(const JobCommandOptions& options, std::ostream& out, std::ostream& err) {
  const ServiceConnection connection(options.service);
  if (!connection.setup().ok()) return connection.report_setup(err);
  auto stub = v1::LightingAnalysis::NewStub(connection.channel());
  grpc::ClientContext context;
  ServiceConnection::set_unary_deadline(&context);
  v1::CancelJobRequest request;
  request.set_name(options.job);
  v1::Job job;
  if (grpc::Status s = stub->CancelJob(&context, request, &job); !s.ok()) {
    return connection.report(s, "cancel " + options.job, err);
  }
  out << (is_terminal(job.state())
              ? outcome_line(job)
              : api::escape_control_characters(job.name()) + " " + progress_line(job))
      << "\n";
  return kExitOk;
}

int run_delete_command(const JobCommandOptions& options, std::ostream& out, std::ostream& err) {
  const ServiceConnection connection(options.service);
  if (!connection.setup().ok()) return connection.report_setup(err);
  auto stub = v1::LightingAnalysis::NewStub(connection.channel());
  grpc::ClientContext context;
  ServiceConnection::set_unary_deadline(&context);
  v1::DeleteJobRequest request;
  request.set_name(options.job);
  google::protobuf::Empty empty;
  if (grpc::Status s = stub->DeleteJob(&context, request, &empty); !s.ok()) {
    return connection.report(s, "delete " + options.job, err);
  }
  out << "deleted " << options.job << "\n";
  return kExitOk;
}

int run_list_command(const ListCommandOptions& options, std::ostream& out, std::ostream& err) {
  const ServiceConnection connection(options.service);
  if (!connection.setup().ok()) return connection.report_setup(err);
  auto stub = v1::LightingAnalysis::NewStub(connection.channel());
  v1::ListJobsRequest request;
  request.set_page_size(options.page_size);
  for (v1::Job::State state : options.states) request.add_states(state);
  for (bool first = true;; first = false) {
    grpc::ClientContext context;
    ServiceConnection::set_unary_deadline(&context);
    v1::ListJobsResponse page;
    if (grpc::Status s = stub->ListJobs(&context, request, &page); !s.ok()) {
      return connection.report(s, "list the jobs", err);
    }
    if (first) {  // after the first answer: a refused call prints no table
      out << absl::StrFormat("%-22s %-10s %-20s %-20s %s\n", "JOB", "STATE", "CREATED", "PROGRESS",
                             "SCENE");
    }
    for (const v1::Job& job : page.jobs()) {
      std::string state = state_name(job.state());
      if (job.cancel_requested() && !is_terminal(job.state())) state += "*";
      // Scene names are the submitters' free text: no newline or escape sequence reaches
      // the terminal as such.
      out << absl::StrFormat("%-22s %-10s %-20s %-20s %s\n",
                             api::escape_control_characters(job.name()), state, created(job),
                             progress_cell(job), api::escape_control_characters(job.scene_name()));
    }
    if (page.next_page_token().empty()) break;
    if (!options.all) {
      err << "luxbound: more jobs on the next pages: list them with --all\n";
      break;
    }
    request.set_page_token(page.next_page_token());
  }
  return kExitOk;
}

}  // namespace luxbound::client

#include "client/watch_command.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "CLI/CLI.hpp"
#include "client/exit_codes.h"
#include "client/job_format.h"
#include "luxbound/v1/service.grpc.pb.h"

namespace luxbound::client {

CLI::App* add_watch_subcommand(CLI::App& app, WatchCommandOptions& options) {
  CLI::App* watch = app.add_subcommand(
      "watch",
      "Follow a job's progress until it ends: phase, round, elements, links, widest range, "
      "share of outputs that meet their target, elapsed time and ETA (a bar on a terminal, one "
      "line per change otherwise, on stderr); then its outcome on stdout.");
  watch->footer("Exit status: 0 the job SUCCEEDED, 1 it FAILED or was CANCELLED, or an error.");
  watch->add_option("JOB", options.job, "the job name, jobs/{id} (as submit prints it)")
      ->required();
  add_server_flag(*watch, options.service);
  return watch;
}

ProgressStyle progress_style_for_stderr() {
  ProgressStyle style;
  const char* term = std::getenv("TERM");
  style.bar = isatty(STDERR_FILENO) == 1 && (term == nullptr || std::strcmp(term, "dumb") != 0);
  winsize size{};
  if (style.bar && ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) {
    style.width = size.ws_col;
  }
  return style;
}

int watch_job(const ServiceConnection& connection, const std::string& job, ProgressStyle style,
              std::ostream& out, std::ostream& err) {
  auto stub = v1::LightingAnalysis::NewStub(connection.channel());
  // No deadline: a solve can take hours; keepalive notices a dead server.
  grpc::ClientContext context;
  v1::WatchJobRequest request;
  request.set_name(job);
  std::unique_ptr<grpc::ClientReader<v1::WatchJobResponse>> reader =
      stub->WatchJob(&context, request);
  v1::WatchJobResponse response;
  v1::Job last;
  bool any = false, bar_shown = false;
  std::string last_line;
  while (reader->Read(&response)) {
    last = response.job();
    any = true;
    if (is_terminal(last.state())) break;
    if (style.bar) {
      // \r and "erase to the end of the line" redraw the bar in place.
      err << "\r\x1b[K" << progress_bar(last, style.width - 1) << std::flush;
      bar_shown = true;
    }
    std::string line = progress_line(last);
    if (!style.bar && line != last_line) err << line << std::endl;
    last_line = std::move(line);
  }
  // The server ends the stream after the terminal message; drain it to read the status.
  while (reader->Read(&response)) {
  }
  const grpc::Status status = reader->Finish();
  if (bar_shown) err << "\r\x1b[K" << last_line << std::endl;
  if (any && is_terminal(last.state())) {
    out << outcome_line(last) << std::endl;
    return last.state() == v1::Job::SUCCEEDED ? kExitOk : kExitError;
  }
  if (!status.ok()) return connection.report(status, "watch " + job, err);
  err << "luxbound: the watch of " << job << " ended before the job did\n";
  return kExitError;
}

int run_watch_command(const WatchCommandOptions& options, std::ostream& out, std::ostream& err) {
  const ServiceConnection connection(options.service);
  if (!connection.setup().ok()) return connection.report_setup(err);
  return watch_job(connection, options.job, progress_style_for_stderr(), out, err);
}

}  // namespace luxbound::client

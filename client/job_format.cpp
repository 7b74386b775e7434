#include "client/job_format.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "server/api/text_escape.h"

namespace luxbound::client {
namespace {

using v1::Job;
using v1::JobProgress;

double seconds_between(const google::protobuf::Timestamp& from,
                       const google::protobuf::Timestamp& to) {
  return static_cast<double>(to.seconds() - from.seconds()) + (to.nanos() - from.nanos()) * 1e-9;
}

std::string phase_name(JobProgress::Phase phase) {
  switch (phase) {
    case JobProgress::PHASE_LINKING:
      return "linking";
    case JobProgress::PHASE_REFINING:
      return "refining";
    default:
      return "starting";
  }
}

// Counts, widest range, share met, elapsed time and ETA (when known), joined by `separator`.
std::string progress_details(const JobProgress& p, const char* separator) {
  std::string text = absl::StrFormat(
      "%d elements%s%d links%swidest range %.4g lx%s%.0f%% of outputs met%selapsed %s",
      p.elements(), separator, p.links(), separator, p.widest_range_lux(), separator,
      100 * p.fraction_met(), separator, format_duration(p.elapsed_seconds()));
  if (p.has_eta_seconds()) {
    absl::StrAppend(&text, separator, "ETA ", format_duration(p.eta_seconds()));
  }
  return text;
}

}  // namespace

std::string state_name(Job::State state) {
  const std::string& name = Job::State_Name(state);
  return name.empty() ? absl::StrCat("STATE_", static_cast<int>(state)) : name;
}

std::optional<Job::State> state_from_name(std::string_view name) {
  std::string upper(name);
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  Job::State state;
  if (!Job::State_Parse(upper, &state) || state == Job::STATE_UNSPECIFIED) return std::nullopt;
  return state;
}

bool is_terminal(Job::State state) {
  return state == Job::SUCCEEDED || state == Job::FAILED || state == Job::CANCELLED;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
  if (seconds < 1) return absl::StrFormat("%.2f s", seconds);
  if (seconds < 10) return absl::StrFormat("%.1f s", seconds);
  if (seconds < 60) return absl::StrFormat("%.0f s", seconds);
  const int64_t s = static_cast<int64_t>(std::llround(seconds));
  if (s < 3600) return absl::StrFormat("%d min %02d s", s / 60, s % 60);
  return absl::StrFormat("%d h %02d min", s / 3600, (s % 3600) / 60);
}

std::string progress_line(const Job& job) {
  std::string line = state_name(job.state());
  if (job.cancel_requested() && !is_terminal(job.state())) line += " (cancel requested)";
  if (!job.has_progress() || job.progress().phase() == JobProgress::PHASE_UNSPECIFIED) {
    if (job.state() == Job::QUEUED) return line + ": waiting for a worker";
    if (job.state() == Job::RUNNING) return line + ": before the first round";
    return line;
  }
  const JobProgress& p = job.progress();
  return absl::StrCat(line, " ", phase_name(p.phase()), ", round ", p.round(), ": ",
                      progress_details(p, ", "));
}

std::string progress_bar(const Job& job, int width) {
  const JobProgress& p = job.progress();
  const bool has_round = job.has_progress() && p.phase() != JobProgress::PHASE_UNSPECIFIED;
  double done = p.fraction_met();
  if (p.has_eta_seconds() && p.elapsed_seconds() + p.eta_seconds() > 0) {
    done = p.elapsed_seconds() / (p.elapsed_seconds() + p.eta_seconds());
  }
  done = std::clamp(done, 0.0, 1.0);
  constexpr int kBarCells = 16;
  const int filled = static_cast<int>(std::lround(done * kBarCells));
  std::string text =
      absl::StrCat("[", std::string(filled, '#'), std::string(kBarCells - filled, '-'), "] ",
                   absl::StrFormat("%3.0f%%", 100 * done), "  ");
  if (!has_round || job.state() != Job::RUNNING || job.cancel_requested()) {
    absl::StrAppend(&text, progress_line(job));
  } else {
    // The most useful first: a narrow terminal cuts the end.
    if (p.has_eta_seconds()) absl::StrAppend(&text, "ETA ", format_duration(p.eta_seconds()), "  ");
    absl::StrAppend(&text,
                    absl::StrFormat("elapsed %s  %.0f%% met  widest %.4g lx  round %d  %d elements"
                                    "  %d links",
                                    format_duration(p.elapsed_seconds()), 100 * p.fraction_met(),
                                    p.widest_range_lux(), p.round(), p.elements(), p.links()));
  }
  if (width > 0 && static_cast<int>(text.size()) > width) text.resize(static_cast<size_t>(width));
  return text;
}

std::string outcome_line(const Job& job) {
  std::string line =
      absl::StrCat(api::escape_control_characters(job.name()), " ", state_name(job.state()));
  const bool ran = job.has_start_time() && job.has_end_time();
  const double seconds = ran ? seconds_between(job.start_time(), job.end_time()) : 0;
  switch (job.state()) {
    case Job::SUCCEEDED:
      absl::StrAppend(&line, " in ", format_duration(seconds));
      if (job.has_progress()) {
        absl::StrAppend(&line, absl::StrFormat(": %.0f%% of outputs meet their targets",
                                               100 * job.progress().fraction_met()));
      }
      break;
    case Job::CANCELLED:
      if (ran) absl::StrAppend(&line, " after ", format_duration(seconds));
      break;
    case Job::FAILED:
      absl::StrAppend(&line, ": ",
                      absl::StatusCodeToString(static_cast<absl::StatusCode>(job.error().code())),
                      ": ", api::escape_control_characters(job.error().message()));
      break;
    default:
      break;
  }
  return line;
}

}  // namespace luxbound::client

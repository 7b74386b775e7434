#include "server/service/job_runner.h"

#include <algorithm>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "luxbound/solve.h"
#include "server/api/field_violation.h"
#include "server/api/lighting_report.h"
#include "server/api/result_conversion.h"
#include "server/api/scene_conversion.h"
#include "server/service/eta.h"
#include "server/service/job_proto.h"
#include "server/service/logging.h"
#include "server/service/service_limits.h"
#include "server/service/stored_solution.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;
using luxbound::v1::JobProgress;

JobProgress::Phase phase_of(const std::string& engine_phase) {
  if (engine_phase == "linking") return JobProgress::PHASE_LINKING;
  if (engine_phase == "refining") return JobProgress::PHASE_REFINING;
  return JobProgress::PHASE_UNSPECIFIED;
}

struct EngineInput {
  luxbound::v1::Scene api_scene;  // for the result's lighting report
  luxbound::Scene scene;
  luxbound::Targets targets;
};

// The stored input was validated at submission; failing here means the stored bytes are
// damaged or the rules changed between versions.
absl::StatusOr<EngineInput> engine_input(const JobInput& input) {
  luxbound::v1::Scene scene;
  luxbound::v1::Targets targets;
  if (!scene.ParseFromString(input.scene) || !targets.ParseFromString(input.targets)) {
    return absl::DataLossError("the stored scene or targets cannot be read");
  }
  std::vector<api::FieldViolation> violations;
  absl::StatusOr<luxbound::Scene> engine_scene = api::to_engine_scene(scene, &violations);
  if (!engine_scene.ok()) return engine_scene.status();
  absl::StatusOr<luxbound::Targets> engine_targets =
      api::to_engine_targets(targets, scene, &violations);
  if (!engine_targets.ok()) return engine_targets.status();
  return EngineInput{std::move(scene), *std::move(engine_scene), *std::move(engine_targets)};
}

// The engine reports no exceptions, but a scene too large for memory can still throw
// std::bad_alloc: it must fail this job, not the server.
absl::StatusOr<luxbound::SolveResult> guarded_solve(const EngineInput& input,
                                                    const luxbound::SolveOptions& options) {
  try {
    return luxbound::solve(input.scene, input.targets, options);
  } catch (const std::bad_alloc&) {
    return absl::ResourceExhaustedError("out of memory while solving");
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat("solve failed: ", e.what()));
  }
}

// Stores the outcome, retrying while the store cannot write (a full disk: UNAVAILABLE) with
// a growing pause, until it can or a shutdown stops the job; the solve is not lost to a
// disk that fills for a while. A retry after a write that failed but took effect finds the
// job already finished: that counts as stored.
absl::Status store_outcome(const std::string& id, const JobOutcome& outcome,
                           const RunningJobs::Entry& entry, JobStore& store, spdlog::logger& log) {
  absl::Status stored = store.finish(id, entry.lease, outcome);
  absl::Duration pause = kOutcomeRetryFirstPause;
  int retries = 0;
  while (absl::IsUnavailable(stored)) {
    if (retries == 0) {
      log.warn("outcome not stored ({}); retrying until the store can write", stored.ToString());
    }
    const absl::Time until = absl::Now() + pause;
    while (absl::Now() < until) {
      if (entry.cancel && !entry.cancel_by_user) return stored;  // shutting down, lease lost
      absl::SleepFor(std::min(until - absl::Now(), absl::Milliseconds(50)));
    }
    pause = std::min(2 * pause, kOutcomeRetryMaxPause);
    ++retries;
    stored = store.finish(id, entry.lease, outcome);
  }
  if (retries > 0 && absl::IsFailedPrecondition(stored)) {
    absl::StatusOr<JobRecord> now = store.get(id);
    if (now.ok() && now->state == outcome.state) stored = absl::OkStatus();
  }
  if (retries > 0 && stored.ok()) log.info("outcome stored after {} retries", retries);
  return stored;
}

}  // namespace

void run_job(ClaimedJob claimed, const JobRunnerContext& context) {
  const RunLease lease = claimed.lease();
  JobRecord record = std::move(claimed.job);
  const std::string id = record.id;
  const auto log = job_logger(id);
  const std::shared_ptr<RunningJobs::Entry> entry = context.running->add(id, lease);
  // A CancelJob between the claim and add() reached only the store: pick it up now.
  if (absl::StatusOr<JobRecord> fresh = context.store->get(id);
      fresh.ok() && fresh->cancel_requested) {
    entry->cancel_by_user = true;
    entry->cancel = true;
  }
  const absl::Time start = record.start_time.value_or(absl::Now());
  log->info("running: attempt {}, {} thread(s)", record.attempts, context.threads_per_job);
  context.events->publish(id, to_job(record));

  absl::StatusOr<luxbound::SolveResult> result = absl::UnknownError("not run");
  absl::StatusOr<EngineInput> input = engine_input(claimed.input);
  if (!input.ok()) {
    result = input.status();
  } else if (entry->cancel) {  // cancelled, or the shutdown began, before the solve started
    result = absl::CancelledError("stopped before the solve started");
  } else {
    luxbound::SolveOptions options;
    options.threads = context.threads_per_job;
    options.cancel = &entry->cancel;
    options.keep_elements = true;  // stored for RenderMap
    // The store gets the latest progress with each heartbeat (lease_keeper.h): a short job
    // stores only its outcome (with its final progress).
    int round = 0;
    options.on_progress = [&](const luxbound::Progress& p) {
      const absl::Time now = absl::Now();
      JobProgress progress;
      progress.set_phase(phase_of(p.phase));
      progress.set_round(round++);
      progress.set_elements(p.elements);
      progress.set_links(p.links);
      progress.set_widest_range_lux(p.widest_range_lux);
      progress.set_fraction_met(p.fraction_met);
      const double elapsed = absl::ToDoubleSeconds(now - start);
      progress.set_elapsed_seconds(elapsed);
      if (const auto eta =
              estimate_eta_seconds({elapsed, p.elements, p.links, input->targets.budget})) {
        progress.set_eta_seconds(*eta);
      }
      {
        std::lock_guard lock(entry->mu);
        entry->progress = progress;
      }
      record.progress = progress;
      record.cancel_requested = entry->cancel_by_user;
      context.events->publish(id, to_job(record));
      log->debug("round {}: {} elements, {} links, widest range {:.4g} lx, {:.0f}% met",
                 progress.round(), p.elements, p.links, p.widest_range_lux, 100 * p.fraction_met);
    };
    result = guarded_solve(*input, options);
  }

  const absl::Time end = absl::Now();
  const double seconds = absl::ToDoubleSeconds(end - start);
  absl::Status stored;
  if (entry->lease_lost) {
    log->warn("run ended after {:.3f} s without its lease: outcome dropped (the job runs again)",
              seconds);
  } else if (absl::IsCancelled(result.status()) && !entry->cancel_by_user) {
    stored = context.store->requeue(id, entry->lease);
    log->info("stopped for the shutdown after {:.3f} s; re-queued", seconds);
  } else {
    JobOutcome outcome;
    outcome.end_time = end;
    outcome.progress = record.progress;
    if (result.ok()) {
      outcome.state = Job::SUCCEEDED;
      luxbound::v1::SolveResult proto_result = api::to_proto_result(*result);
      api::add_lighting_report(input->api_scene, input->scene,
                               criterion_is_guaranteed(input->targets.criterion), proto_result);
      outcome.result = proto_result.SerializeAsString();
      outcome.solution = to_stored_solution(result->elements).SerializeAsString();
      log->info("succeeded in {:.3f} s: {} elements, {} links, targets {}", seconds,
                result->stats.elements, result->stats.links,
                result->all_targets_met ? "met" : "not all met");
    } else if (absl::IsCancelled(result.status())) {
      outcome.state = Job::CANCELLED;
      log->info("cancelled after {:.3f} s", seconds);
    } else {
      outcome.state = Job::FAILED;
      outcome.error = result.status();
      log->warn("failed after {:.3f} s: {}", seconds, result.status().ToString());
    }
    stored = store_outcome(id, outcome, *entry, *context.store, *log);
  }
  if (!stored.ok()) {
    log->error(
        "outcome not stored ({}); the job stays RUNNING in the store until its lease expires "
        "and a server re-queues it",
        stored.ToString());
  }
  if (absl::StatusOr<JobRecord> after = context.store->get(id); after.ok()) {
    context.events->publish(id, to_job(*after));
  }
  context.running->remove(id);
}

}  // namespace luxbound::service

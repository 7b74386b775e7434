#include "server/service/lighting_analysis_service.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "server/api/field_violation.h"
#include "server/api/scene_conversion.h"
#include "server/service/bearer_auth.h"
#include "server/service/grpc_status.h"
#include "server/service/job_id.h"
#include "server/service/job_proto.h"
#include "server/service/live_job.h"
#include "server/service/logging.h"
#include "server/service/page_token.h"
#include "server/service/render_map_rpc.h"
#include "server/service/request_fingerprint.h"
#include "server/service/service_limits.h"
#include "server/service/stream_result_rpc.h"
#include "server/service/watch_job_reactor.h"

namespace luxbound::service {
namespace {

using api::FieldViolation;
using luxbound::v1::Job;

// Problems of a request_id (AIP-155: a client-chosen key such as a UUID).
void check_request_id(const std::string& request_id, std::vector<FieldViolation>* violations) {
  if (request_id.size() > static_cast<size_t>(kMaxRequestIdLength)) {
    violations->push_back(
        {"request_id", absl::StrCat("is ", request_id.size(), " characters long; at most ",
                                    kMaxRequestIdLength, " are allowed")});
    return;
  }
  for (const char c : request_id) {
    if (c <= ' ' || c > '~') {
      violations->push_back(
          {"request_id", "must be printable ASCII without spaces (for example a UUID)"});
      return;
    }
  }
}

// Prefixes paths relative to the Scene or Targets with their field in the request.
void append_with_prefix(std::string_view prefix, std::vector<FieldViolation> from,
                        std::vector<FieldViolation>* to) {
  for (FieldViolation& v : from) {
    v.field =
        v.field.empty() ? std::string(prefix) : absl::StrCat(std::string(prefix), ".", v.field);
    to->push_back(std::move(v));
  }
}

// Violations may quote the client's input (an unknown id, say); each is cut to a bounded
// length so that an answer never echoes an arbitrarily long input back (bad_request caps
// the list, but always lists the first violation whole).
grpc::Status invalid_request(std::vector<FieldViolation> violations) {
  for (FieldViolation& v : violations) {
    v.field = truncate_utf8(v.field, kMaxViolationTextBytes);
    v.description = truncate_utf8(v.description, kMaxViolationTextBytes);
  }
  std::string message = absl::StrCat("invalid request: ", api::to_string(violations.front()));
  int64_t problems = 0;  // an entry that counts omitted problems stands for that many
  for (const FieldViolation& v : violations)
    problems += std::max<int64_t>(api::omitted_count(v), 1);
  if (problems > 1) {
    absl::StrAppend(&message, " (and ", problems - 1,
                    " more problems: see the BadRequest details)");
  }
  return bad_request(message, violations);
}

// The id of a request's job name, or the INVALID_ARGUMENT to answer.
absl::StatusOr<std::string> request_job_id(const std::string& name, grpc::Status* error) {
  absl::StatusOr<std::string> id = job_id_from_name(name);
  if (!id.ok()) *error = invalid_field("name", std::string(id.status().message()));
  return id;
}

// CANCELLED or DEADLINE_EXCEEDED once the caller is gone, so that no work is stored for it.
std::optional<grpc::Status> caller_gone(grpc::ServerContext* context) {
  if (context->deadline() <= std::chrono::system_clock::now()) {
    return grpc::Status(grpc::StatusCode::DEADLINE_EXCEEDED, "the deadline passed");
  }
  if (context->IsCancelled()) {
    return grpc::Status(grpc::StatusCode::CANCELLED, "the call was cancelled");
  }
  return std::nullopt;
}

// ", tenant NAME" for a log line; nothing in single-tenant mode. Tenant names are checked
// (tenant_tokens.h): they cannot forge log lines.
std::string tenant_note(const std::string& tenant) {
  return tenant.empty() ? std::string() : absl::StrCat(", tenant ", tenant);
}

}  // namespace

LightingAnalysisService::LightingAnalysisService(const ServiceContext& context,
                                                 std::function<void()> on_queued)
    : store_(context.store),
      tokens_(context.tokens),
      quotas_(context.quotas),
      events_(context.events),
      running_(context.running),
      write_monitor_(context.write_monitor),
      max_message_bytes_(context.max_message_bytes),
      remote_watch_refresh_(context.remote_watch_refresh),
      on_queued_(std::move(on_queued)),
      watch_poller_(context.events, context.store, context.write_monitor) {}

absl::StatusOr<JobRecord> LightingAnalysisService::caller_job(const grpc::ServerContext& context,
                                                              const std::string& name,
                                                              grpc::Status* error) {
  const absl::StatusOr<std::string> tenant = caller_tenant(context, tokens_);
  if (!tenant.ok()) {
    *error = to_grpc_status(tenant.status());
    return tenant.status();
  }
  const absl::StatusOr<std::string> id = request_job_id(name, error);
  if (!id.ok()) return id.status();
  absl::StatusOr<JobRecord> record = store_->get(*id);
  if (record.ok() && record->tenant != *tenant) record = job_not_found(*id);
  if (!record.ok()) *error = to_grpc_status(record.status());
  return record;
}

absl::Status LightingAnalysisService::store_write_status() const {
  return write_monitor_ == nullptr ? absl::OkStatus() : write_monitor_->write_status();
}

Job LightingAnalysisService::view(const JobRecord& record) { return live_job(record, *running_); }

grpc::Status LightingAnalysisService::SubmitJob(grpc::ServerContext* context,
                                                const luxbound::v1::SubmitJobRequest* request,
                                                Job* response) {
  const absl::StatusOr<std::string> tenant = caller_tenant(*context, tokens_);
  if (!tenant.ok()) return to_grpc_status(tenant.status());
  if (draining_) {
    return to_grpc_status(absl::UnavailableError(
        "the server is shutting down and takes no new jobs; retry with the same request_id"));
  }
  if (const absl::Status unwritable = store_write_status(); !unwritable.ok()) {
    return to_grpc_status(absl::UnavailableError(
        absl::StrCat(store_unwritable_message(unwritable),
                     "; no new jobs until it can; retry later with the same request_id")));
  }
  std::vector<FieldViolation> violations;
  check_request_id(request->request_id(), &violations);
  if (!request->has_scene()) {
    violations.push_back({"scene", "is required"});
  } else {
    std::vector<FieldViolation> scene_violations, target_violations;
    const absl::StatusOr<luxbound::Scene> scene =
        api::to_engine_scene(request->scene(), &scene_violations);
    if (!scene.ok() && scene_violations.empty()) return to_grpc_status(scene.status());
    const absl::StatusOr<luxbound::Targets> targets =
        api::to_engine_targets(request->targets(), request->scene(), &target_violations);
    if (!targets.ok() && target_violations.empty()) return to_grpc_status(targets.status());
    append_with_prefix("scene", std::move(scene_violations), &violations);
    append_with_prefix("targets", std::move(target_violations), &violations);
  }
  if (!violations.empty()) return invalid_request(violations);
  luxbound::v1::Targets targets = request->targets();
  if (absl::Status s = apply_job_caps(quotas_, targets.mutable_budget()); !s.ok()) {
    return to_grpc_status(s);
  }
  if (std::optional<grpc::Status> gone = caller_gone(context)) return *gone;

  NewJob job;
  job.tenant = *tenant;
  job.request_id = request->request_id();
  job.scene_name = truncate_utf8(request->scene().name(), kMaxSceneNameBytes);
  job.targets_summary = summarize_targets(targets);
  job.input.scene = deterministic_bytes(request->scene());
  job.input.targets = deterministic_bytes(targets);
  // Of the request as sent, so that a retry matches even if the caps changed meanwhile.
  job.fingerprint = request_fingerprint(job.input.scene, deterministic_bytes(request->targets()));
  job.create_time = absl::Now();
  job.admission = admission(quotas_);
  absl::StatusOr<CreatedJob> created = store_->create(job);
  if (absl::IsUnavailable(created.status())) {
    return to_grpc_status(absl::UnavailableError(
        absl::StrCat(store_unwritable_message(created.status()),
                     "; the job was not stored; retry later with the same request_id")));
  }
  if (!created.ok()) return to_grpc_status(created.status());
  const auto log = job_logger(created->job.id);
  if (created->created) {
    // Sizes only: the log never holds scene contents (names included).
    log->info("queued: {} surfaces, {} bytes{}{}", request->scene().surfaces_size(),
              job.input.scene.size(), tenant_note(job.tenant),
              job.request_id.empty() ? "" : absl::StrCat(", request_id ", job.request_id));
    on_queued_();
  } else {
    log->info("submission repeated with request_id {}: answered with the existing job",
              job.request_id);
  }
  *response = view(created->job);
  return grpc::Status::OK;
}

grpc::Status LightingAnalysisService::GetJob(grpc::ServerContext* context,
                                             const luxbound::v1::GetJobRequest* request,
                                             Job* response) {
  grpc::Status error;
  const absl::StatusOr<JobRecord> record = caller_job(*context, request->name(), &error);
  if (!record.ok()) return error;
  *response = view(*record);
  return grpc::Status::OK;
}

grpc::Status LightingAnalysisService::ListJobs(grpc::ServerContext* context,
                                               const luxbound::v1::ListJobsRequest* request,
                                               luxbound::v1::ListJobsResponse* response) {
  const absl::StatusOr<std::string> tenant = caller_tenant(*context, tokens_);
  if (!tenant.ok()) return to_grpc_status(tenant.status());
  if (request->page_size() < 0) {
    return invalid_field("page_size", absl::StrCat("must be >= 0, got ", request->page_size()));
  }
  ListQuery query;
  query.tenant = *tenant;
  query.limit =
      request->page_size() == 0 ? kDefaultPageSize : std::min(request->page_size(), kMaxPageSize);
  for (int i = 0; i < request->states_size(); ++i) {
    const int state = request->states(i);
    if (state == Job::STATE_UNSPECIFIED || !Job::State_IsValid(state)) {
      return invalid_field(absl::StrCat("states[", i, "]"),
                           absl::StrCat(state, " is not a job state"));
    }
    query.states.push_back(static_cast<JobState>(state));
  }
  const uint32_t mask = state_mask(query.states);
  if (!request->page_token().empty()) {
    absl::StatusOr<PageToken> token = decode_page_token(request->page_token());
    if (!token.ok()) return invalid_field("page_token", std::string(token.status().message()));
    if (token->state_mask != mask) {
      return invalid_field("page_token", "comes from a request with other states");
    }
    query.after_position = token->after_position;
  }
  absl::StatusOr<JobPage> page = store_->list(query);
  if (!page.ok()) return to_grpc_status(page.status());
  for (const JobRecord& record : page->jobs) *response->add_jobs() = view(record);
  if (page->next_position) {
    response->set_next_page_token(encode_page_token({*page->next_position, mask}));
  }
  return grpc::Status::OK;
}

grpc::Status LightingAnalysisService::CancelJob(grpc::ServerContext* context,
                                                const luxbound::v1::CancelJobRequest* request,
                                                Job* response) {
  grpc::Status error;
  const absl::StatusOr<JobRecord> owned = caller_job(*context, request->name(), &error);
  if (!owned.ok()) return error;
  const std::string& id = owned->id;
  absl::StatusOr<JobRecord> record = store_->request_cancel(id, absl::Now());
  if (!record.ok()) return to_grpc_status(record.status());
  const auto log = job_logger(id);
  if (record->state == Job::RUNNING) {
    // The store has cancel_requested first: a runner that starts meanwhile reads it there.
    running_->cancel_by_user(id);
    log->info("cancel requested while running");
  } else {
    log->info("cancelled ({})", Job::State_Name(record->state));
  }
  *response = view(*record);
  events_->publish(id, *response);
  return grpc::Status::OK;
}

grpc::Status LightingAnalysisService::DeleteJob(grpc::ServerContext* context,
                                                const luxbound::v1::DeleteJobRequest* request,
                                                google::protobuf::Empty*) {
  grpc::Status error;
  const absl::StatusOr<JobRecord> owned = caller_job(*context, request->name(), &error);
  if (!owned.ok()) return error;
  if (absl::Status s = store_->remove(owned->id); !s.ok()) return to_grpc_status(s);
  job_logger(owned->id)->info("deleted");
  return grpc::Status::OK;
}

grpc::ServerWriteReactor<luxbound::v1::WatchJobResponse>* LightingAnalysisService::WatchJob(
    grpc::CallbackServerContext* context, const luxbound::v1::WatchJobRequest* request) {
  // Only the checks that need no store run here, on gRPC's thread; the store is read by the
  // poller (the snapshot, which also checks that the caller owns the job).
  const absl::StatusOr<std::string> tenant = caller_tenant(*context, tokens_);
  if (!tenant.ok()) return finished_watch(to_grpc_status(tenant.status()));
  grpc::Status error;
  const absl::StatusOr<std::string> id = request_job_id(request->name(), &error);
  if (!id.ok()) return finished_watch(error);
  // Subscribe before the snapshot is read, so that no change in between is missed.
  auto stream = std::make_shared<WatchJobReactor>(WatchSources{running_, remote_watch_refresh_},
                                                  *tenant, *id, events_->subscribe(*id));
  stream->hold_until_done(stream);
  watch_poller_.add(stream);
  return stream.get();
}

grpc::Status LightingAnalysisService::GetResult(grpc::ServerContext* context,
                                                const luxbound::v1::GetResultRequest* request,
                                                luxbound::v1::SolveResult* response) {
  grpc::Status error;
  const absl::StatusOr<JobRecord> owned = caller_job(*context, request->name(), &error);
  if (!owned.ok()) return error;
  const std::string& id = owned->id;
  absl::StatusOr<std::string> bytes = store_->get_result(id);
  if (!bytes.ok()) return to_grpc_status(bytes.status());
  if (grpc::Status fits = check_result_fits(job_name(id), bytes->size(), max_message_bytes_);
      !fits.ok()) {
    return fits;
  }
  if (!response->ParseFromString(*bytes)) {
    return to_grpc_status(
        absl::DataLossError(absl::StrCat("the stored result of ", job_name(id), " is damaged")));
  }
  return grpc::Status::OK;
}

grpc::Status LightingAnalysisService::StreamResult(
    grpc::ServerContext* context, const luxbound::v1::GetResultRequest* request,
    grpc::ServerWriter<luxbound::v1::ResultChunk>* writer) {
  grpc::Status error;
  const absl::StatusOr<JobRecord> owned = caller_job(*context, request->name(), &error);
  if (!owned.ok()) return error;
  absl::StatusOr<std::string> bytes = store_->get_result(owned->id);
  if (!bytes.ok()) return to_grpc_status(bytes.status());
  return stream_result(*bytes, context, writer);
}

grpc::Status LightingAnalysisService::RenderMap(
    grpc::ServerContext* context, const luxbound::v1::RenderMapRequest* request,
    grpc::ServerWriter<luxbound::v1::RenderMapChunk>* writer) {
  grpc::Status error;
  const absl::StatusOr<JobRecord> owned = caller_job(*context, request->name(), &error);
  if (!owned.ok()) return error;
  return render_map_rpc(store_, owned->id, *request, context, writer);
}

}  // namespace luxbound::service

// Fuzz target: the service's request handling in process, from the bytes gRPC would decode.
// The first byte picks the method:
// - even: a SubmitJobRequest through LightingAnalysisService::SubmitJob, on a real SQLite
//   job store in a scratch folder (valid jobs are stored and never run);
// - odd: a RenderMapRequest through the RenderMap path after the job is loaded: its name
//   (job_id_from_name), to_map_request and validate_map_request against a solved tiny
//   scene, and rendering when the map is at most kMaxRenderedPixels.
// Checks that an invalid request is INVALID_ARGUMENT naming a field, never INTERNAL.
#include <google/protobuf/stubs/logging.h>
#include <grpcpp/server_context.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "fuzz/fuzz_check.h"
#include "fuzz/scratch_dir.h"
#include "luxbound/render/map_request.h"
#include "luxbound/render/render_map.h"
#include "luxbound/solve.h"
#include "server/api/scene_conversion.h"
#include "server/service/job_events.h"
#include "server/service/job_id.h"
#include "server/service/lighting_analysis_service.h"
#include "server/service/logging.h"
#include "server/service/map_request_proto.h"
#include "server/service/running_jobs.h"
#include "server/service/sqlite_job_store.h"
#include "service/test_scenes.h"

namespace {

namespace service = luxbound::service;

// Rendering is the costly part of a map; larger valid requests are only validated.
constexpr int64_t kMaxRenderedPixels = 64 * 64;

struct Service {
  std::unique_ptr<service::SqliteJobStore> store;
  service::JobEvents events;
  service::RunningJobs running;
  std::unique_ptr<service::LightingAnalysisService> rpc;
};

Service& the_service() {
  static Service* const the = [] {  // never destroyed: it outlives every input
    FUZZ_CHECK(service::configure_logging("error", service::LogFormat::kText).ok(), "logging");
    auto* s = new Service;
    auto store = service::SqliteJobStore::open(luxbound::fuzz::scratch_dir() / "data");
    FUZZ_CHECK(store.ok(), "the job store opens");
    s->store = *std::move(store);
    service::ServiceContext context{s->store.get(), &s->events, &s->running, nullptr, {}};
    context.quotas.max_active_jobs = INT64_MAX;  // jobs are stored, never run
    context.quotas.max_stored_bytes = INT64_MAX;
    s->rpc = std::make_unique<service::LightingAnalysisService>(context, [] {});
    return s;
  }();
  return *the;
}

struct SolvedScene {
  luxbound::Scene scene;
  luxbound::SolveResult solution;
};

const SolvedScene& solved_tiny_scene() {
  static const SolvedScene* const solved = [] {
    const luxbound::v1::Scene scene = service::testing::tiny_scene();
    auto engine_scene = luxbound::api::to_engine_scene(scene);
    FUZZ_CHECK(engine_scene.ok(), "the tiny scene is valid");
    auto targets = luxbound::api::to_engine_targets(service::testing::loose_targets(), scene);
    FUZZ_CHECK(targets.ok(), "the loose targets are valid");
    luxbound::SolveOptions options;
    options.keep_elements = true;
    auto solution = luxbound::solve(*engine_scene, *targets, options);
    FUZZ_CHECK(solution.ok(), "the tiny scene solves");
    return new SolvedScene{*std::move(engine_scene), *std::move(solution)};
  }();
  return *solved;
}

void submit_job(const uint8_t* data, size_t size) {
  luxbound::v1::SubmitJobRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return;  // gRPC refuses it first
  grpc::ServerContext context;
  luxbound::v1::Job job;
  const grpc::Status status = the_service().rpc->SubmitJob(&context, &request, &job);
  const grpc::StatusCode code = status.error_code();
  const bool expected_code =
      code == grpc::StatusCode::OK || code == grpc::StatusCode::INVALID_ARGUMENT ||
      code == grpc::StatusCode::RESOURCE_EXHAUSTED ||  // a budget over the job caps
      code == grpc::StatusCode::ALREADY_EXISTS;        // a request_id reused for another job
  if (!expected_code) {
    std::fprintf(stderr, "SubmitJob answered %d: %s\n", code, status.error_message().c_str());
  }
  FUZZ_CHECK(expected_code, "a submission is stored or refused as the caller's fault");
  if (status.ok()) {
    FUZZ_CHECK(service::job_id_from_name(job.name()).ok(), "a stored job has a valid name");
    return;
  }
  FUZZ_CHECK(!status.error_message().empty(), "a refusal says why");
  if (code == grpc::StatusCode::INVALID_ARGUMENT) {
    FUZZ_CHECK(!status.error_details().empty(), "an invalid request carries a BadRequest");
  }
}

void render_map(const uint8_t* data, size_t size) {
  luxbound::v1::RenderMapRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return;
  (void)service::job_id_from_name(request.name());
  const SolvedScene& solved = solved_tiny_scene();
  const absl::StatusOr<luxbound::render::MapRequest> map =
      service::to_map_request(request, solved.scene, "jobs/1");
  if (!map.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(map.status()), "a bad map request is the caller's fault");
    return;
  }
  const absl::Status valid =
      luxbound::render::validate_map_request(solved.scene, solved.solution, *map);
  if (!valid.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(valid) || absl::IsFailedPrecondition(valid),
               "a refused map is the caller's fault");
    const std::string message(valid.message());
    const size_t colon = message.find(": ");
    if (colon != std::string::npos) {
      (void)service::request_field(message.substr(0, colon), map->view.kind);
    }
    return;
  }
  const luxbound::render::ViewSpec& view = map->view;
  const bool small =
      view.kind == luxbound::render::ViewKind::kCamera
          ? int64_t{view.width_px} * view.height_px <= kMaxRenderedPixels
          : view.width_px > 0 && int64_t{view.width_px} * view.width_px <= kMaxRenderedPixels;
  if (!small) return;
  const absl::StatusOr<luxbound::render::RenderedImage> image =
      luxbound::render::render_map(solved.scene, solved.solution, *map);
  FUZZ_CHECK(image.ok() || absl::IsInvalidArgument(image.status()),
             "a validated map renders or is refused as the caller's fault");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // protobuf logs every undecodable string field; gRPC answers those before any handler.
  static const bool quiet = (google::protobuf::SetLogHandler(nullptr), true);
  (void)quiet;
  if (size == 0) return 0;
  if (data[0] % 2 == 0) {
    submit_job(data + 1, size - 1);
  } else {
    render_map(data + 1, size - 1);
  }
  return 0;
}

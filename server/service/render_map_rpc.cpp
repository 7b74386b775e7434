#include "server/service/render_map_rpc.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
#include "luxbound/render/render_map.h"
#include "luxbound/v1/solution.pb.h"
#include "server/api/result_from_proto.h"
#include "server/api/scene_conversion.h"
#include "server/service/grpc_status.h"
#include "server/service/job_id.h"
#include "server/service/logging.h"
#include "server/service/map_request_proto.h"
#include "server/service/stored_solution.h"

namespace luxbound::service {
namespace {

using luxbound::v1::Job;

// An INVALID_ARGUMENT "field: description" becomes a BadRequest naming the request's
// field; everything else keeps its code.
grpc::Status to_rpc_status(const absl::Status& status, render::ViewKind kind) {
  const std::string message(status.message());
  const size_t colon = message.find(": ");
  if (!absl::IsInvalidArgument(status) || colon == std::string::npos) {
    return to_grpc_status(status);
  }
  return invalid_field(request_field(message.substr(0, colon), kind), message.substr(colon + 2));
}

absl::Status damaged(const std::string& id, const char* what) {
  return absl::DataLossError(
      absl::StrCat("the stored ", what, " of ", job_name(id), " cannot be read"));
}

struct StoredJob {
  luxbound::Scene scene;
  luxbound::SolveResult solution;
};

// The job's scene and its result with the leaf elements, as the engine has them.
absl::StatusOr<StoredJob> load_job(JobStore* store, const std::string& id) {
  absl::StatusOr<JobRecord> record = store->get(id);
  if (!record.ok()) return record.status();
  if (record->state != Job::SUCCEEDED) {
    return absl::FailedPreconditionError(absl::StrCat(
        job_name(id), " is ", Job::State_Name(record->state), "; maps exist once it SUCCEEDED"));
  }
  absl::StatusOr<std::string> solution_bytes = store->get_solution(id);
  if (!solution_bytes.ok()) return solution_bytes.status();
  absl::StatusOr<std::string> result_bytes = store->get_result(id);
  if (!result_bytes.ok()) return result_bytes.status();
  absl::StatusOr<JobInput> input = store->get_input(id);
  if (!input.ok()) return input.status();
  luxbound::v1::Scene scene;
  luxbound::v1::SolveResult result;
  luxbound::v1::StoredSolution solution;
  if (!scene.ParseFromString(input->scene)) return damaged(id, "scene");
  if (!result.ParseFromString(*result_bytes)) return damaged(id, "result");
  if (!solution.ParseFromString(*solution_bytes)) return damaged(id, "solution");
  absl::StatusOr<luxbound::Scene> engine_scene = api::to_engine_scene(scene);
  if (!engine_scene.ok()) return damaged(id, "scene");
  StoredJob job{*std::move(engine_scene), api::from_proto_result(result)};
  job.solution.elements = from_stored_solution(solution);
  return job;
}

}  // namespace

grpc::Status render_map_rpc(JobStore* store, const std::string& id,
                            const luxbound::v1::RenderMapRequest& request,
                            grpc::ServerContext* context,
                            grpc::ServerWriter<luxbound::v1::RenderMapChunk>* writer) {
  absl::StatusOr<StoredJob> job = load_job(store, id);
  if (!job.ok()) return to_grpc_status(job.status());
  absl::StatusOr<render::MapRequest> map = to_map_request(request, job->scene, job_name(id));
  if (!map.ok()) return to_rpc_status(map.status(), render::ViewKind::kSurfacePlan);
  const render::ViewKind kind = map->view.kind;
  // Checked apart from drawing so that a refused size costs no work.
  if (absl::Status s = render::validate_map_request(job->scene, job->solution, *map); !s.ok()) {
    return to_rpc_status(s, kind);
  }
  absl::StatusOr<render::RenderedImage> image = render::render_map(job->scene, job->solution, *map);
  if (!image.ok()) return to_rpc_status(image.status(), kind);
  job_logger(id)->info("map rendered: {} x {} px {}, {} bytes", image->width, image->height,
                       image->content_type, image->bytes.size());

  luxbound::v1::RenderMapChunk chunk;
  chunk.set_content_type(image->content_type);
  chunk.set_width(image->width);
  chunk.set_height(image->height);
  size_t offset = 0;
  do {
    if (context->IsCancelled()) {
      return grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");
    }
    const size_t n = std::min(kMapChunkBytes, image->bytes.size() - offset);
    chunk.set_data(image->bytes.substr(offset, n));
    offset += n;
    if (!writer->Write(chunk)) {
      return grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");
    }
    chunk.Clear();
  } while (offset < image->bytes.size());
  return grpc::Status::OK;
}

}  // namespace luxbound::service

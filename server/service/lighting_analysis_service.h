// The gRPC service luxbound.v1.LightingAnalysis (proto/luxbound/v1/service.proto):
// validation with field paths, the job store, the running jobs' live progress and the
// per-job broadcast for WatchJob. Every method is on gRPC's synchronous API (a server thread
// per call in flight) except WatchJob, which lasts as long as its job and is on the callback
// API: a reactor per stream (watch_job_reactor.h), all of them driven by one poller thread
// (watch_job_poller.h). Every job belongs to the tenant that
// submitted it (bearer_auth.h): another tenant's job is NOT_FOUND on every method, exactly
// as an unknown one, and ListJobs and request_id deduplication see only the caller's jobs.
#pragma once

#include <atomic>
#include <functional>

#include "luxbound/v1/service.grpc.pb.h"
#include "server/service/job_events.h"
#include "server/service/job_store.h"
#include "server/service/running_jobs.h"
#include "server/service/service_limits.h"
#include "server/service/store_write_monitor.h"
#include "server/service/tenant_quotas.h"
#include "server/service/tenant_tokens.h"
#include "server/service/watch_job_poller.h"

namespace luxbound::service {

// What the service runs on. `tokens` null: single-tenant mode (every job is tenant "").
// `write_monitor` null: the store is taken to be writable.
struct ServiceContext {
  JobStore* store;
  JobEvents* events;
  RunningJobs* running;
  const TenantTokens* tokens;
  TenantQuotas quotas;
  const StoreWriteMonitor* write_monitor = nullptr;
  int64_t max_message_bytes = kDefaultMaxMessageBytes;  // GetResult answers at most this
  // WatchJob re-reads the store this often for a job running on another replica.
  absl::Duration remote_watch_refresh = absl::Seconds(1);
};

class LightingAnalysisService final
    : public luxbound::v1::LightingAnalysis::WithCallbackMethod_WatchJob<
          luxbound::v1::LightingAnalysis::Service> {
 public:
  // `on_queued` is called after every newly stored job (it wakes a worker).
  LightingAnalysisService(const ServiceContext& context, std::function<void()> on_queued);

  // From now on SubmitJob answers UNAVAILABLE; the other methods keep working.
  void start_draining() { draining_ = true; }

  // WatchJob streams open now (see WatchJobPoller::open_streams).
  size_t open_watch_streams() const { return watch_poller_.open_streams(); }

  grpc::Status SubmitJob(grpc::ServerContext* context,
                         const luxbound::v1::SubmitJobRequest* request,
                         luxbound::v1::Job* response) override;
  grpc::Status GetJob(grpc::ServerContext* context, const luxbound::v1::GetJobRequest* request,
                      luxbound::v1::Job* response) override;
  grpc::Status ListJobs(grpc::ServerContext* context, const luxbound::v1::ListJobsRequest* request,
                        luxbound::v1::ListJobsResponse* response) override;
  grpc::Status CancelJob(grpc::ServerContext* context,
                         const luxbound::v1::CancelJobRequest* request,
                         luxbound::v1::Job* response) override;
  grpc::Status DeleteJob(grpc::ServerContext* context,
                         const luxbound::v1::DeleteJobRequest* request,
                         google::protobuf::Empty* response) override;
  grpc::ServerWriteReactor<luxbound::v1::WatchJobResponse>* WatchJob(
      grpc::CallbackServerContext* context, const luxbound::v1::WatchJobRequest* request) override;
  grpc::Status GetResult(grpc::ServerContext* context,
                         const luxbound::v1::GetResultRequest* request,
                         luxbound::v1::SolveResult* response) override;
  grpc::Status StreamResult(grpc::ServerContext* context,
                            const luxbound::v1::GetResultRequest* request,
                            grpc::ServerWriter<luxbound::v1::ResultChunk>* writer) override;
  grpc::Status RenderMap(grpc::ServerContext* context,
                         const luxbound::v1::RenderMapRequest* request,
                         grpc::ServerWriter<luxbound::v1::RenderMapChunk>* writer) override;

 private:
  // OK, or why the store cannot write now.
  absl::Status store_write_status() const;
  // The stored job with the live progress of a running one.
  luxbound::v1::Job view(const JobRecord& record);
  // The job of a request's `name` if it belongs to the caller; otherwise the status to
  // answer: INVALID_ARGUMENT for a malformed name, UNAUTHENTICATED, or NOT_FOUND for an
  // unknown job and for another tenant's alike.
  absl::StatusOr<JobRecord> caller_job(const grpc::ServerContext& context, const std::string& name,
                                       grpc::Status* error);

  JobStore* store_;
  const TenantTokens* tokens_;
  TenantQuotas quotas_;
  JobEvents* events_;
  RunningJobs* running_;
  const StoreWriteMonitor* write_monitor_;
  int64_t max_message_bytes_;
  absl::Duration remote_watch_refresh_;
  std::function<void()> on_queued_;
  std::atomic<bool> draining_{false};
  WatchJobPoller watch_poller_;  // last: its thread uses the members above
};

}  // namespace luxbound::service

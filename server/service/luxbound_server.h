// A running luxbound server: the job store, the worker pool, the retention sweeper and the
// gRPC server (LightingAnalysis, health, reflection) with its transport security and token
// check, assembled and torn down in order.
// luxbound-server's main() and the in-process tests both use it.
#pragma once

#include <grpcpp/server.h>

#include <memory>
#include <mutex>
#include <string>

#include "absl/status/statusor.h"
#include "server/service/job_events.h"
#include "server/service/job_store.h"
#include "server/service/lease_keeper.h"
#include "server/service/lighting_analysis_service.h"
#include "server/service/retention_sweeper.h"
#include "server/service/running_jobs.h"
#include "server/service/server_options.h"
#include "server/service/store_write_monitor.h"
#include "server/service/tenant_tokens.h"
#include "server/service/token_file_watcher.h"
#include "server/service/worker_pool.h"

namespace luxbound::service {

class LuxboundServer {
 public:
  // Opens the store, re-queues the jobs whose lease expired (with SQLite: every job a previous
  // server left RUNNING), starts the workers and the lease heartbeats
  // and starts serving (health: SERVING; NOT_SERVING while the store cannot write). Errors: the
  // store's (e.g. FAILED_PRECONDITION for a data directory in use), INVALID_ARGUMENT for bad
  // options, UNAVAILABLE if the address cannot be bound.
  static absl::StatusOr<std::unique_ptr<LuxboundServer>> start(const ServerOptions& options);
  ~LuxboundServer();  // shutdown()

  // "HOST:PORT" as listened on, with the real port when the options asked for port 0.
  const std::string& address() const { return address_; }
  int port() const { return port_; }

  // Reads the tokens file again (SIGHUP); logs the outcome. No-op without --tokens.
  void reload_tokens();

  // Graceful stop, at most once: health NOT_SERVING and SubmitJob UNAVAILABLE at once;
  // running jobs get options.shutdown_grace to finish, then are stopped at their next
  // refinement round and re-queued in the store; watch streams end (UNAVAILABLE if their job
  // is not terminal); then gRPC stops, giving in-flight calls a short grace.
  void shutdown();

 private:
  LuxboundServer() = default;

  ServerOptions options_;
  std::string address_;
  int port_ = 0;
  std::unique_ptr<JobStore> store_;
  LeaseTerms lease_;
  std::unique_ptr<StoreWriteMonitor> monitor_;  // what everything but recovery uses
  std::mutex health_mu_;                  // orders the store's health changes before the drain's
  bool draining_ = false;                 // guarded by health_mu_
  std::unique_ptr<TenantTokens> tokens_;  // null: single-tenant mode
  std::unique_ptr<TokenFileWatcher> token_watcher_;
  JobEvents events_;
  RunningJobs running_;
  std::unique_ptr<LightingAnalysisService> service_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<LeaseKeeper> lease_keeper_;
  std::unique_ptr<RetentionSweeper> sweeper_;
  std::unique_ptr<grpc::Server> server_;
  std::once_flag shutdown_once_;
};

// The host part of HOST:PORT ("[::1]" stays bracketed); INVALID_ARGUMENT without a port.
absl::StatusOr<std::string> listen_host(const std::string& listen);

}  // namespace luxbound::service

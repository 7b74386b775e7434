#include "server/service/luxbound_server.h"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/impl/server_builder_option.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server_builder.h>

#include <climits>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "server/service/bearer_auth.h"
#include "server/service/job_id.h"
#include "server/service/logging.h"
#include "server/service/server_credentials.h"
#include "server/service/service_limits.h"
#include "server/service/undecodable_request.h"
#include "spdlog/spdlog.h"

namespace luxbound::service {
namespace {

constexpr const char* kServiceName = "luxbound.v1.LightingAnalysis";

// Server reflection on or off for this server. Linking grpc++_reflection registers its
// plugin for every server of the process at static initialisation; this option takes it
// out again (the default) or makes sure it is there (--reflection).
class ReflectionOption final : public grpc::ServerBuilderOption {
 public:
  explicit ReflectionOption(bool enabled) : enabled_(enabled) {}
  void UpdateArguments(grpc::ChannelArguments*) override {}
  void UpdatePlugins(std::vector<std::unique_ptr<grpc::ServerBuilderPlugin>>* plugins) override {
    auto reflection = std::make_unique<grpc::reflection::ProtoServerReflectionPlugin>();
    const std::string name = reflection->name();
    std::erase_if(*plugins, [&](const auto& plugin) { return plugin->name() == name; });
    if (enabled_) plugins->push_back(std::move(reflection));
  }

 private:
  bool enabled_;
};

// Keepalive for streams that last hours (WatchJob of a long solve) through NATs and proxies
// that drop quiet connections: the server pings an idle connection every minute and drops
// it if the ping is not answered in 20 s (so a vanished watcher is noticed), keeps pinging
// however long no data flows, and lets clients ping as often as every 10 s, with or without
// calls in flight.
void set_keepalive(grpc::ServerBuilder& builder) {
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, 60 * 1000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 20 * 1000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10 * 1000);
}

absl::Status check(const ServerOptions& options) {
  if (options.workers < 1) return absl::InvalidArgumentError("workers must be >= 1");
  if (options.threads_per_job < 1) {
    return absl::InvalidArgumentError("threads per job must be >= 1");
  }
  if (options.max_message_bytes < (int64_t{4} << 20) || options.max_message_bytes > INT_MAX) {
    return absl::InvalidArgumentError(
        absl::StrCat("max message bytes must be in [4 MiB, ", INT_MAX, "]"));
  }
  if (options.retention < absl::ZeroDuration() || options.shutdown_grace < absl::ZeroDuration()) {
    return absl::InvalidArgumentError("retention and shutdown grace must be >= 0");
  }
  return check_quotas(options.quotas);
}

void log_recovery(const Recovery& recovery) {
  for (const std::string& id : recovery.requeued) {
    job_logger(id)->warn("was RUNNING when the previous server stopped: re-queued");
  }
  for (const std::string& id : recovery.cancelled) {
    job_logger(id)->warn(
        "was RUNNING with a cancel request when the previous server stopped: "
        "cancelled");
  }
  for (const std::string& id : recovery.failed) {
    job_logger(id)->error(
        "was RUNNING each of the last {} times a server stopped: failed "
        "(ABORTED) rather than re-queued again",
        kMaxCrashRequeues + 1);
  }
}

}  // namespace

absl::StatusOr<std::string> listen_host(const std::string& listen) {
  const size_t colon = listen.rfind(':');
  const bool bracketed = !listen.empty() && listen.front() == '[';
  if (colon == std::string::npos || colon == 0 || colon + 1 == listen.size() ||
      (bracketed && listen[colon - 1] != ']')) {
    return absl::InvalidArgumentError(
        absl::StrCat("listen address \"", listen, "\" is not HOST:PORT"));
  }
  return listen.substr(0, colon);
}

absl::StatusOr<std::unique_ptr<LuxboundServer>> LuxboundServer::start(
    const ServerOptions& options) {
  if (absl::Status s = check(options); !s.ok()) return s;
  absl::StatusOr<std::string> host = listen_host(options.listen);
  if (!host.ok()) return host.status();

  std::unique_ptr<LuxboundServer> server(new LuxboundServer());
  LuxboundServer* self = server.get();
  server->options_ = options;
  std::shared_ptr<grpc::AuthMetadataProcessor> processor;
  if (!options.tokens_file.empty()) {
    absl::StatusOr<std::unique_ptr<TenantTokens>> tokens = TenantTokens::load(options.tokens_file);
    if (!tokens.ok()) return tokens.status();
    server->tokens_ = *std::move(tokens);
    processor = std::make_shared<BearerAuthProcessor>(server->tokens_.get());
  }
  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> credentials =
      server_credentials(options, *host, processor);
  if (!credentials.ok()) return credentials.status();
  absl::StatusOr<std::unique_ptr<SqliteJobStore>> store = SqliteJobStore::open(options.data_dir);
  if (!store.ok()) return store.status();
  server->store_ = *std::move(store);
  // Before any worker claims: jobs left RUNNING belong to no one now.
  absl::StatusOr<Recovery> recovery =
      server->store_->recover_running(absl::Now(), kMaxCrashRequeues);
  if (!recovery.ok()) return recovery.status();
  log_recovery(*recovery);

  server->monitor_ = std::make_unique<StoreWriteMonitor>(server->store_.get(), kStoreProbeInterval);
  server->service_ = std::make_unique<LightingAnalysisService>(
      ServiceContext{server->monitor_.get(), &server->events_, &server->running_,
                     server->tokens_.get(), options.quotas, server->monitor_.get(),
                     options.max_message_bytes},
      [self] { self->pool_->notify(); });
  server->pool_ =
      std::make_unique<WorkerPool>(JobRunnerContext{server->monitor_.get(), &server->events_,
                                                    &server->running_, options.threads_per_job},
                                   options.workers);
  server->sweeper_ = std::make_unique<RetentionSweeper>(server->monitor_.get(), options.retention);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::ServerBuilder builder;
  builder.AddListeningPort(options.listen, *credentials, &server->port_);
  builder.RegisterService(server->service_.get());
  builder.SetMaxReceiveMessageSize(static_cast<int>(options.max_message_bytes));
  builder.SetMaxSendMessageSize(static_cast<int>(options.max_message_bytes));
  set_keepalive(builder);
  // gRPC sets SO_REUSEPORT by default: a second server on a busy port would start and share
  // its connections instead of failing.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.SetOption(std::make_unique<ReflectionOption>(options.reflection));
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(undecodable_request_interceptor_factory());
  builder.experimental().SetInterceptorCreators(std::move(interceptors));
  server->server_ = builder.BuildAndStart();
  if (server->server_ == nullptr || server->port_ == 0) {
    server->server_.reset();
    return absl::UnavailableError(absl::StrCat("cannot listen on ", options.listen));
  }
  server->address_ = absl::StrCat(*host, ":", server->port_);
  grpc::HealthCheckServiceInterface* health = server->server_->GetHealthCheckService();
  if (health != nullptr) {
    health->SetServingStatus(kServiceName, true);
    health->SetServingStatus(true);
    // NOT_SERVING while the store cannot write: new jobs are refused and outcomes wait.
    server->monitor_->on_change([self, health](bool writable) {
      std::lock_guard lock(self->health_mu_);
      if (self->draining_) return;
      health->SetServingStatus(kServiceName, writable);
      health->SetServingStatus(writable);
    });
  }
  if (server->tokens_ != nullptr) {
    server->token_watcher_ = std::make_unique<TokenFileWatcher>(server->tokens_.get());
  }
  const std::string auth =
      server->tokens_ == nullptr
          ? std::string("single-tenant: no authentication (no --tokens)")
          : absl::StrCat("bearer tokens from ", options.tokens_file, " (", server->tokens_->size(),
                         " token(s)), a tenant per token");
  spdlog::info("serving on {} ({}; {}; data {}, {} worker(s) x {} thread(s), reflection {})",
               server->address_, transport_name(options), auth, options.data_dir, options.workers,
               options.threads_per_job, options.reflection ? "on" : "off");
  return server;
}

void LuxboundServer::reload_tokens() {
  if (tokens_ != nullptr) reload_and_log(*tokens_, "SIGHUP");
}

LuxboundServer::~LuxboundServer() {
  if (server_ != nullptr) shutdown();
}

void LuxboundServer::shutdown() {
  std::call_once(shutdown_once_, [this] {
    spdlog::info("shutting down: no new jobs; running jobs get {} to finish",
                 absl::FormatDuration(options_.shutdown_grace));
    {
      std::lock_guard lock(health_mu_);
      draining_ = true;
    }
    service_->start_draining();
    if (grpc::HealthCheckServiceInterface* health = server_->GetHealthCheckService()) {
      health->SetServingStatus(false);
    }
    pool_->drain(absl::Now() + options_.shutdown_grace);
    sweeper_->stop();
    if (token_watcher_ != nullptr) token_watcher_->stop();
    events_.close();
    server_->Shutdown(absl::ToChronoTime(absl::Now() + kRpcShutdownGrace));
    server_->Wait();
    spdlog::info("stopped");
  });
}

}  // namespace luxbound::service

#include "server/service/luxbound_server.h"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/impl/server_builder_option.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server_builder.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "server/service/bearer_auth.h"
#include "server/service/database_url.h"
#include "server/service/job_id.h"
#include "server/service/logging.h"
#include "server/service/postgres_job_store.h"
#include "server/service/server_credentials.h"
#include "server/service/service_limits.h"
#include "server/service/sqlite_job_store.h"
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
  if (options.lease < kMinLease || options.lease > kMaxLease) {
    return absl::InvalidArgumentError(absl::StrCat("lease must be in [",
                                                   absl::FormatDuration(kMinLease), ", ",
                                                   absl::FormatDuration(kMaxLease), "]"));
  }
  if (options.replica_id.size() > 128) {
    return absl::InvalidArgumentError("replica id must be at most 128 bytes");
  }
  if (options.store != "sqlite") {
    if (absl::Status s = check_database_url(options.store); !s.ok()) return s;
  }
  return check_quotas(options.quotas);
}

absl::StatusOr<std::unique_ptr<JobStore>> open_store(const ServerOptions& options) {
  if (options.store == "sqlite") {
    absl::StatusOr<std::unique_ptr<SqliteJobStore>> store = SqliteJobStore::open(options.data_dir);
    if (!store.ok()) return store.status();
    return std::unique_ptr<JobStore>(*std::move(store));
  }
  absl::StatusOr<std::unique_ptr<PostgresJobStore>> store = PostgresJobStore::open(options.store);
  if (!store.ok()) {
    return absl::Status(store.status().code(), absl::StrCat(describe_database_url(options.store),
                                                            ": ", store.status().message()));
  }
  return std::unique_ptr<JobStore>(*std::move(store));
}

// The host name and 8 random hex digits: unique per process, readable in the store.
std::string default_replica_id() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0 || host[0] == 0) std::snprintf(host, 8, "replica");
  return absl::StrCat(host, "-", new_job_id().substr(0, 8));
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
  absl::StatusOr<std::unique_ptr<JobStore>> store = open_store(options);
  if (!store.ok()) return store.status();
  server->store_ = *std::move(store);
  server->lease_ = {options.replica_id.empty() ? default_replica_id() : options.replica_id,
                    options.lease};
  // Before any worker claims: jobs whose server died (with SQLite: every job left RUNNING,
  // since the file's lock proves their server gone).
  absl::StatusOr<Recovery> recovery =
      server->store_->requeue_expired(absl::Now(), kMaxCrashRequeues);
  if (!recovery.ok()) return recovery.status();
  log_requeued(*recovery);

  server->monitor_ = std::make_unique<StoreWriteMonitor>(server->store_.get(), kStoreProbeInterval);
  server->service_ = std::make_unique<LightingAnalysisService>(
      ServiceContext{server->monitor_.get(), &server->events_, &server->running_,
                     server->tokens_.get(), options.quotas, server->monitor_.get(),
                     options.max_message_bytes, server->lease_.heartbeat()},
      [self] { self->pool_->notify(); });
  server->pool_ = std::make_unique<WorkerPool>(
      JobRunnerContext{server->monitor_.get(), &server->events_, &server->running_,
                       options.threads_per_job, server->lease_},
      options.workers);
  server->lease_keeper_ = std::make_unique<LeaseKeeper>(
      server->monitor_.get(), &server->running_, server->lease_, [self] { self->pool_->notify(); });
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
  const std::string store_name = options.store == "sqlite" ? absl::StrCat("data ", options.data_dir)
                                                           : describe_database_url(options.store);
  spdlog::info(
      "serving on {} ({}; {}; {}; replica {}, lease {}; {} worker(s) x {} thread(s), "
      "reflection {})",
      server->address_, transport_name(options), auth, store_name, server->lease_.replica,
      absl::FormatDuration(options.lease), options.workers, options.threads_per_job,
      options.reflection ? "on" : "off");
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
    lease_keeper_->stop();  // after the drain: the running jobs needed their heartbeats
    sweeper_->stop();
    if (token_watcher_ != nullptr) token_watcher_->stop();
    events_.close();
    server_->Shutdown(absl::ToChronoTime(absl::Now() + kRpcShutdownGrace));
    server_->Wait();
    spdlog::info("stopped");
  });
}

}  // namespace luxbound::service

// luxbound-server: the lighting-analysis gRPC service (luxbound.v1.LightingAnalysis).
// Prints "listening on HOST:PORT" on stdout once it serves; logs go to stderr. SIGTERM or
// SIGINT drains and stops it (exit 0); a second signal while draining exits at once (the
// jobs still running are re-queued at the next start). SIGHUP reloads the tokens file.
#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "CLI/CLI.hpp"
#include "server/service/logging.h"
#include "server/service/luxbound_server.h"
#include "server/service/server_options.h"
#include "spdlog/spdlog.h"

namespace {

using luxbound::service::LogFormat;
using luxbound::service::ServerOptions;
using luxbound::service::TenantQuotas;

constexpr int kExitError = 1;
constexpr int kExitUsage = 2;

struct Flags {
  ServerOptions server;
  double retention_hours = 168;
  double shutdown_grace_seconds = 20;
  double lease_seconds = 15;
  bool no_reflection = false;  // the default since reflection is off; kept for old configs
  std::string log_level = "info";
  std::string log_format = "text";
};

int default_threads_per_job(int workers) {
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, hardware / std::max(1, workers));
}

void add_flags(CLI::App& app, Flags& flags, CLI::Option** threads_option) {
  app.set_config("--config", "",
                 "read flags from a TOML file: one `name = value` line per flag, named as the "
                 "long flag without its dashes (e.g. data-dir = \"/var/lib/luxbound\"); "
                 "flags on the command line win");
  app.add_option("--listen", flags.server.listen,
                 "HOST:PORT to listen on (IPv6 hosts in brackets); port 0 picks a free port")
      ->capture_default_str();
  app.add_option("--store", flags.server.store,
                 "job store: sqlite (in --data-dir, one server) or a PostgreSQL URL "
                 "postgresql://HOST[:PORT]/DATABASE?user=USER shared by replicas; no password "
                 "in it: PGPASSWORD or a password file (PGPASSFILE, ~/.pgpass)")
      ->capture_default_str();
  app.add_option("--data-dir", flags.server.data_dir,
                 "directory of the SQLite job store (jobs.sqlite3); created if missing")
      ->capture_default_str();
  app.add_option("--replica-id", flags.server.replica_id,
                 "this server's name in the job leases (default: host name and a random "
                 "suffix, new at every start)");
  app.add_option("--lease-seconds", flags.lease_seconds,
                 "how long a claimed job stays leased without a heartbeat; a job whose server "
                 "died is re-queued by another replica after this, s (0.5 to 3600)")
      ->check(CLI::Range(0.5, 3600.0))
      ->capture_default_str();
  app.add_option("--workers", flags.server.workers, "jobs solved at once")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  *threads_option =
      app.add_option("--threads-per-job", flags.server.threads_per_job,
                     "engine threads of each job (default: hardware threads / workers, >= 1)")
          ->check(CLI::Range(1, 1024));
  app.add_option("--max-message-bytes", flags.server.max_message_bytes,
                 "largest request or response, bytes (the default holds a 1 M-triangle scene)")
      ->check(CLI::Range(int64_t{4} << 20, int64_t{INT32_MAX}))
      ->capture_default_str();
  app.add_option("--retention-hours", flags.retention_hours,
                 "delete finished jobs this many hours after they ended; 0 keeps them forever")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--log-level", flags.log_level, "trace, debug, info, warn or error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}))
      ->capture_default_str();
  app.add_option("--log-format", flags.log_format,
                 "text (one line per event) or json (one object per line)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  CLI::Option* reflection = app.add_flag("--reflection", flags.server.reflection,
                                         "offer gRPC server reflection (off by default)");
  app.add_flag("--no-reflection", flags.no_reflection,
               "do not offer reflection: the default; accepted so that older configs still work")
      ->excludes(reflection);
  app.add_option("--tls-cert", flags.server.tls_cert,
                 "TLS certificate chain (PEM) of the gRPC port; needs --tls-key");
  app.add_option("--tls-key", flags.server.tls_key,
                 "TLS private key (PEM, unencrypted) of --tls-cert");
  app.add_option("--tls-client-ca", flags.server.tls_client_ca,
                 "mutual TLS: clients must present a certificate signed by this CA (PEM)");
  app.add_flag("--insecure", flags.server.insecure,
               "allow plaintext on a non-loopback --listen address (without TLS the server "
               "listens on loopback addresses only)");
  app.add_option("--tokens", flags.server.tokens_file,
                 "bearer tokens file: `TENANT SHA256-OF-TOKEN` per line; reloaded on SIGHUP and "
                 "when it changes; without it the server is single-tenant and unauthenticated");
  TenantQuotas& quotas = flags.server.quotas;
  app.add_option("--tenant-max-active-jobs", quotas.max_active_jobs,
                 "most QUEUED + RUNNING jobs per tenant; 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--tenant-max-stored-bytes", quotas.max_stored_bytes,
                 "most bytes of scenes, targets and results stored per tenant, checked at "
                 "submission; 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--job-max-seconds", quotas.max_job_seconds,
                 "most targets.budget.max_seconds a job may ask for (more is refused; unset gets "
                 "this if below the engine's 600 s); 0: no cap")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--job-max-elements", quotas.max_job_elements,
                 "most targets.budget.max_elements a job may ask for; 0: no cap")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--job-max-memory-bytes", quotas.max_job_memory_bytes,
                 "most targets.budget.max_memory_bytes a job may ask for; 0: no cap")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--shutdown-grace-seconds", flags.shutdown_grace_seconds,
                 "on SIGTERM, how long running jobs may finish before they are stopped and "
                 "re-queued, s")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

int run(int argc, char** argv) {
  // Signals are taken synchronously by sigwait below; block them before any thread exists
  // so that every thread (gRPC's, the workers) inherits the mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  sigset_t handled_signals = stop_signals;
  sigaddset(&handled_signals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &handled_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);  // a closed stdout must not kill the server
  // Past a file size limit (RLIMIT_FSIZE) a write fails with EFBIG, which the job store
  // handles like a full disk; the default action of SIGXFSZ would kill the server instead.
  signal(SIGXFSZ, SIG_IGN);

  CLI::App app{"luxbound-server: the luxbound lighting-analysis gRPC service", "luxbound-server"};
  Flags flags;
  CLI::Option* threads_option = nullptr;
  add_flags(app, flags, &threads_option);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  }
  if (threads_option->count() == 0) {
    flags.server.threads_per_job = default_threads_per_job(flags.server.workers);
  }
  flags.server.retention = flags.retention_hours == 0 ? absl::ZeroDuration()
                                                      : absl::Seconds(flags.retention_hours * 3600);
  flags.server.shutdown_grace = absl::Seconds(flags.shutdown_grace_seconds);
  flags.server.lease = absl::Seconds(flags.lease_seconds);
  if (absl::Status s = luxbound::service::configure_logging(
          flags.log_level, flags.log_format == "json" ? LogFormat::kJson : LogFormat::kText);
      !s.ok()) {
    std::cerr << "luxbound-server: " << s.message() << "\n";
    return kExitUsage;
  }

  absl::StatusOr<std::unique_ptr<luxbound::service::LuxboundServer>> server =
      luxbound::service::LuxboundServer::start(flags.server);
  if (!server.ok()) {
    spdlog::critical("cannot start: {}", server.status().ToString());
    return kExitError;
  }
  std::cout << "listening on " << (*server)->address() << std::endl;  // the tests wait for it

  int signal_number = 0;
  for (;;) {
    sigwait(&handled_signals, &signal_number);
    if (signal_number != SIGHUP) break;
    (*server)->reload_tokens();
  }
  spdlog::info("received {}", signal_number == SIGTERM ? "SIGTERM" : "SIGINT");
  std::thread([stop_signals] {
    int again = 0;
    sigwait(&stop_signals, &again);
    spdlog::warn("second signal while draining: exiting now");
    std::_Exit(kExitError);
  }).detach();
  (*server)->shutdown();
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return run(argc, argv); }

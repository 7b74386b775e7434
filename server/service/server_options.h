// Everything luxbound-server is configured with (flags or the TOML config file; see
// server/main.cpp for the flag names and defaults).
#pragma once

#include <cstdint>
#include <string>

#include "absl/time/time.h"
#include "server/service/service_limits.h"
#include "server/service/tenant_quotas.h"

namespace luxbound::service {

struct ServerOptions {
  // HOST:PORT to listen on (IPv6 hosts in brackets); port 0 picks a free port.
  std::string listen = "127.0.0.1:50051";
  // Holds jobs.sqlite3; created if missing.
  std::string data_dir = "./luxbound-data";
  // Job workers (jobs solved at once), >= 1.
  int workers = 1;
  // SolveOptions.threads of every job, >= 1.
  int threads_per_job = 1;
  // Largest request and response, bytes, >= 4 MiB.
  int64_t max_message_bytes = kDefaultMaxMessageBytes;
  // Finished jobs are deleted this long after they ended; zero keeps them forever.
  absl::Duration retention = absl::Hours(168);
  // gRPC server reflection (for grpcurl and the like); off unless asked for.
  bool reflection = false;
  // TLS: PEM certificate chain and private key (both or neither). With tls_client_ca,
  // mutual TLS: clients need a certificate signed by that CA (PEM).
  std::string tls_cert, tls_key, tls_client_ca;
  // Plaintext on a non-loopback address (refused without it).
  bool insecure = false;
  // The tokens file (tenant + SHA-256 per line, tenant_tokens.h); empty: single-tenant mode,
  // no authentication.
  std::string tokens_file;
  TenantQuotas quotas;
  // On shutdown, running jobs may finish for this long before they are stopped and
  // re-queued.
  absl::Duration shutdown_grace = absl::Seconds(20);
};

}  // namespace luxbound::service

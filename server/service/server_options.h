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
  // The job store: "sqlite" (jobs.sqlite3 in data_dir, one server) or a postgresql:// URL
  // without a password (database_url.h), shared by several replicas.
  std::string store = "sqlite";
  // Holds jobs.sqlite3; created if missing.
  std::string data_dir = "./luxbound-data";
  // This server among the replicas of one store (in the leases it takes); empty: the host
  // name and a random suffix, new at every start.
  std::string replica_id;
  // How long a claim or a heartbeat holds a job; a job whose lease ran out (its server died)
  // is re-queued by any replica. Heartbeats come every quarter of it, at most every second.
  absl::Duration lease = absl::Seconds(15);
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

// The transport security of the gRPC port, from the server options:
//   --tls-cert/--tls-key            TLS (PEM files);
//   + --tls-client-ca               mutual TLS: clients must present a certificate it signed;
//   neither                         plaintext, on loopback addresses only unless --insecure.
// Bearer tokens (--tokens) need TLS, or a loopback address (then gRPC's local credentials,
// which carry plaintext but let the token check run); tokens in plaintext across a network
// are refused even with --insecure.
#pragma once

#include <grpcpp/security/auth_metadata_processor.h>
#include <grpcpp/security/server_credentials.h>

#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "server/service/server_options.h"

namespace luxbound::service {

// 127.0.0.0/8, [::1] and localhost.
bool is_loopback_host(std::string_view host);

// Credentials for listening on `host` (listen_host() of options.listen), with `processor`
// (may be null: no token check) attached. INVALID_ARGUMENT naming the flag for unreadable
// or mismatched PEM files and refused combinations.
absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> server_credentials(
    const ServerOptions& options, std::string_view host,
    std::shared_ptr<grpc::AuthMetadataProcessor> processor);

// "TLS", "mutual TLS" or "plaintext", for the start-up log line.
std::string transport_name(const ServerOptions& options);

}  // namespace luxbound::service

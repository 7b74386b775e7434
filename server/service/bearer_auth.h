// Bearer-token authentication (`authorization: Bearer <token>` metadata), checked in ONE
// place for every RPC: gRPC's AuthMetadataProcessor runs before any handler and answers
// UNAUTHENTICATED for a missing or unknown token. The health service stays open for probes.
//
// Why handlers still read the token: in gRPC 1.51 the AuthContext the processor may write
// to is shared by every call of a connection (checked: a property added for one call shows
// in the next), and a proxy such as Envoy multiplexes many clients over one connection. So
// the processor only admits or refuses, and caller_tenant() maps the call's own (already
// checked) token to its tenant.
#pragma once

#include <grpcpp/security/auth_metadata_processor.h>
#include <grpcpp/server_context.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "server/service/tenant_tokens.h"

namespace luxbound::service {

// The token of an `authorization` value "Bearer <token>" (the scheme in any case); nullopt
// for another scheme or an empty token.
std::optional<std::string_view> bearer_token(std::string_view authorization);

// Methods open without a token: the gRPC health service.
bool is_open_method(std::string_view path);

class BearerAuthProcessor final : public grpc::AuthMetadataProcessor {
 public:
  explicit BearerAuthProcessor(const TenantTokens* tokens) : tokens_(tokens) {}

  // A hash and a table scan: cheap enough to run on gRPC's own thread.
  bool IsBlocking() const override { return false; }
  grpc::Status Process(const InputMetadata& metadata, grpc::AuthContext* context,
                       OutputMetadata* consumed, OutputMetadata* response) override;

 private:
  const TenantTokens* tokens_;
};

// The tenant of the call: "" without tokens (single-tenant mode); with tokens, the tenant
// of the call's bearer token, or UNAUTHENTICATED (only if the tokens file was reloaded
// between the processor's check and this call).
absl::StatusOr<std::string> caller_tenant(const grpc::ServerContextBase& context,
                                          const TenantTokens* tokens);

}  // namespace luxbound::service

#include "server/service/bearer_auth.h"

#include "absl/strings/match.h"

namespace luxbound::service {
namespace {

constexpr std::string_view kAuthorization = "authorization";
constexpr std::string_view kScheme = "bearer ";

constexpr const char* kMissing =
    "this server needs a bearer token: send the metadata `authorization: Bearer <token>` "
    "(luxbound: --token-file FILE or $LUXBOUND_TOKEN)";
constexpr const char* kRejected = "the bearer token is not valid on this server";

std::string_view view(grpc::string_ref ref) { return {ref.data(), ref.size()}; }

// The tenant of a call's metadata; the error is what the client is told.
template <typename Metadata>
absl::StatusOr<std::string> tenant_of_metadata(const Metadata& metadata,
                                               const TenantTokens& tokens) {
  const auto [first, last] =
      metadata.equal_range(grpc::string_ref(kAuthorization.data(), kAuthorization.size()));
  if (first == last) return absl::UnauthenticatedError(kMissing);
  if (std::next(first) != last) {
    return absl::UnauthenticatedError("send one `authorization` metadata entry, not several");
  }
  const std::optional<std::string_view> token = bearer_token(view(first->second));
  if (!token) return absl::UnauthenticatedError(kMissing);
  std::optional<std::string> tenant = tokens.tenant_of(*token);
  if (!tenant) return absl::UnauthenticatedError(kRejected);
  return *std::move(tenant);
}

}  // namespace

std::optional<std::string_view> bearer_token(std::string_view authorization) {
  if (authorization.size() <= kScheme.size() ||
      !absl::EqualsIgnoreCase(absl::string_view(authorization.data(), kScheme.size()),
                              absl::string_view(kScheme.data(), kScheme.size()))) {
    return std::nullopt;
  }
  return authorization.substr(kScheme.size());
}

bool is_open_method(std::string_view path) { return path.starts_with("/grpc.health.v1.Health/"); }

grpc::Status BearerAuthProcessor::Process(const InputMetadata& metadata, grpc::AuthContext*,
                                          OutputMetadata*, OutputMetadata*) {
  const auto path = metadata.find(":path");
  if (path != metadata.end() && is_open_method(view(path->second))) return grpc::Status::OK;
  const absl::StatusOr<std::string> tenant = tenant_of_metadata(metadata, *tokens_);
  if (!tenant.ok()) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, std::string(tenant.status().message()));
  }
  return grpc::Status::OK;
}

absl::StatusOr<std::string> caller_tenant(const grpc::ServerContextBase& context,
                                          const TenantTokens* tokens) {
  if (tokens == nullptr) return std::string();
  return tenant_of_metadata(context.client_metadata(), *tokens);
}

}  // namespace luxbound::service

#include "client/service_channel.h"

#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/support/channel_arguments.h>
#include <grpcpp/support/client_interceptor.h>

#include <chrono>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <tuple>

#include "CLI/CLI.hpp"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "client/exit_codes.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace luxbound::client {

namespace {

constexpr std::string_view kHttpsScheme = "https://";

// Adds `authorization: Bearer <token>` to every call of the channel, TLS or plaintext
// (call credentials would refuse a plaintext loopback channel).
class BearerTokenInterceptor final : public grpc::experimental::Interceptor {
 public:
  explicit BearerTokenInterceptor(const std::string* header) : header_(header) {}
  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(
            grpc::experimental::InterceptionHookPoints::PRE_SEND_INITIAL_METADATA)) {
      methods->GetSendInitialMetadata()->insert({"authorization", *header_});
    }
    methods->Proceed();
  }

 private:
  const std::string* header_;
};

class BearerTokenInterceptorFactory final
    : public grpc::experimental::ClientInterceptorFactoryInterface {
 public:
  explicit BearerTokenInterceptorFactory(std::string token)
      : header_(absl::StrCat("Bearer ", token)) {}
  grpc::experimental::Interceptor* CreateClientInterceptor(
      grpc::experimental::ClientRpcInfo*) override {
    return new BearerTokenInterceptor(&header_);
  }

 private:
  const std::string header_;  // lives as long as the channel, which owns the factory
};

absl::StatusOr<std::string> read_text(std::string_view flag, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::InvalidArgumentError(
        absl::StrCat("--", std::string(flag), " ", path, ": cannot read it"));
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The bearer token: --token-file's first line, else $LUXBOUND_TOKEN; empty: none.
absl::StatusOr<std::string> bearer_token(const ServiceOptions& options) {
  std::string token;
  if (!options.token_file.empty()) {
    absl::StatusOr<std::string> text = read_text("token-file", options.token_file);
    if (!text.ok()) return text.status();
    token = text->substr(0, text->find('\n'));
  } else if (const char* from_env = std::getenv(kTokenEnvironmentVariable)) {
    token = from_env;
  }
  token = std::string(absl::StripAsciiWhitespace(token));
  for (const char c : token) {
    if (c <= ' ' || c > '~') {
      return absl::InvalidArgumentError(
          "the bearer token must be printable ASCII without spaces");  // never echoed
    }
  }
  return token;
}

absl::StatusOr<std::shared_ptr<grpc::ChannelCredentials>> channel_credentials(
    const ServiceOptions& options, bool tls) {
  if (!tls) return grpc::InsecureChannelCredentials();
  if (options.tls_cert.empty() != options.tls_key.empty()) {
    return absl::InvalidArgumentError("--tls-cert and --tls-key must be given together");
  }
  grpc::SslCredentialsOptions ssl;
  for (const auto& [flag, path, pem] :
       {std::tuple{"tls-ca", &options.tls_ca, &ssl.pem_root_certs},
        std::tuple{"tls-cert", &options.tls_cert, &ssl.pem_cert_chain},
        std::tuple{"tls-key", &options.tls_key, &ssl.pem_private_key}}) {
    if (path->empty()) continue;
    absl::StatusOr<std::string> text = read_text(flag, *path);
    if (!text.ok()) return text.status();
    *pem = *std::move(text);
  }
  return grpc::SslCredentials(ssl);
}

}  // namespace

void add_server_flag(CLI::App& command, ServiceOptions& options) {
  command
      .add_option(
          "--server", options.server,
          absl::StrCat("the luxbound-server to talk to (default: $", kServerEnvironmentVariable,
                       ", else ", kDefaultServer, "); https://HOST:PORT means TLS"))
      ->type_name("HOST:PORT")
      ->envname(kServerEnvironmentVariable);
  command.add_flag("--tls", options.tls,
                   "connect with TLS, trusting the system's CAs unless --tls-ca is given");
  command.add_option("--tls-ca", options.tls_ca, "TLS: trust the CA certificates of this PEM file")
      ->type_name("FILE");
  command
      .add_option("--tls-cert", options.tls_cert,
                  "mutual TLS: this client certificate (PEM); needs --tls-key")
      ->type_name("FILE");
  command.add_option("--tls-key", options.tls_key, "mutual TLS: the key of --tls-cert (PEM)")
      ->type_name("FILE");
  command
      .add_option("--token-file", options.token_file,
                  absl::StrCat("send the bearer token in this file's first line (default: $",
                               kTokenEnvironmentVariable, ", if set)"))
      ->type_name("FILE");
}

ServiceConnection::ServiceConnection(const ServiceOptions& options) : address_(options.server) {
  std::string target = options.server;
  const bool https = target.starts_with(kHttpsScheme);
  if (https) target = target.substr(kHttpsScheme.size());
  const bool tls = https || options.tls || !options.tls_ca.empty() || !options.tls_cert.empty() ||
                   !options.tls_key.empty();
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(INT_MAX);
  args.SetMaxSendMessageSize(INT_MAX);
  // The server accepts a ping every 10 s or more; 60 s keeps a watch alive through a long
  // refinement round, which sends nothing (0: no limit on pings without data).
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, 60 * 1000);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 20 * 1000);
  args.SetInt(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  absl::StatusOr<std::shared_ptr<grpc::ChannelCredentials>> credentials =
      channel_credentials(options, tls);
  absl::StatusOr<std::string> token = bearer_token(options);
  if (!credentials.ok() || !token.ok()) {
    setup_ = !credentials.ok() ? credentials.status() : token.status();
    credentials = grpc::InsecureChannelCredentials();
    token = std::string();
  }
  std::vector<std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface>> interceptors;
  if (!token->empty()) {
    interceptors.push_back(std::make_unique<BearerTokenInterceptorFactory>(*std::move(token)));
  }
  channel_ = grpc::experimental::CreateCustomChannelWithInterceptors(target, *credentials, args,
                                                                     std::move(interceptors));
}

int ServiceConnection::report_setup(std::ostream& err) const {
  err << "luxbound: " << setup_.message() << "\n";
  return kExitInvalidInput;
}

void ServiceConnection::set_unary_deadline(grpc::ClientContext* context) {
  context->set_deadline(
      std::chrono::system_clock::now() +
      std::chrono::milliseconds(static_cast<int64_t>(kUnaryDeadlineSeconds * 1000)));
}

int ServiceConnection::report(const grpc::Status& status, const std::string& action,
                              std::ostream& err) const {
  const std::string& message = status.error_message();
  switch (status.error_code()) {
    case grpc::StatusCode::UNAVAILABLE:
      // A connection that works means the server itself refused (it drains for shutdown).
      if (channel_->GetState(/*try_to_connect=*/false) != GRPC_CHANNEL_READY) {
        err << "luxbound: cannot reach the server at " << address_ << ": " << message << "\n";
      } else {
        err << "luxbound: the server at " << address_ << " is unavailable: " << message << "\n";
      }
      return kExitError;
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      err << "luxbound: cannot " << action << ": the server at " << address_
          << " did not answer within " << kUnaryDeadlineSeconds << " s\n";
      return kExitError;
    case grpc::StatusCode::INVALID_ARGUMENT: {
      const std::vector<api::FieldViolation> violations = field_violations(status);
      err << "luxbound: cannot " << action << ": invalid request"
          << (violations.empty() ? ": " + message : "") << "\n";
      for (const api::FieldViolation& v : violations) err << "  " << to_string(v) << "\n";
      return kExitInvalidInput;
    }
    case grpc::StatusCode::NOT_FOUND:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::ALREADY_EXISTS:
      // The server's messages name the job and its state, e.g. "jobs/... is RUNNING; ...".
      err << "luxbound: cannot " << action << ": " << message << "\n";
      return kExitError;
    case grpc::StatusCode::UNAUTHENTICATED:
      err << "luxbound: cannot " << action << ": the server at " << address_
          << " did not accept the credentials: " << message << "\n";
      return kExitError;
    case grpc::StatusCode::UNIMPLEMENTED:
      err << "luxbound: cannot " << action << ": the server at " << address_
          << " does not implement it (" << message << ")\n";
      return kExitError;
    default:
      err << "luxbound: cannot " << action << ": "
          << absl::StatusCodeToString(static_cast<absl::StatusCode>(status.error_code())) << ": "
          << message << "\n";
      return kExitError;
  }
}

std::vector<api::FieldViolation> field_violations(const grpc::Status& status) {
  std::vector<api::FieldViolation> violations;
  google::rpc::Status details;
  if (status.error_details().empty() || !details.ParseFromString(status.error_details())) {
    return violations;
  }
  for (const google::protobuf::Any& any : details.details()) {
    google::rpc::BadRequest bad_request;
    if (!any.Is<google::rpc::BadRequest>() || !any.UnpackTo(&bad_request)) continue;
    for (const google::rpc::BadRequest::FieldViolation& v : bad_request.field_violations()) {
      violations.push_back({v.field(), v.description()});
    }
  }
  return violations;
}

}  // namespace luxbound::client

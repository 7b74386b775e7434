// The connection of the service commands (`submit`, `watch`, `result`, ...) to luxbound-server:
// the --server flag, the channel, deadlines, and what a failed call prints.
#pragma once

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>
#include <grpcpp/support/status.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "server/api/field_violation.h"

namespace CLI {
class App;
}  // namespace CLI

namespace luxbound::client {

inline constexpr char kDefaultServer[] = "127.0.0.1:50051";
inline constexpr char kServerEnvironmentVariable[] = "LUXBOUND_SERVER";
// Unary calls (submit, get, list, cancel, delete, result, health) give up after this long.
inline constexpr double kUnaryDeadlineSeconds = 30;

inline constexpr char kTokenEnvironmentVariable[] = "LUXBOUND_TOKEN";

struct ServiceOptions {
  std::string server = kDefaultServer;  // HOST:PORT, or https://HOST:PORT for TLS
  bool tls = false;                     // TLS (also implied by https:// and the --tls-* files)
  std::string tls_ca;                   // PEM roots to trust; empty: the system's
  std::string tls_cert, tls_key;        // a client certificate and key, for mutual TLS
  std::string token_file;               // the bearer token; empty: $LUXBOUND_TOKEN, if set
};

// Adds --server HOST:PORT (default: $LUXBOUND_SERVER, else kDefaultServer), --tls,
// --tls-ca, --tls-cert, --tls-key and --token-file to `command`.
void add_server_flag(CLI::App& command, ServiceOptions& options);

// A connection to the server. Messages up to 2 GiB are accepted (a result of a big scene is
// far beyond gRPC's default 4 MiB), and keepalive pings hold hour-long watch streams open
// through NATs and proxies.
class ServiceConnection {
 public:
  // Reads the TLS files and the token; a problem with them is in setup().
  explicit ServiceConnection(const ServiceOptions& options);

  // OK, or why the connection could not be set up (an unreadable --tls-ca, --token-file...);
  // then the channel is not usable.
  const absl::Status& setup() const { return setup_; }
  // Prints setup()'s problem ("luxbound: ...") and returns kExitInvalidInput.
  int report_setup(std::ostream& err) const;

  const std::string& address() const { return address_; }
  const std::shared_ptr<grpc::Channel>& channel() const { return channel_; }

  // Sets the deadline of a unary call: kUnaryDeadlineSeconds from now.
  static void set_unary_deadline(grpc::ClientContext* context);

  // Prints why a call failed, e.g. "luxbound: cannot reach the server at HOST:PORT: ...",
  // and returns the exit code: kExitInvalidInput for INVALID_ARGUMENT (then every field
  // violation follows on its own "  field: reason" line), else kExitError. `action` says
  // what failed, e.g. "get the result of jobs/0123456789abcdef".
  int report(const grpc::Status& status, const std::string& action, std::ostream& err) const;

 private:
  std::string address_;
  absl::Status setup_;
  std::shared_ptr<grpc::Channel> channel_;
};

// The google.rpc.BadRequest field violations of an error, from the google.rpc.Status in its
// grpc-status-details-bin trailer (AIP-193); empty if it has none.
std::vector<api::FieldViolation> field_violations(const grpc::Status& status);

}  // namespace luxbound::client

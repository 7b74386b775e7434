#include "client/health_command.h"

#include "CLI/CLI.hpp"
#include "client/exit_codes.h"
#include "grpc/health/v1/health.grpc.pb.h"

namespace luxbound::client {

using grpc::health::v1::HealthCheckResponse;

CLI::App* add_health_subcommand(CLI::App& app, HealthCommandOptions& options) {
  CLI::App* health = app.add_subcommand(
      "health",
      "Ask the server's gRPC health service whether it serves: prints SERVING or NOT_SERVING "
      "(while it drains for shutdown).");
  health->footer("Exit status: 0 SERVING, 1 anything else (not serving, unreachable).");
  health
      ->add_option("--service", options.service_name,
                   "the service to check, e.g. luxbound.v1.LightingAnalysis (default: the "
                   "server as a whole)")
      ->type_name("NAME");
  add_server_flag(*health, options.service);
  return health;
}

int run_health_command(const HealthCommandOptions& options, std::ostream& out, std::ostream& err) {
  const ServiceConnection connection(options.service);
  if (!connection.setup().ok()) return connection.report_setup(err);
  auto stub = grpc::health::v1::Health::NewStub(connection.channel());
  grpc::ClientContext context;
  ServiceConnection::set_unary_deadline(&context);
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(options.service_name);
  HealthCheckResponse response;
  const grpc::Status status = stub->Check(&context, request, &response);
  if (status.error_code() == grpc::StatusCode::NOT_FOUND) {
    out << HealthCheckResponse::ServingStatus_Name(HealthCheckResponse::SERVICE_UNKNOWN) << "\n";
    return kExitError;
  }
  if (!status.ok()) return connection.report(status, "check the server's health", err);
  out << HealthCheckResponse::ServingStatus_Name(response.status()) << "\n";
  return response.status() == HealthCheckResponse::SERVING ? kExitOk : kExitError;
}

}  // namespace luxbound::client

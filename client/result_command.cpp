#include "client/result_command.h"

#include <chrono>
#include <memory>
#include <string>

#include "CLI/CLI.hpp"
#include "client/exit_codes.h"
#include "client/lighting_report_text.h"
#include "client/result_csv.h"
#include "client/solve_summary.h"
#include "luxbound/v1/service.grpc.pb.h"
#include "server/api/json_stream.h"
#include "server/api/result_from_proto.h"
#include "server/api/scene_conversion.h"

namespace luxbound::client {
namespace {

using Stub = v1::LightingAnalysis::Stub;

// The job's targets (for the summary and the CSV's cell verdicts) and scene name.
grpc::Status get_job(Stub& stub, const std::string& name, v1::Job* job) {
  grpc::ClientContext context;
  ServiceConnection::set_unary_deadline(&context);
  v1::GetJobRequest request;
  request.set_name(name);
  return stub.GetJob(&context, request, job);
}

grpc::Status get_result_unary(Stub& stub, const std::string& name, v1::SolveResult* result) {
  grpc::ClientContext context;
  ServiceConnection::set_unary_deadline(&context);
  v1::GetResultRequest request;
  request.set_name(name);
  return stub.GetResult(&context, request, result);
}

// StreamResult, so that a result of any size arrives (GetResult is one message, limited by
// the server's --max-message-bytes); GetResult for a server that predates it.
grpc::Status get_result(Stub& stub, const std::string& name, v1::SolveResult* result) {
  grpc::ClientContext context;
  // Longer than a unary call's: 2 GiB at a slow 4 MB/s still fits, a hung server does not.
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::minutes(10));
  v1::GetResultRequest request;
  request.set_name(name);
  std::unique_ptr<grpc::ClientReader<v1::ResultChunk>> reader =
      stub.StreamResult(&context, request);
  std::string bytes;
  int64_t total = -1;
  v1::ResultChunk chunk;
  while (reader->Read(&chunk)) {
    if (total < 0) {
      total = chunk.total_bytes();
      if (total > 0) bytes.reserve(static_cast<size_t>(total));
    }
    bytes += chunk.data();
  }
  grpc::Status status = reader->Finish();
  if (status.error_code() == grpc::StatusCode::UNIMPLEMENTED) {
    return get_result_unary(stub, name, result);
  }
  if (!status.ok()) return status;
  if (static_cast<int64_t>(bytes.size()) != total || !result->ParseFromString(bytes)) {
    return grpc::Status(grpc::StatusCode::DATA_LOSS,
                        "the streamed result is incomplete or does not parse (" +
                            std::to_string(bytes.size()) + " of " + std::to_string(total) +
                            " bytes)");
  }
  return grpc::Status::OK;
}

void print_table(const v1::Job& job, const v1::SolveResult& result, std::ostream& out) {
  SummaryContext context;
  context.scene_name = job.scene_name();
  context.criterion = api::to_engine_criterion(job.targets().criterion());
  if (job.targets().has_max_width_lux()) context.max_width_lux = job.targets().max_width_lux();
  if (job.targets().has_max_relative_width()) {
    context.max_relative_width = job.targets().max_relative_width();
  }
  context.from_server = true;
  const SolveResult engine_result = api::from_proto_result(result);
  out << "job " << job.name() << "\n";
  print_solve_summary(context, engine_result, out);
  print_lighting_report(result, out);
}

}  // namespace

CLI::App* add_result_subcommand(CLI::App& app, ResultCommandOptions& options) {
  CLI::App* result = app.add_subcommand(
      "result",
      "Print the result of a SUCCEEDED job: table (the summary `solve` prints, with the "
      "luminaires as read and the EN 12464-1 verdict when the scene names its areas), "
      "json (the luxbound.v1.SolveResult JSON that `solve --out` writes) or csv (a row per "
      "point, grid cell, grid and surface quantity).");
  result->footer(
      "Exit status: 0 printed, 1 an error (e.g. the job has not SUCCEEDED), 2 invalid "
      "input.");
  result->add_option("JOB", options.job, "the job name, jobs/{id}")->required();
  result
      ->add_option_function<std::string>(
          "--format",
          [&options](const std::string& name) {
            options.format = name == "json"  ? ResultFormat::kJson
                             : name == "csv" ? ResultFormat::kCsv
                                             : ResultFormat::kTable;
          },
          "table, json or csv")
      ->type_name("FORMAT")
      ->check(CLI::IsMember({"table", "json", "csv"}))
      ->default_str("table");
  add_server_flag(*result, options.service);
  return result;
}

int run_result_command(const ResultCommandOptions& options, std::ostream& out, std::ostream& err) {
  const ServiceConnection connection(options.service);
  if (!connection.setup().ok()) return connection.report_setup(err);
  auto stub = v1::LightingAnalysis::NewStub(connection.channel());
  const std::string action = "get the result of " + options.job;
  v1::SolveResult result;
  if (grpc::Status s = get_result(*stub, options.job, &result); !s.ok()) {
    return connection.report(s, action, err);
  }
  if (options.format == ResultFormat::kJson) {
    if (absl::Status s = api::write_message_json(result, out); !s.ok()) {
      err << "luxbound: " << s.message() << "\n";
      return kExitError;
    }
    return kExitOk;
  }
  v1::Job job;
  if (grpc::Status s = get_job(*stub, options.job, &job); !s.ok()) {
    return connection.report(s, action, err);
  }
  if (options.format == ResultFormat::kCsv) {
    const v1::TargetsSummary& t = job.targets();
    write_result_csv(
        result, t.has_max_width_lux() ? std::optional(t.max_width_lux()) : std::nullopt,
        t.has_max_relative_width() ? std::optional(t.max_relative_width()) : std::nullopt, out);
  } else {
    print_table(job, result, out);
  }
  out.flush();
  return out ? kExitOk : kExitError;
}

}  // namespace luxbound::client

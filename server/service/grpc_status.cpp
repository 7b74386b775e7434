#include "server/service/grpc_status.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace luxbound::service {
namespace {

// absl and gRPC number the canonical codes alike (both follow google.rpc.Code).
grpc::StatusCode grpc_code(absl::StatusCode code) { return static_cast<grpc::StatusCode>(code); }

}  // namespace

grpc::Status to_grpc_status(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  google::rpc::Status details;
  details.set_code(static_cast<int32_t>(status.code()));
  details.set_message(std::string(status.message()));
  return grpc::Status(grpc_code(status.code()), std::string(status.message()),
                      details.SerializeAsString());
}

grpc::Status bad_request(std::string_view message,
                         std::span<const api::FieldViolation> violations) {
  google::rpc::BadRequest bad;
  for (const api::FieldViolation& v :
       api::capped_violations(violations, kMaxListedViolations, kMaxViolationBytes)) {
    google::rpc::BadRequest::FieldViolation* out = bad.add_field_violations();
    out->set_field(v.field);
    out->set_description(v.description);
  }
  google::rpc::Status details;
  details.set_code(static_cast<int32_t>(grpc::StatusCode::INVALID_ARGUMENT));
  details.set_message(std::string(message));
  details.add_details()->PackFrom(bad);
  return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, std::string(message),
                      details.SerializeAsString());
}

grpc::Status invalid_field(std::string_view field, std::string_view description) {
  const api::FieldViolation violation{std::string(field), std::string(description)};
  return bad_request(api::to_string(violation), std::span(&violation, 1));
}

}  // namespace luxbound::service

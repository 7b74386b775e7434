// absl::Status and field violations as gRPC statuses (AIP-193): the canonical code, the
// message, and a serialized google.rpc.Status (with a google.rpc.BadRequest for invalid
// requests) that gRPC sends in the grpc-status-details-bin trailer.
#pragma once

#include <grpcpp/support/status.h>

#include <cstddef>
#include <span>
#include <string_view>

#include "absl/status/status.h"
#include "server/api/field_violation.h"

namespace luxbound::service {

// The same code and message; OK stays OK (without details).
grpc::Status to_grpc_status(const absl::Status& status);

// Violations listed in a BadRequest at most, and bytes of their field and description text
// after the first: gRPC refuses trailers over 8 KiB (its default max metadata size), and a
// longer list would turn the answer into RESOURCE_EXHAUSTED. With these, the details of 1500
// problems take 2.5 KiB (3.3 KiB base64-encoded, as measured in tests/service), the worst
// case about 4 KiB.
inline constexpr size_t kMaxListedViolations = 100;
inline constexpr size_t kMaxViolationBytes = 2048;

// INVALID_ARGUMENT with `message` and a BadRequest listing `violations` in order, capped by
// api::capped_violations at the limits above (the last entry then counts the rest).
grpc::Status bad_request(std::string_view message, std::span<const api::FieldViolation> violations);

// INVALID_ARGUMENT for one field: the message is "field: description".
grpc::Status invalid_field(std::string_view field, std::string_view description);

}  // namespace luxbound::service

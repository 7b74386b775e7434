// StreamResult: a SUCCEEDED job's stored result (serialized luxbound.v1.SolveResult) as a
// server stream of chunks, so that a result larger than the message limit can be fetched;
// and the check that keeps GetResult from answering one it cannot send.
#pragma once

#include <grpcpp/grpcpp.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "luxbound/v1/service.grpc.pb.h"

namespace luxbound::service {

// Each chunk carries at most this many bytes of the result.
inline constexpr size_t kResultChunkBytes = size_t{1} << 20;

// Room kept below the message limit for GetResult's own framing.
inline constexpr int64_t kResultMessageHeadroom = 1024;

// OK if a result of `result_bytes` fits in one GetResult answer under `max_message_bytes`;
// otherwise RESOURCE_EXHAUSTED naming the sizes and StreamResult.
grpc::Status check_result_fits(const std::string& job, size_t result_bytes,
                               int64_t max_message_bytes);

// Writes `result` in chunks (the first with total_bytes); CANCELLED if the client goes away.
grpc::Status stream_result(const std::string& result, grpc::ServerContext* context,
                           grpc::ServerWriter<luxbound::v1::ResultChunk>* writer);

}  // namespace luxbound::service

#include "server/service/stream_result_rpc.h"

#include <algorithm>

#include "absl/strings/str_cat.h"

namespace luxbound::service {

grpc::Status check_result_fits(const std::string& job, size_t result_bytes,
                               int64_t max_message_bytes) {
  if (static_cast<int64_t>(result_bytes) + kResultMessageHeadroom <= max_message_bytes) {
    return grpc::Status::OK;
  }
  return grpc::Status(
      grpc::StatusCode::RESOURCE_EXHAUSTED,
      absl::StrCat("the result of ", job, " is ", result_bytes,
                   " bytes, more than one message may carry on this server (--max-message-bytes ",
                   max_message_bytes, "); fetch it with StreamResult (luxbound result does)"));
}

grpc::Status stream_result(const std::string& result, grpc::ServerContext* context,
                           grpc::ServerWriter<luxbound::v1::ResultChunk>* writer) {
  luxbound::v1::ResultChunk chunk;
  chunk.set_total_bytes(static_cast<int64_t>(result.size()));
  size_t offset = 0;
  do {
    if (context->IsCancelled()) {
      return grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");
    }
    const size_t n = std::min(kResultChunkBytes, result.size() - offset);
    chunk.set_data(result.substr(offset, n));
    offset += n;
    if (!writer->Write(chunk)) {
      return grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");
    }
    chunk.Clear();
  } while (offset < result.size());
  return grpc::Status::OK;
}

}  // namespace luxbound::service

// Requests whose bytes do not decode as the method's request message (truncated or random
// bytes, invalid UTF-8 in a string field) are the client's fault: INVALID_ARGUMENT.
//
// gRPC 1.51's sync server decodes the request itself, before any handler runs
// (RpcMethodHandler::Deserialize, GenericDeserialize in grpcpp/impl/codegen/proto_utils.h),
// and answers a failure with INTERNAL and protobuf's InitializationErrorString(), which is
// empty for proto3 messages. The handler never sees the call; the supported place to change
// the answer is a server interceptor: at POST_RECV_MESSAGE the received message is null
// exactly when decoding failed, and at PRE_SEND_STATUS the status can be replaced. Its
// callback handlers (WatchJob is one) answer UNIMPLEMENTED with no message instead.
#pragma once

#include <grpcpp/support/server_interceptor.h>

#include <memory>

namespace luxbound::service {

// For ServerBuilder::experimental().SetInterceptorCreators: turns the INTERNAL (sync) or
// UNIMPLEMENTED (callback) answer to an undecodable request into INVALID_ARGUMENT "the request is
// not a valid {method} request:
// ...". Every other status passes unchanged, RESOURCE_EXHAUSTED too (gRPC's handler for a
// server without free threads also leaves the message null). Unary and server-streaming
// methods only (all of LightingAnalysis): a client stream has no single request to judge.
std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
undecodable_request_interceptor_factory();

}  // namespace luxbound::service

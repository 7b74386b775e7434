#include "server/service/undecodable_request.h"

#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "server/service/grpc_status.h"

namespace luxbound::service {
namespace {

using grpc::experimental::InterceptionHookPoints;

class UndecodableRequestInterceptor final : public grpc::experimental::Interceptor {
 public:
  explicit UndecodableRequestInterceptor(std::string method) : method_(std::move(method)) {}

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::POST_RECV_MESSAGE)) {
      undecodable_ = methods->GetRecvMessage() == nullptr;
    }
    // The sync handlers answer INTERNAL; the callback handlers (WatchJob) UNIMPLEMENTED with
    // no message (UnimplementedWriteReactor in grpcpp/impl/codegen/server_callback_handlers.h).
    const auto answered_for_bad_bytes = [&] {
      const grpc::Status status = methods->GetSendStatus();
      return status.error_code() == grpc::StatusCode::INTERNAL ||
             (status.error_code() == grpc::StatusCode::UNIMPLEMENTED &&
              status.error_message().empty());
    };
    if (undecodable_ &&
        methods->QueryInterceptionHookPoint(InterceptionHookPoints::PRE_SEND_STATUS) &&
        answered_for_bad_bytes()) {
      methods->ModifySendStatus(to_grpc_status(absl::InvalidArgumentError(absl::StrCat(
          "the request is not a valid ", method_,
          " request: its bytes do not decode as the method's request message (truncated or "
          "malformed protobuf, or invalid UTF-8 in a string field)"))));
    }
    methods->Proceed();
  }

 private:
  const std::string method_;
  bool undecodable_ = false;
};

class Factory final : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  grpc::experimental::Interceptor* CreateServerInterceptor(
      grpc::experimental::ServerRpcInfo* info) override {
    // Only methods with one request message: in a client stream the end of the stream also
    // leaves the received message null.
    const auto type = info->type();
    if (type != grpc::experimental::ServerRpcInfo::Type::UNARY &&
        type != grpc::experimental::ServerRpcInfo::Type::SERVER_STREAMING) {
      return nullptr;
    }
    return new UndecodableRequestInterceptor(info->method() == nullptr ? "" : info->method());
  }
};

}  // namespace

std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
undecodable_request_interceptor_factory() {
  return std::make_unique<Factory>();
}

}  // namespace luxbound::service

# The API schema (luxbound.v1) as generated C++. Generated code gets protobuf's own flags,
# not luxbound_flags, and its headers are a SYSTEM include so that they raise no warnings in
# code that includes them.
luxbound_fuzz_coverage()
find_package(Protobuf REQUIRED)

add_library(luxbound_proto STATIC luxbound/v1/scene.proto luxbound/v1/solution.proto)
protobuf_generate(TARGET luxbound_proto LANGUAGE cpp)
# protoc writes luxbound/v1/scene.pb.{h,cc} under the binary dir (imports are relative to
# this directory), so `#include "luxbound/v1/scene.pb.h"` works.
target_include_directories(luxbound_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(luxbound_proto PUBLIC protobuf::libprotobuf)

# The minimal google.rpc protos (Status, BadRequest) that AIP-193 error details need; Debian
# has no googleapis package.
add_library(luxbound_rpc_proto STATIC google/rpc/status.proto google/rpc/error_details.proto)
protobuf_generate(TARGET luxbound_rpc_proto LANGUAGE cpp)
target_include_directories(luxbound_rpc_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(luxbound_rpc_proto PUBLIC protobuf::libprotobuf)

# The jobs API (luxbound.v1.LightingAnalysis) with its gRPC stubs.
find_package(gRPC CONFIG REQUIRED)
add_library(luxbound_service_proto STATIC luxbound/v1/service.proto)
protobuf_generate(TARGET luxbound_service_proto LANGUAGE cpp)
protobuf_generate(TARGET luxbound_service_proto LANGUAGE grpc
                  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>")
target_include_directories(luxbound_service_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(luxbound_service_proto PUBLIC luxbound_proto luxbound_rpc_proto
                                                    gRPC::grpc++ protobuf::libprotobuf)

# grpc.health.v1 for the client's health check (Debian ships no health proto).
add_subdirectory(grpc)

# The API schema (luxbound.v1) as generated C++. Generated code gets protobuf's own flags,
# not luxbound_flags, and its headers are a SYSTEM include so that they raise no warnings in
# code that includes them.
find_package(Protobuf REQUIRED)

add_library(luxbound_proto STATIC luxbound/v1/scene.proto)
protobuf_generate(TARGET luxbound_proto LANGUAGE cpp)
# protoc writes luxbound/v1/scene.pb.{h,cc} under the binary dir (imports are relative to
# this directory), so `#include "luxbound/v1/scene.pb.h"` works.
target_include_directories(luxbound_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(luxbound_proto PUBLIC protobuf::libprotobuf)

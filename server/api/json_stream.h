// Large messages as pretty-printed JSON without holding their whole JSON tree (issue 14).
// protobuf's printer with always_print_primitive_fields builds a tree of every value first
// (about 5 KB per triangle of a scene: 5.7 GB for a 10^6-triangle import); this one prints
// the same bytes piece by piece: any repeated field longer than `chunk` and any message that
// holds one are printed element by element (chunk by chunk), everything else by protobuf.
#pragma once

#include <ostream>

#include "absl/status/status.h"
#include "google/protobuf/message.h"

namespace luxbound::api {

// Elements of a repeated field that protobuf prints at once.
inline constexpr int kJsonChunk = 256;

// Writes exactly what protobuf's MessageToJsonString prints with add_whitespace,
// always_print_primitive_fields and preserve_proto_field_names (a newline at the end too).
// Its peak memory is protobuf's for one chunk, not for the message. INTERNAL if the printer
// fails, DATA_LOSS if the stream does (the stream may then hold a part).
absl::Status write_message_json(const google::protobuf::Message& message, std::ostream& out,
                                int chunk = kJsonChunk);

}  // namespace luxbound::api

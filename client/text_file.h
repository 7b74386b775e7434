// Writing a whole text file (result JSON, scene JSON) with an errno-based status.
#pragma once

#include <string>

#include "absl/status/status.h"
#include "google/protobuf/message.h"

namespace luxbound::client {

// Replaces `path` with `text`; the error names the path and the system's reason.
absl::Status write_text_file(const std::string& path, const std::string& text);

// Replaces `path` with `message` as the JSON of api::write_message_json, written piece by
// piece (a 10^6-polygon scene or a 1000 x 1000 grid's result without its whole text in
// memory); errors as above.
absl::Status write_json_file(const std::string& path, const google::protobuf::Message& message);

}  // namespace luxbound::client

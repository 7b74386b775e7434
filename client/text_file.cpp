#include "client/text_file.h"

#include <cerrno>
#include <fstream>

#include "absl/strings/str_cat.h"
#include "server/api/json_stream.h"

namespace luxbound::client {
namespace {

absl::Status cannot_write(const std::string& path) {
  return absl::ErrnoToStatus(errno, absl::StrCat(path, ": cannot write"));
}

}  // namespace

absl::Status write_text_file(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (file) file << text;
  if (file) file.close();
  if (!file) return cannot_write(path);
  return absl::OkStatus();
}

absl::Status write_json_file(const std::string& path, const google::protobuf::Message& message) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) return cannot_write(path);
  const absl::Status written = api::write_message_json(message, file);
  if (absl::IsInternal(written)) return written;  // the printer's, not the file's
  if (file) file.close();
  if (!written.ok() || !file) return cannot_write(path);
  return absl::OkStatus();
}

}  // namespace luxbound::client

#include "line_reader.h"

namespace luxbound::ff {

ReadResult read_line(std::streambuf& in, std::string& line, std::size_t max_bytes) {
  using traits = std::streambuf::traits_type;
  line.clear();
  bool any = false, too_long = false;
  for (int c = in.sbumpc(); c != traits::eof(); c = in.sbumpc()) {
    any = true;
    if (c == '\n') break;
    if (too_long) continue;
    // One byte of slack for the "\r" of a "\r\n" terminator.
    if (line.size() > max_bytes) {
      too_long = true;
      line.clear();
      line.shrink_to_fit();
      continue;
    }
    line.push_back(traits::to_char_type(c));
  }
  if (!any) return ReadResult::kEnd;
  if (!too_long && !line.empty() && line.back() == '\r') line.pop_back();
  if (too_long || line.size() > max_bytes) {
    line.clear();
    return ReadResult::kTooLong;
  }
  return ReadResult::kLine;
}

bool is_blank(const std::string& line) {
  return line.find_first_not_of(" \t\r\n") == std::string::npos;
}

}  // namespace luxbound::ff

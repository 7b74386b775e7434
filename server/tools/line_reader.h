// Reading stdin line by line with a bound on the memory one line may take.
#pragma once

#include <cstddef>
#include <streambuf>
#include <string>

namespace luxbound::ff {

// Longest accepted input line, in bytes, not counting its "\n" or "\r\n".
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;  // 1 MiB

enum class ReadResult {
  kLine,     // `line` holds the next line, without its line terminator
  kTooLong,  // the next line exceeded the limit; it has been consumed and `line` is empty
  kEnd,      // no more input
};

// Reads the next line ("\n"-terminated, or the unterminated tail of the input), keeping at
// most `max_bytes` of it in memory; a trailing "\r" is dropped.
ReadResult read_line(std::streambuf& in, std::string& line, std::size_t max_bytes = kMaxLineBytes);

// True for a line of JSON whitespace only (space, tab, CR, LF), which luxbound-ff skips.
bool is_blank(const std::string& line);

}  // namespace luxbound::ff

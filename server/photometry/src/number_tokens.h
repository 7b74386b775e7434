// Numbers of a photometric file with the line each came from, so that every error can name
// its line: whitespace-separated (IES also takes commas), one decimal separator.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace luxbound::photometry {

struct Token {
  std::string text;
  int line = 0;
};

// `s` without leading and trailing blanks.
std::string_view strip(std::string_view s);

// Lines of `text` (LF, CRLF or CR ends), without their ends.
std::vector<std::string_view> split_lines(std::string_view text);

// Splits lines [first, end) of `lines` (0-based; reported 1-based) into tokens. With
// `comma_separates`, commas separate numbers (IES); otherwise a comma is a decimal point
// (EULUMDAT).
std::vector<Token> tokenize(const std::vector<std::string_view>& lines, size_t first,
                            bool comma_separates);

// "line N: <message>" as INVALID_ARGUMENT.
absl::Status line_error(int line, const std::string& message);

// A finite number (a comma read as the decimal point when `comma_decimal`).
absl::StatusOr<double> parse_number(std::string_view text, int line, const std::string& field,
                                    bool comma_decimal = false);
// An integer (an integral number, e.g. "2" or "2.0").
absl::StatusOr<int> parse_integer(std::string_view text, int line, const std::string& field,
                                  int lo, int hi, bool comma_decimal = false);

class TokenReader {
 public:
  TokenReader(std::vector<Token> tokens, int last_line, bool comma_decimal = false)
      : tokens_(std::move(tokens)), last_line_(last_line), comma_decimal_(comma_decimal) {}
  bool done() const { return next_ >= tokens_.size(); }
  // The line of the next token, or of the last token when there is none.
  int line() const;
  // The line of the token read last.
  int last_line() const { return next_ > 0 ? tokens_[next_ - 1].line : line(); }
  absl::StatusOr<double> number(const std::string& field);
  absl::StatusOr<int> integer(const std::string& field, int lo, int hi);
  // `count` strictly ascending angles in [lo, hi]: "expected N <what>, found K" when the list
  // stops short (the next list starts on a new line) or the file ends.
  absl::StatusOr<std::vector<double>> ascending(int count, const std::string& what, double lo,
                                                double hi);
  // `count` values >= 0 (candela); "expected N <what>, found K" when the file ends.
  absl::StatusOr<std::vector<double>> nonnegative(int count, const std::string& what);

 private:
  std::vector<Token> tokens_;
  size_t next_ = 0;
  int last_line_ = 0;
  bool comma_decimal_ = false;
};

}  // namespace luxbound::photometry

#include "src/number_tokens.h"

#include <charconv>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace luxbound::photometry {

std::string_view strip(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n' && text[i] != '\r') continue;
    lines.push_back(text.substr(start, i - start));
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    start = i + 1;
  }
  if (start < text.size()) lines.push_back(text.substr(start));
  return lines;
}

std::vector<Token> tokenize(const std::vector<std::string_view>& lines, size_t first,
                            bool comma_separates) {
  std::vector<Token> out;
  for (size_t l = first; l < lines.size(); ++l) {
    std::string current;
    auto flush = [&] {
      if (!current.empty()) out.push_back({std::move(current), static_cast<int>(l + 1)});
      current.clear();
    };
    for (char c : lines[l]) {
      if (c == ' ' || c == '\t' || c == '\f' || c == '\v' || (comma_separates && c == ',')) {
        flush();
      } else {
        current.push_back(c);
      }
    }
    flush();
  }
  return out;
}

absl::Status line_error(int line, const std::string& message) {
  return absl::InvalidArgumentError(absl::StrCat("line ", line, ": ", message));
}

absl::StatusOr<double> parse_number(std::string_view text, int line, const std::string& field,
                                    bool comma_decimal) {
  std::string s(text);
  if (comma_decimal) {
    for (char& c : s)
      if (c == ',') c = '.';
  }
  const char* begin = s.data();
  if (!s.empty() && s[0] == '+') ++begin;
  double v = 0;
  const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
    const std::string shown = s.size() > 40 ? s.substr(0, 40) + "..." : s;
    return line_error(line, absl::StrCat(field, ": \"", shown, "\" is not a finite number"));
  }
  return v;
}

absl::StatusOr<int> parse_integer(std::string_view text, int line, const std::string& field, int lo,
                                  int hi, bool comma_decimal) {
  const auto v = parse_number(text, line, field, comma_decimal);
  if (!v.ok()) return v.status();
  if (*v != std::floor(*v)) return line_error(line, absl::StrCat(field, ": ", *v, " is not an integer"));
  if (*v < lo || *v > hi) {
    return line_error(line, absl::StrCat(field, ": ", *v, " is not in [", lo, ", ", hi, "]"));
  }
  return static_cast<int>(*v);
}

int TokenReader::line() const {
  if (next_ < tokens_.size()) return tokens_[next_].line;
  return tokens_.empty() ? last_line_ : tokens_.back().line;
}

absl::StatusOr<double> TokenReader::number(const std::string& field) {
  if (done()) return line_error(line(), absl::StrCat(field, ": missing (the file ends)"));
  const Token& t = tokens_[next_++];
  return parse_number(t.text, t.line, field, comma_decimal_);
}

absl::StatusOr<int> TokenReader::integer(const std::string& field, int lo, int hi) {
  if (done()) return line_error(line(), absl::StrCat(field, ": missing (the file ends)"));
  const Token& t = tokens_[next_++];
  return parse_integer(t.text, t.line, field, lo, hi, comma_decimal_);
}

absl::StatusOr<std::vector<double>> TokenReader::ascending(int count, const std::string& what,
                                                           double lo, double hi) {
  std::vector<double> out;
  for (int k = 0; k < count; ++k) {
    if (done()) {
      return line_error(line(), absl::StrCat("expected ", count, " ", what, ", found ", k));
    }
    const Token& t = tokens_[next_];
    const auto v = parse_number(t.text, t.line, absl::StrCat(what, " ", k + 1), comma_decimal_);
    if (!v.ok()) return v.status();
    if (k > 0 && !(*v > out.back())) {
      // A list that stops short: the next list begins on its own line.
      if (t.line != tokens_[next_ - 1].line) {
        return line_error(tokens_[next_ - 1].line,
                          absl::StrCat("expected ", count, " ", what, ", found ", k));
      }
      return line_error(t.line, absl::StrCat(what, " ", k + 1, ": ", *v,
                                             " is not above the previous (", out.back(), ")"));
    }
    if (*v < lo || *v > hi) {
      return line_error(t.line,
                        absl::StrCat(what, " ", k + 1, ": ", *v, " is outside [", lo, ", ", hi, "]"));
    }
    out.push_back(*v);
    ++next_;
  }
  return out;
}

absl::StatusOr<std::vector<double>> TokenReader::nonnegative(int count, const std::string& what) {
  std::vector<double> out;
  out.reserve(count);
  for (int k = 0; k < count; ++k) {
    if (done()) {
      return line_error(line(), absl::StrCat("expected ", count, " ", what, ", found ", k));
    }
    const Token& t = tokens_[next_++];
    const auto v = parse_number(t.text, t.line, absl::StrCat(what, " ", k + 1), comma_decimal_);
    if (!v.ok()) return v.status();
    if (*v < 0) return line_error(t.line, absl::StrCat(what, " ", k + 1, ": ", *v, " is negative"));
    out.push_back(*v);
  }
  return out;
}

}  // namespace luxbound::photometry

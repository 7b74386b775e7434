#include "client/obj_text_check.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <span>
#include <system_error>
#include <vector>

#include "absl/strings/str_cat.h"
#include "server/api/text_escape.h"

namespace luxbound::client {
namespace {

// Short faces named one by one; the rest are counted.
constexpr int kMaxListedShortFaces = 20;
// Characters of a line quoted in a message.
constexpr size_t kMaxQuotedLine = 60;

// Splits text into lines at "\n", "\r\n" or "\r", as the OBJ reader does, calling
// visit(line, number) with 1-based numbers; stops at the first error.
template <class Visit>
absl::Status for_each_line(std::string_view text, Visit visit) {
  int64_t number = 0;
  for (size_t start = 0; start <= text.size();) {
    size_t end = text.find_first_of("\r\n", start);
    if (end == std::string_view::npos) end = text.size();
    if (absl::Status s = visit(text.substr(start, end - start), ++number); !s.ok()) return s;
    if (end == text.size()) break;
    start = end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
  }
  return absl::OkStatus();
}

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// For absl::StrCat, whose absl::string_view is not std::string_view in this build.
absl::string_view sv(std::string_view s) { return {s.data(), s.size()}; }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

// The blank-separated tokens of `line` up to a '#' comment.
std::vector<std::string_view> tokens_of(std::string_view line) {
  line = line.substr(0, line.find('#'));
  std::vector<std::string_view> tokens;
  for (size_t i = 0; i < line.size();) {
    while (i < line.size() && is_blank(line[i])) ++i;
    size_t j = i;
    while (j < line.size() && !is_blank(line[j])) ++j;
    if (j > i) tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

std::string quoted(std::string_view text) {
  const bool cut = text.size() > kMaxQuotedLine;
  return absl::StrCat("\"", api::escape_control_characters(text.substr(0, kMaxQuotedLine)),
                      cut ? "...\"" : "\"");
}

// A finite double in std::from_chars syntax (an optional leading '+'), all of `token`.
// Values too small for a double (which strtod rounds to 0 or a subnormal) are accepted.
std::optional<double> finite_number(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (end != token.data() + token.size()) return std::nullopt;
  if (error == std::errc::result_out_of_range) {
    value = std::strtod(std::string(token).c_str(), nullptr);  // +-HUGE_VAL when too large
  } else if (error != std::errc()) {
    return std::nullopt;
  }
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

// "{path}: line {number}: {line quoted}: {why}".
absl::Status line_error(std::string_view path, int64_t number, std::string_view line,
                        std::string_view why) {
  return absl::InvalidArgumentError(
      absl::StrCat(sv(path), ": line ", number, ": ", quoted(trimmed(line)), ": ", sv(why)));
}

// Tokens 1.. of a `v`, `Kd` or `Ke` line, each a finite number.
absl::Status check_numbers(std::span<const std::string_view> tokens, std::string_view path,
                           int64_t number, std::string_view line) {
  for (size_t k = 1; k < tokens.size(); ++k) {
    if (!finite_number(tokens[k])) {
      return line_error(
          path, number, line,
          absl::StrCat("number ", k, " (", quoted(tokens[k]), ") is not a finite number"));
    }
  }
  return absl::OkStatus();
}

// The vertex part of an `f` token ("7", "7/1", "7//2", "-1/-1"), checked against the
// `preceding` vertices (for negative references) and the file's `total`.
absl::Status check_vertex_reference(std::string_view token, int64_t preceding, int64_t total,
                                    std::string_view path, int64_t number, std::string_view line) {
  const std::string_view text = token.substr(0, token.find('/'));
  int64_t index = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (error == std::errc::result_out_of_range) {
    return line_error(path, number, line,
                      absl::StrCat("vertex reference ", quoted(text),
                                   " is out of range: the file has ", total, " vertices"));
  }
  if (error != std::errc() || end != text.data() + text.size()) {
    return line_error(path, number, line,
                      absl::StrCat("vertex reference ", quoted(text), " is not an integer"));
  }
  if (index == 0) {
    return line_error(path, number, line, "vertex reference 0: OBJ vertices are numbered from 1");
  }
  if (index > total) {
    return line_error(
        path, number, line,
        absl::StrCat("refers to vertex ", index, ", but the file has ", total, " vertices"));
  }
  if (index < 0 && -index > preceding) {
    return line_error(path, number, line,
                      absl::StrCat("refers to vertex ", index, ", but only ", preceding,
                                   " vertices precede the face"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<ObjTextCheck> check_obj_text(std::string_view text, std::string_view path) {
  int64_t total = 0;
  (void)for_each_line(text, [&](std::string_view line, int64_t) {
    const std::vector<std::string_view> tokens = tokens_of(line);
    if (!tokens.empty() && tokens[0] == "v") ++total;
    return absl::OkStatus();
  });
  ObjTextCheck check;
  int64_t preceding = 0;
  const absl::Status status = for_each_line(text, [&](std::string_view line, int64_t number) {
    const std::vector<std::string_view> tokens = tokens_of(line);
    if (tokens.empty()) return absl::OkStatus();
    if (tokens[0] == "v") {
      ++preceding;
      if (tokens.size() < 4) {
        return line_error(
            path, number, line,
            absl::StrCat("a vertex needs 3 coordinates (x y z), this one has ", tokens.size() - 1));
      }
      return check_numbers(tokens, path, number, line);
    }
    if (tokens[0] != "f") return absl::OkStatus();
    for (size_t k = 1; k < tokens.size(); ++k) {
      if (absl::Status s = check_vertex_reference(tokens[k], preceding, total, path, number, line);
          !s.ok()) {
        return s;
      }
    }
    if (tokens.size() < 4 && ++check.short_faces <= kMaxListedShortFaces) {
      check.warnings.push_back(absl::StrCat(
          "line ", number, ": skipped face ", quoted(trimmed(line)), ": ", tokens.size() - 1,
          tokens.size() == 2 ? " vertex" : " vertices", ", a face needs at least 3"));
    }
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  if (check.short_faces > kMaxListedShortFaces) {
    check.warnings.push_back(absl::StrCat("skipped ", check.short_faces - kMaxListedShortFaces,
                                          " more faces of fewer than 3 vertices"));
  }
  return check;
}

absl::Status check_mtl_text(std::string_view text, std::string_view path) {
  return for_each_line(text, [&](std::string_view line, int64_t number) {
    const std::vector<std::string_view> tokens = tokens_of(line);
    if (tokens.empty() || (tokens[0] != "Kd" && tokens[0] != "Ke")) return absl::OkStatus();
    if (tokens.size() != 4) {
      return line_error(path, number, line,
                        absl::StrCat(sv(tokens[0]), " needs 3 numbers (r g b), this one has ",
                                     tokens.size() - 1));
    }
    return check_numbers(tokens, path, number, line);
  });
}

absl::Status check_mtl_name(std::string_view name) {
  const std::filesystem::path path(name);
  const std::filesystem::path normal = path.lexically_normal();
  const bool outside =
      path.is_absolute() || path.has_root_name() || (!normal.empty() && *normal.begin() == "..");
  if (!outside) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat("mtllib ", quoted(name),
                   " is outside the OBJ file's folder: MTL files must be in that folder or "
                   "below it"));
}

}  // namespace luxbound::client

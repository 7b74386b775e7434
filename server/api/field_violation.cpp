#include "server/api/field_violation.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "absl/strings/str_cat.h"

namespace luxbound::api {

std::string json_number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

std::string to_string(const FieldViolation& violation) {
  if (violation.field.empty()) return violation.description;
  return absl::StrCat(violation.field, ": ", violation.description);
}

namespace {
constexpr std::string_view kOmittedPrefix = "and ";
constexpr std::string_view kOmittedSuffix = " more problems not listed";
}  // namespace

FieldViolation omitted_violations(int64_t count) {
  return {"", absl::StrCat(absl::string_view(kOmittedPrefix.data(), kOmittedPrefix.size()), count,
                           absl::string_view(kOmittedSuffix.data(), kOmittedSuffix.size()))};
}

int64_t omitted_count(const FieldViolation& violation) {
  std::string_view text = violation.description;
  if (!text.starts_with(kOmittedPrefix) || !text.ends_with(kOmittedSuffix)) return 0;
  text.remove_prefix(kOmittedPrefix.size());
  text.remove_suffix(kOmittedSuffix.size());
  int64_t count = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), count);
  return error == std::errc() && end == text.data() + text.size() && count > 0 ? count : 0;
}

std::vector<FieldViolation> capped_violations(std::span<const FieldViolation> violations,
                                              size_t max_listed, size_t max_bytes) {
  std::vector<FieldViolation> listed;
  size_t bytes = 0;
  int64_t omitted = 0;
  for (const FieldViolation& v : violations) {
    const int64_t counted = omitted_count(v);
    if (counted > 0) {
      omitted += counted;
      continue;
    }
    bytes += v.field.size() + v.description.size();
    if (listed.empty() || (listed.size() < max_listed && bytes <= max_bytes)) {
      listed.push_back(v);
    } else {
      ++omitted;
    }
  }
  if (omitted > 0) listed.push_back(omitted_violations(omitted));
  return listed;
}

absl::Status invalid_argument_error(std::span<const FieldViolation> violations) {
  std::string message;
  for (const FieldViolation& v : violations) {
    if (!message.empty()) message += '\n';
    message += to_string(v);
  }
  return absl::InvalidArgumentError(message);
}

}  // namespace luxbound::api

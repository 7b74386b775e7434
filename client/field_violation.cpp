#include "client/field_violation.h"

#include "absl/strings/str_cat.h"

namespace luxbound::client {

std::string to_string(const FieldViolation& violation) {
  if (violation.field.empty()) return violation.description;
  return absl::StrCat(violation.field, ": ", violation.description);
}

absl::Status invalid_argument_error(std::span<const FieldViolation> violations) {
  std::string message;
  for (const FieldViolation& v : violations) {
    if (!message.empty()) message += '\n';
    message += to_string(v);
  }
  return absl::InvalidArgumentError(message);
}

}  // namespace luxbound::client

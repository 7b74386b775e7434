#include "client/criterion_names.h"

namespace luxbound::client {

std::optional<v1::Criterion> criterion_from_name(std::string_view name) {
  for (const CriterionName& entry : kCriterionNames) {
    if (entry.name == name) return entry.criterion;
  }
  return std::nullopt;
}

std::string criterion_name(Criterion criterion) {
  switch (criterion) {
    case Criterion::kHanrahan:
      return "hanrahan";
    case Criterion::kLischinskiSampled:
      return "lischinski";
    case Criterion::kSimple:
      return "simple";
    case Criterion::kExhaustive:
      return "exhaustive";
    case Criterion::kExhaustiveLinear:
      return "linear";
    case Criterion::kCertified:
      return "certified";
  }
  return "unknown";
}

}  // namespace luxbound::client

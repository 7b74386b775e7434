// The names of the solver's refinement criteria on the command line (`--criterion NAME`).
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "luxbound/scene.h"
#include "luxbound/v1/scene.pb.h"

namespace luxbound::client {

struct CriterionName {
  std::string_view name;
  luxbound::v1::Criterion criterion;
};

// Every criterion with its name, in the order of the proto enum.
inline constexpr std::array<CriterionName, 6> kCriterionNames = {{
    {"hanrahan", luxbound::v1::CRITERION_HANRAHAN},
    {"lischinski", luxbound::v1::CRITERION_LISCHINSKI_SAMPLED},
    {"simple", luxbound::v1::CRITERION_SIMPLE},
    {"exhaustive", luxbound::v1::CRITERION_EXHAUSTIVE},
    {"linear", luxbound::v1::CRITERION_EXHAUSTIVE_LINEAR},
    {"certified", luxbound::v1::CRITERION_CERTIFIED},
}};

// The criterion called `name`, if any (names are lower case and matched exactly).
std::optional<luxbound::v1::Criterion> criterion_from_name(std::string_view name);

// The command-line name of an engine criterion, e.g. "exhaustive".
std::string criterion_name(luxbound::Criterion criterion);

}  // namespace luxbound::client

// The benchmark tables' word for why a solve stopped (luxbound::SolveStats::stop_reason).
#pragma once

#include <optional>
#include <string>

#include "luxbound/solve.h"

namespace luxbound::bench {

inline std::string stop_name(std::optional<StopReason> reason) {
  switch (reason.value_or(StopReason::kNoFurtherRefinement)) {
    case StopReason::kTargetsMet:
      return "target met";
    case StopReason::kMaxSeconds:
      return "time";
    case StopReason::kMaxElements:
      return "elements";
    case StopReason::kMaxLinks:
      return "links";
    case StopReason::kMaxMemory:
      return "memory";
    case StopReason::kNoFurtherRefinement:
      return "no split left";
  }
  return "";
}

}  // namespace luxbound::bench

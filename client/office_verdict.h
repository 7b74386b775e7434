// The EN 12464-1 office check of a work-plane grid, decided on guaranteed ranges.
#pragma once

#include <string>

#include "luxbound/solve.h"

namespace luxbound::client {

// EN 12464-1, offices (writing, typing, reading, data processing): maintained average
// illuminance of the task area >= 500 lx and uniformity U0 >= 0.6.
inline constexpr double kOfficeMinAverageLux = 500;
inline constexpr double kOfficeMinUniformity = 0.6;

enum class Verdict {
  kPass,       // both lower bounds meet the requirements: every value in the ranges passes
  kFail,       // an upper bound misses a requirement: every value in the ranges fails
  kUndecided,  // the ranges straddle a requirement
};

struct OfficeVerdict {
  Verdict verdict = Verdict::kUndecided;
  // Both requirements with their ranges and outcomes, e.g.
  // "E_avg 512.3–538.1 lx (needs >= 500 lx): met, U0 0.5812–0.6407 (needs >= 0.6): open".
  std::string reason;
};

// The verdict for `grid`'s E_avg and U0 ranges (which must be guaranteed for the verdict to
// be; the caller says so).
OfficeVerdict office_verdict(const luxbound::GridResult& grid);

// "PASS", "FAIL" or "UNDECIDED".
std::string verdict_name(Verdict verdict);

}  // namespace luxbound::client

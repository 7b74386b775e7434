#include "client/office_verdict.h"

#include "absl/strings/str_cat.h"
#include "client/range_format.h"

namespace luxbound::client {
namespace {

enum class Check { kMet, kMissed, kOpen };

Check check(const Range& range, double minimum) {
  if (range.lower >= minimum) return Check::kMet;
  if (range.upper < minimum) return Check::kMissed;
  return Check::kOpen;
}

// e.g. "E_avg 512.3–538.1 lx >= 500 lx: met".
std::string describe(const char* name, const Range& range, const char* unit, double minimum,
                     Check result) {
  const char* outcome =
      result == Check::kMet ? "met" : (result == Check::kMissed ? "missed" : "open");
  return absl::StrCat(name, " ", format_range(range, 4), unit, " (needs >= ", minimum, unit,
                      "): ", outcome);
}

}  // namespace

OfficeVerdict office_verdict(const GridResult& grid) {
  const Check average = check(grid.e_avg_lux, kOfficeMinAverageLux);
  const Check uniformity = check(grid.uniformity, kOfficeMinUniformity);
  OfficeVerdict out;
  if (average == Check::kMissed || uniformity == Check::kMissed) {
    out.verdict = Verdict::kFail;
  } else if (average == Check::kMet && uniformity == Check::kMet) {
    out.verdict = Verdict::kPass;
  }
  out.reason =
      absl::StrCat(describe("E_avg", grid.e_avg_lux, " lx", kOfficeMinAverageLux, average), ", ",
                   describe("U0", grid.uniformity, "", kOfficeMinUniformity, uniformity));
  return out;
}

std::string verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass:
      return "PASS";
    case Verdict::kFail:
      return "FAIL";
    case Verdict::kUndecided:
      return "UNDECIDED";
  }
  return "UNDECIDED";
}

}  // namespace luxbound::client

#include "client/lighting_report_text.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "client/range_format.h"
#include "client/text_table.h"
#include "server/api/text_escape.h"

namespace luxbound::client {
namespace {

using v1::LightingCheck;
using v1::LightingVerdict;

void print_luminaires(const v1::SolveResult& result, std::ostream& out) {
  out << "\nluminaires (as placed: flux override, multiplier and TILT factor applied, "
         "maintenance factor not):\n";
  TextTable table({"luminaire", "model", "flux lm", "max cd", "beam C0-C180", "beam C90-C270"});
  for (const v1::LuminaireSummary& l : result.luminaires()) {
    table.add({l.id(), l.model() == v1::Luminaire::MODEL_AREA ? "AREA" : "POINT",
               absl::StrFormat("%.0f", l.flux_lm()), absl::StrFormat("%.0f", l.max_intensity_cd()),
               absl::StrFormat("%.1f deg", l.beam_angle_c0_deg()),
               absl::StrFormat("%.1f deg", l.beam_angle_c90_deg())});
  }
  table.print(out);
  out << "maintained values: the luminaires' light is scaled by the maintenance factor "
      << absl::StrFormat("%.3g", result.maintenance_factor()) << "\n";
}

std::string outcome_name(LightingVerdict::Outcome outcome) {
  switch (outcome) {
    case LightingVerdict::OUTCOME_PASS:
      return "PASS";
    case LightingVerdict::OUTCOME_FAIL:
      return "FAIL";
    default:
      return "UNDECIDED";
  }
}

std::string outcome_name(LightingCheck::Outcome outcome) {
  switch (outcome) {
    case LightingCheck::OUTCOME_MET:
      return "met";
    case LightingCheck::OUTCOME_MISSED:
      return "missed";
    default:
      return "open";
  }
}

// e.g. "task E_avg 512–538 lx (workplane), needs >= 500 lx: met".
std::string describe(const LightingCheck& check) {
  const bool lux = check.name().ends_with("E_avg");
  const Range value{check.value().lower(), check.value().upper(), check.value().estimate()};
  const char* unit = lux ? " lx" : "";
  std::string areas = absl::StrJoin(check.area_ids(), ", ");
  return absl::StrCat(check.name(), " ", format_range(value), unit, " (",
                      api::escape_control_characters(areas), "), needs >= ", check.required(), unit,
                      ": ", outcome_name(check.outcome()));
}

void print_verdict(const LightingVerdict& verdict, std::ostream& out) {
  const bool decided = verdict.outcome() != LightingVerdict::OUTCOME_UNDECIDED;
  const std::string certainty = !verdict.guaranteed()
                                    ? " (estimated: baseline criterion, not guaranteed)"
                                    : (decided ? " guaranteed" : "");
  out << "\n"
      << verdict.standard() << " on maintained values: " << outcome_name(verdict.outcome())
      << certainty << "\n";
  for (const LightingCheck& check : verdict.checks()) out << "  " << describe(check) << "\n";
}

}  // namespace

void print_lighting_report(const v1::SolveResult& result, std::ostream& out) {
  if (result.luminaires_size() > 0) print_luminaires(result, out);
  if (result.has_verdict()) print_verdict(result.verdict(), out);
}

}  // namespace luxbound::client

#include "server/api/area_model_check.h"

#include "absl/strings/str_cat.h"
#include "luxbound/photometry/photometry.h"

namespace luxbound::api {

namespace {
// Larger openings are not luminaires (and would be refused as surfaces are beyond this).
constexpr double kLargestOpening = 1000;  // m
}  // namespace

std::optional<std::string> area_model_problem(const v1::Luminaire& l) {
  const bool ies = l.photometry_case() == v1::Luminaire::kIes;
  if (!ies && l.photometry_case() != v1::Luminaire::kLdt) return std::nullopt;  // said elsewhere
  const auto file = ies ? photometry::parse_ies(l.ies()) : photometry::parse_ldt(l.ldt());
  if (!file.ok()) return std::nullopt;  // the file's own error is reported
  const photometry::LuminousOpening& o = file->opening;
  const char* fields = ies ? "the file's luminous opening (width, length, height)"
                           : "the file's luminous area (length/diameter, width)";
  switch (o.shape) {
    case photometry::OpeningShape::kRectangle:
    case photometry::OpeningShape::kDisk:
      if (o.length_m > kLargestOpening || o.width_m > kLargestOpening) {
        return absl::StrCat("MODEL_AREA: ", fields, " is ", o.shape_detail,
                            ", larger than the limit of ", kLargestOpening, " m");
      }
      return std::nullopt;
    case photometry::OpeningShape::kNone:
      return absl::StrCat("MODEL_AREA needs a luminous opening, but ", fields, " is ",
                          o.shape_detail, ": use MODEL_POINT");
    case photometry::OpeningShape::kUnsupported:
      return absl::StrCat("MODEL_AREA supports flat rectangles and disks only; ", fields, " is ",
                          o.shape_detail, ": use MODEL_POINT");
  }
  return std::nullopt;
}

}  // namespace luxbound::api

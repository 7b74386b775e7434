#include "src/luminous_opening.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace luxbound::photometry {

LuminousOpening classify_ies_opening(double width, double length, double height) {
  LuminousOpening o;
  o.width_m = std::fabs(width);
  o.length_m = std::fabs(length);
  o.height_m = std::fabs(height);
  o.circular = width < 0 || length < 0;
  const std::string given =
      absl::StrCat("width ", width, " m, length ", length, " m, height ", height, " m");
  if (width == 0 && length == 0 && height == 0) {
    o.shape_detail = "a point (width, length and height 0)";
  } else if (height != 0) {
    // LM-63-2002/2019: spheres (-d 0 -d), cylinders (-d 0 h, 0 l -d), luminous sides (w l h).
    o.shape = OpeningShape::kUnsupported;
    o.shape_detail = absl::StrCat(given, ": not flat (height is not 0)");
  } else if (width > 0 && length > 0) {
    o.shape = OpeningShape::kRectangle;
    o.shape_detail = absl::StrCat("a rectangle, ", given);
  } else if (width < 0 && (length == 0 || length == width)) {
    o.shape = OpeningShape::kDisk;
    o.length_m = o.width_m = -width;
    o.shape_detail = absl::StrCat("a disk of diameter ", -width, " m");
  } else if (width < 0 || length < 0) {
    o.shape = OpeningShape::kUnsupported;
    o.shape_detail = absl::StrCat(given, ": an ellipse or another round shape than a disk");
  } else {
    o.shape_detail = absl::StrCat(given, ": zero area");
  }
  return o;
}

LuminousOpening classify_ldt_opening(double length, double width, double height) {
  LuminousOpening o;
  o.width_m = width > 0 ? width : length;
  o.length_m = length;
  o.height_m = height;
  o.circular = width == 0;
  if (length == 0) {
    o.shape_detail = "a point (luminous area length/diameter 0)";
  } else if (width == 0) {
    o.shape = OpeningShape::kDisk;
    o.shape_detail = absl::StrCat("a disk of diameter ", length, " m");
  } else {
    o.shape = OpeningShape::kRectangle;
    o.shape_detail = absl::StrCat("a rectangle, length ", length, " m, width ", width, " m");
  }
  return o;
}

}  // namespace luxbound::photometry

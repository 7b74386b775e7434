// A photometric file as read: IES LM-63 (1986, 1991, 1995, 2002, 2019) or EULUMDAT, its
// intensity table expanded by symmetry into an IntensityDistribution of absolute candela
// (multipliers and ballast factor applied), the luminous opening and the TILT table.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "luxbound/photometry/intensity_distribution.h"

namespace luxbound::photometry {

// The largest file either parser reads, and the largest table it expands.
inline constexpr size_t kMaxFileBytes = 4 << 20;
inline constexpr int kMaxAngles = 3601;
inline constexpr int kMaxValues = 1 << 20;

// The luminous opening's shape as far as the AREA model is concerned: flat rectangles and
// disks are emitters; a point (no opening) and everything else are not.
enum class OpeningShape {
  kNone,         // no opening (all dimensions 0) or one of zero area (a line)
  kRectangle,    // length x width
  kDisk,         // diameter length_m (= width_m)
  kUnsupported,  // LM-63's spheres, cylinders, ellipses, luminous sides (height != 0)
};

// The luminous opening, metres, centred at the photometric centre. Length runs along the
// C0-C180 direction, width along C90-C270 (LM-63: "width: along the 90-270 degree plane,
// length: along the 0-180 degree plane"; EULUMDAT: length/diameter and width b1 of the
// luminous area, b1 = 0 for a circle). IES dimensions are kept as magnitudes and classified
// by their signs into `shape` (LM-63-2002/2019: -d 0 0 or -d -d 0 is a disk of diameter d).
// EULUMDAT's luminous-area heights (the sides) are averaged into height_m and do not change
// the shape: its opening is the flat bottom face.
struct LuminousOpening {
  double width_m = 0, length_m = 0, height_m = 0;
  bool circular = false;
  OpeningShape shape = OpeningShape::kNone;
  std::string shape_detail;  // what the file's dimensions describe, for error messages
};

struct Photometry {
  std::string format;  // e.g. "IES LM-63-2002", "EULUMDAT"
  std::string name;    // [LUMINAIRE] / [LUMCAT] / line 9 of an LDT, when given
  std::shared_ptr<const IntensityDistribution> distribution;
  double rated_lamp_flux_lm = 0;  // lamps x lumens per lamp; 0 for absolute photometry
  LuminousOpening opening;
  // TILT=INCLUDE: the lamp output factor by tilt angle (degrees); empty for TILT=NONE.
  int tilt_geometry = 0;
  std::vector<double> tilt_angles, tilt_factors;
};

// Errors are INVALID_ARGUMENT, "line N: <field>: <reason>".
absl::StatusOr<Photometry> parse_ies(std::string_view text);
absl::StatusOr<Photometry> parse_ldt(std::string_view text);

// The TILT factor for a luminaire tilted by `tilt_deg` from its measured orientation:
// linear in the table, held at the end values beyond it; 1 without a table.
double tilt_factor(const Photometry& p, double tilt_deg);

// What users check that a file was read as meant.
struct PhotometricSummary {
  double flux_lm = 0;           // integral of the distribution over the sphere
  double max_intensity_cd = 0;  // over the table
  // Full angle within which I stays >= half the plane's maximum, starting from the
  // photometric axis: C0-C180 and C90-C270 planes (type C), V = 0 and H = 0 (type B).
  double beam_angle_deg = 0, beam_angle_90_deg = 0;
};
PhotometricSummary summarize(const IntensityDistribution& d);

}  // namespace luxbound::photometry

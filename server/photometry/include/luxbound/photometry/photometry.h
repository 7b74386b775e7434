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

// The luminous opening, metres. IES: width (C90 direction), length (C0 direction), height;
// LM-63's negative values for round shapes are kept as given (times the unit). EULUMDAT:
// length/diameter and width of the luminous area (width 0 for a circle), mean height.
struct LuminousOpening {
  double width_m = 0, length_m = 0, height_m = 0;
  bool circular = false;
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

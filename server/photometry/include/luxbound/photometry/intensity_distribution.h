// A luminaire's luminous intensity distribution as the ranges are guaranteed against: the
// file's table expanded by its symmetry and bilinearly interpolated in (azimuth, polar
// angle), 0 outside the measured polar range (and, for type B, outside the measured
// horizontal range).
//
// Angles are in degrees. Type C: azimuth = C in [0, 360) (periodic), polar = gamma in
// [0, 180] from the nadir. Type B: azimuth = H (rotation about the lateral axis, from the
// photometric axis), polar = V in [-90, 90] (latitude from the H planes' common axis'
// equator); not periodic.
#pragma once

#include <vector>

namespace luxbound::photometry {

enum class PhotometricType { kC, kB };

// The extremes of the distribution over a set of directions.
struct IntensityRange {
  double min = 0, max = 0;  // cd
};

class IntensityDistribution {
 public:
  // `azimuths` and `polars` strictly ascending; `candela[a][p]`, absolute and >= 0. For type C
  // the azimuths must run from 0 to 360 (the last plane repeats the first); a single azimuth
  // means rotational symmetry.
  IntensityDistribution(PhotometricType type, std::vector<double> azimuths,
                        std::vector<double> polars, std::vector<std::vector<double>> candela);

  PhotometricType type() const { return type_; }
  const std::vector<double>& azimuths() const { return azimuths_; }
  const std::vector<double>& polars() const { return polars_; }
  const std::vector<std::vector<double>>& candela() const { return candela_; }

  // I at (azimuth, polar): bilinear inside the table; type C azimuths are taken modulo 360.
  double at(double azimuth, double polar) const;

  // The exact min and max of at() over the rectangle [az_lo, az_hi] x [pol_lo, pol_hi] (any
  // azimuth span; type C wraps, a span of 360 or more is every azimuth). Over a rectangle a
  // bilinear function takes its extremes at the corners, at table nodes inside it and where
  // its edges cross grid lines, so those are the only values evaluated.
  IntensityRange range(double az_lo, double az_hi, double pol_lo, double pol_hi) const;

  double max_intensity() const { return max_; }
  // The integral of at() over the sphere, lm (exact per cell for the bilinear model).
  double flux() const;
  // The largest |dI/d(angle)| over the table's cells, cd per degree (for rounding margins).
  double max_slope() const { return max_slope_; }

 private:
  // min/max over a rectangle inside one azimuth period (type C: [0, 360]; type B: any).
  void range_within(double az_lo, double az_hi, double pol_lo, double pol_hi,
                    IntensityRange& r, bool& any) const;
  double table_at(double azimuth, double polar) const;  // inside the table's extent

  PhotometricType type_;
  std::vector<double> azimuths_, polars_;
  std::vector<std::vector<double>> candela_;
  double max_ = 0, max_slope_ = 0;
};

}  // namespace luxbound::photometry

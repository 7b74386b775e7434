// The measured planes of a file expanded by its symmetry into the full table the
// IntensityDistribution interpolates (exact: mirrored planes are copies, and a plane
// inserted at C = 0 or 360 is the bilinear model's own value there).
#pragma once

#include <vector>

#include "absl/status/statusor.h"

namespace luxbound::photometry {

struct PlaneTable {
  std::vector<double> azimuths;
  std::vector<std::vector<double>> planes;  // planes[a][polar]
};

// Type C horizontal angles (ascending): a single 0 (rotational symmetry), 0-90 (quadrants),
// 0-180 (bilateral about C0-C180), 90-270 (bilateral about C90-C270), or from 0 up to a last
// angle in (180, 360] (none). Errors name `line`.
absl::StatusOr<PlaneTable> expand_type_c(PlaneTable measured, int line);

// Type B horizontal angles: from 0 (symmetric about H = 0, mirrored) or from a negative angle,
// within [-180, 180]. The vertical angles from 0 mirror too (about V = 0); `polars` is
// updated with them.
absl::StatusOr<PlaneTable> expand_type_b(PlaneTable measured, std::vector<double>& polars,
                                         int line);

}  // namespace luxbound::photometry

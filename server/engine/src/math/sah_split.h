// The binned surface-area-heuristic split shared by the occluder hierarchy and the cluster
// tree: the plane between bins of item centres that minimises count x half-area summed over
// the two sides.
#pragma once

#include <algorithm>
#include <span>

#include "src/math/box.h"

namespace luxbound {

inline constexpr int kSahBins = 16;

struct SahSplit {
  int axis = -1;        // -1: no plane separates the centres
  int bin = 0;          // items in bins <= bin go left
  double cost = 1e300;  // left count x left half-area + right count x right half-area
};

// The bin of a centre coordinate `c` on an axis whose centres span [lo, lo + extent].
inline int sah_bin(double c, double lo, double extent) {
  return std::min(kSahBins - 1, static_cast<int>(kSahBins * (c - lo) / extent));
}

// The best split of items with bounding boxes `boxes` and centres `centres` (same length),
// whose centres lie in `centre_box`. Ties keep the first axis and bin: deterministic.
SahSplit best_sah_split(std::span<const Box> boxes, std::span<const Vec3> centres,
                        const Box& centre_box);

}  // namespace luxbound

#include "src/math/sah_split.h"

#include <array>

namespace luxbound {

SahSplit best_sah_split(std::span<const Box> boxes, std::span<const Vec3> centres,
                        const Box& centre_box) {
  SahSplit best;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = centre_box.lo[axis], extent = centre_box.hi[axis] - lo;
    if (!(extent > 0)) continue;
    std::array<Box, kSahBins> bin_box;
    std::array<int, kSahBins> bin_count{};
    for (size_t i = 0; i < boxes.size(); ++i) {
      const int k = sah_bin(centres[i][axis], lo, extent);
      bin_box[k].add(boxes[i]);
      ++bin_count[k];
    }
    std::array<double, kSahBins> right_area{};
    std::array<int, kSahBins> right_count{};
    Box acc;
    int count = 0;
    for (int k = kSahBins - 1; k > 0; --k) {
      if (bin_count[k]) acc.add(bin_box[k]);
      count += bin_count[k];
      right_area[k] = count ? acc.half_area() : 0;
      right_count[k] = count;
    }
    acc = Box{};
    count = 0;
    for (int k = 0; k + 1 < kSahBins; ++k) {
      if (bin_count[k]) acc.add(bin_box[k]);
      count += bin_count[k];
      if (count == 0 || right_count[k + 1] == 0) continue;
      const double cost = count * acc.half_area() + right_count[k + 1] * right_area[k + 1];
      if (cost < best.cost) best = {axis, k, cost};
    }
  }
  return best;
}

}  // namespace luxbound

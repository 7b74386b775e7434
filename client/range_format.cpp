#include "client/range_format.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace luxbound::client {

int range_decimals(double lower, double upper, int significant) {
  const double magnitude = std::max(std::abs(lower), std::abs(upper));
  if (!std::isfinite(magnitude)) return 0;
  if (magnitude == 0) return significant;
  const int digits_before_point = static_cast<int>(std::floor(std::log10(magnitude))) + 1;
  return std::clamp(significant - digits_before_point, 0, 15);
}

std::string format_rounded(double value, int decimals, bool round_up) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  const double scale = std::pow(10.0, decimals);
  // The nearest multiple of 10^-decimals, then one step outward if it lies on the wrong side
  // (comparing k / scale, not value * scale, which may have rounded across an integer).
  double k = std::round(value * scale);
  if (round_up && k / scale < value) k += 1;
  if (!round_up && k / scale > value) k -= 1;
  if (k == 0) k = 0;  // -0 prints as "-0.00"
  return absl::StrFormat("%.*f", decimals, k / scale);
}

std::string format_range(const Range& range, int significant) {
  const int decimals = range_decimals(range.lower, range.upper, significant);
  const std::string lo = format_rounded(range.lower, decimals, /*round_up=*/false);
  const std::string hi = format_rounded(range.upper, decimals, /*round_up=*/true);
  if (lo == hi) return lo;
  return absl::StrCat(lo, "\u2013", hi);
}

}  // namespace luxbound::client

// Ranges as people read them: "512–538", rounded outward so that the printed range still
// contains the computed one.
#pragma once

#include <string>

#include "luxbound/solve.h"

namespace luxbound::client {

// The decimals that show `significant` significant digits of the larger magnitude of
// `lower` and `upper` (0 for values of 10^significant and more; `significant` for 0).
int range_decimals(double lower, double upper, int significant = 3);

// "lo–hi" (an en dash between), lower rounded down and upper rounded up to
// range_decimals(lower, upper, significant) decimals; "lo" alone when both print the same.
// Non-finite values print as "inf", "-inf" or "nan".
std::string format_range(const luxbound::Range& range, int significant = 3);

// `value` rounded to `decimals` decimals, towards -inf (round_up false) or +inf (true).
std::string format_rounded(double value, int decimals, bool round_up);

}  // namespace luxbound::client

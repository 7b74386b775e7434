// Fuzz target: the photometric file parsers and the intensity model they build. The input's
// first byte picks the format (even: IES LM-63, odd: EULUMDAT), the rest is the file. A
// refusal must be INVALID_ARGUMENT naming a line (or the size limit); an accepted file must
// give finite intensities >= 0 everywhere, rectangle extremes that bracket every value inside
// the rectangle, and a finite flux and summary.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/fuzz_check.h"
#include "luxbound/photometry/photometry.h"

namespace {

using luxbound::photometry::IntensityDistribution;

void check_model(const IntensityDistribution& d, const uint8_t* data, size_t size) {
  // Angles from the input's bytes, so that the fuzzer steers them too.
  auto angle = [&](size_t k, double lo, double hi) {
    const uint8_t b = size > 0 ? data[(k * 7919) % size] : 0;
    return lo + (hi - lo) * b / 255.0;
  };
  for (size_t k = 0; k < 8; ++k) {
    const double a0 = angle(4 * k, -400, 400), p0 = angle(4 * k + 1, -100, 200);
    const double a1 = a0 + angle(4 * k + 2, 0, 400), p1 = p0 + angle(4 * k + 3, 0, 200);
    const auto r = d.range(a0, a1, p0, p1);
    FUZZ_CHECK(std::isfinite(r.min) && std::isfinite(r.max) && r.min >= 0 && r.min <= r.max,
               "range");
    for (double s : {0.0, 0.37, 1.0}) {
      const double v = d.at(a0 + s * (a1 - a0), p0 + s * (p1 - p0));
      FUZZ_CHECK(std::isfinite(v) && v >= 0, "intensity");
      FUZZ_CHECK(v >= r.min * (1 - 1e-12) - 1e-300 && v <= r.max * (1 + 1e-12) + 1e-300,
                 "the rectangle's extremes bracket its values");
    }
  }
  FUZZ_CHECK(std::isfinite(d.flux()) && d.flux() >= 0, "flux");
  const auto s = luxbound::photometry::summarize(d);
  FUZZ_CHECK(std::isfinite(s.beam_angle_deg) && std::isfinite(s.beam_angle_90_deg), "summary");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const auto p = data[0] % 2 == 0 ? luxbound::photometry::parse_ies(text)
                                  : luxbound::photometry::parse_ldt(text);
  if (!p.ok()) {
    FUZZ_CHECK(p.status().code() == absl::StatusCode::kInvalidArgument, "refusal code");
    const std::string m(p.status().message());
    FUZZ_CHECK(m.substr(0, 5) == "line " || m.substr(0, 13) == "the file has ", "line named");
    return 0;
  }
  FUZZ_CHECK(p->distribution != nullptr, "a distribution");
  check_model(*p->distribution, data, size);
  return 0;
}

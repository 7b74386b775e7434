#include <algorithm>
#include <cmath>

#include "luxbound/photometry/photometry.h"

namespace luxbound::photometry {
namespace {

// Along one plane through the photometric axis, f(t) for t in [-extent, extent] (t < 0 is
// the opposite half-plane): the full angle between the outermost directions where f is at
// least half its peak in that plane, bracketing the peak. f is piecewise linear; sampled
// every 0.01 degree, which is the summary's resolution.
template <typename F>
double beam_angle(double extent, const F& f) {
  constexpr double kStep = 0.01;
  const int n = static_cast<int>(std::ceil(extent / kStep));
  double peak = 0, peak_t = 0;
  for (int k = -n; k <= n; ++k) {
    const double t = k * kStep, v = f(t);
    if (v > peak) peak = v, peak_t = t;
  }
  if (!(peak > 0)) return 0;
  double lo = peak_t, hi = peak_t;
  while (lo - kStep >= -extent && f(lo - kStep) >= peak / 2) lo -= kStep;
  while (hi + kStep <= extent && f(hi + kStep) >= peak / 2) hi += kStep;
  return hi - lo;
}

}  // namespace

double tilt_factor(const Photometry& p, double tilt_deg) {
  const auto& a = p.tilt_angles;
  const auto& f = p.tilt_factors;
  if (a.empty()) return 1;
  if (tilt_deg <= a.front()) return f.front();
  if (tilt_deg >= a.back()) return f.back();
  const size_t i = static_cast<size_t>(std::upper_bound(a.begin(), a.end(), tilt_deg) - a.begin()) - 1;
  return f[i] + (tilt_deg - a[i]) / (a[i + 1] - a[i]) * (f[i + 1] - f[i]);
}

PhotometricSummary summarize(const IntensityDistribution& d) {
  PhotometricSummary s;
  s.flux_lm = d.flux();
  s.max_intensity_cd = d.max_intensity();
  if (d.type() == PhotometricType::kC) {
    for (int k = 0; k < 2; ++k) {
      const double c = 90.0 * k;
      const double e = beam_angle(180, [&](double t) { return t >= 0 ? d.at(c, t) : d.at(c + 180, -t); });
      (k == 0 ? s.beam_angle_deg : s.beam_angle_90_deg) = e;
    }
  } else {
    // Type B: along V = 0 (H either way) and along H = 0 (V either way).
    s.beam_angle_deg = beam_angle(180, [&](double h) { return d.at(h, 0); });
    s.beam_angle_90_deg = beam_angle(90, [&](double v) { return d.at(0, v); });
  }
  return s;
}

}  // namespace luxbound::photometry

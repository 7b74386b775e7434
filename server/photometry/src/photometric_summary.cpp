#include <algorithm>
#include <cmath>

#include "luxbound/photometry/photometry.h"

namespace luxbound::photometry {
namespace {

// How far from 0 along t, over the nodes `ts` (ascending, >= 0), f stays >= half: f is linear
// between consecutive nodes, so the crossing is solved exactly.
template <typename F>
double half_extent(const std::vector<double>& ts, const F& f, double half) {
  if (ts.empty() || !(f(ts.front()) >= half)) return ts.empty() ? 0 : ts.front();
  for (size_t k = 0; k + 1 < ts.size(); ++k) {
    const double a = f(ts[k]), b = f(ts[k + 1]);
    if (b < half) return ts[k] + (a - half) / (a - b) * (ts[k + 1] - ts[k]);
  }
  return ts.back();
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
    std::vector<double> gammas;
    for (double g : d.polars())
      if (g >= 0) gammas.push_back(g);
    auto plane = [&](double c) {
      double peak = 0;
      for (double g : gammas) peak = std::max(peak, d.at(c, g));
      return peak;
    };
    for (int k = 0; k < 2; ++k) {
      const double c = 90.0 * k;
      const double half = 0.5 * std::max(plane(c), plane(c + 180));
      const double e = half_extent(gammas, [&](double g) { return d.at(c, g); }, half) +
                       half_extent(gammas, [&](double g) { return d.at(c + 180, g); }, half);
      (k == 0 ? s.beam_angle_deg : s.beam_angle_90_deg) = half > 0 ? e : 0;
    }
  } else {
    // Type B: along V = 0 (H either way) and along H = 0 (V either way).
    std::vector<double> hs, vs;
    for (double h : d.azimuths())
      if (h >= 0) hs.push_back(h);
    for (double v : d.polars())
      if (v >= 0) vs.push_back(v);
    double peak_h = 0, peak_v = 0;
    for (double h : d.azimuths()) peak_h = std::max(peak_h, d.at(h, 0));
    for (double v : d.polars()) peak_v = std::max(peak_v, d.at(0, v));
    const double e_h = half_extent(hs, [&](double h) { return d.at(h, 0); }, peak_h / 2) +
                       half_extent(hs, [&](double h) { return d.at(-h, 0); }, peak_h / 2);
    const double e_v = half_extent(vs, [&](double v) { return d.at(0, v); }, peak_v / 2) +
                       half_extent(vs, [&](double v) { return d.at(0, -v); }, peak_v / 2);
    s.beam_angle_deg = peak_h > 0 ? e_h : 0;
    s.beam_angle_90_deg = peak_v > 0 ? e_v : 0;
  }
  return s;
}

}  // namespace luxbound::photometry

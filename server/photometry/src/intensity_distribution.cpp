#include "luxbound/photometry/intensity_distribution.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace luxbound::photometry {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

// The cell [i, i + 1] of `nodes` holding x (nodes.size() >= 2, x inside their extent).
size_t cell_of(const std::vector<double>& nodes, double x) {
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x);
  const size_t i = static_cast<size_t>(it - nodes.begin());
  return std::clamp<size_t>(i, 1, nodes.size() - 1) - 1;
}

// lo, hi and the nodes strictly between them.
std::vector<double> breakpoints(const std::vector<double>& nodes, double lo, double hi) {
  std::vector<double> out{lo};
  for (double n : nodes)
    if (n > lo && n < hi) out.push_back(n);
  if (hi > lo) out.push_back(hi);
  return out;
}

}  // namespace

IntensityDistribution::IntensityDistribution(PhotometricType type, std::vector<double> azimuths,
                                             std::vector<double> polars,
                                             std::vector<std::vector<double>> candela)
    : type_(type),
      azimuths_(std::move(azimuths)),
      polars_(std::move(polars)),
      candela_(std::move(candela)) {
  for (size_t a = 0; a < candela_.size(); ++a) {
    for (size_t p = 0; p < candela_[a].size(); ++p) {
      max_ = std::max(max_, candela_[a][p]);
      if (p + 1 < polars_.size()) {
        max_slope_ = std::max(max_slope_, std::fabs(candela_[a][p + 1] - candela_[a][p]) /
                                              (polars_[p + 1] - polars_[p]));
      }
      if (a + 1 < azimuths_.size()) {
        max_slope_ = std::max(max_slope_, std::fabs(candela_[a + 1][p] - candela_[a][p]) /
                                              (azimuths_[a + 1] - azimuths_[a]));
      }
    }
  }
}

double IntensityDistribution::table_at(double azimuth, double polar) const {
  const size_t p = cell_of(polars_, polar);
  const double t = std::clamp((polar - polars_[p]) / (polars_[p + 1] - polars_[p]), 0.0, 1.0);
  auto along = [&](size_t a) { return candela_[a][p] + t * (candela_[a][p + 1] - candela_[a][p]); };
  if (azimuths_.size() == 1) return along(0);
  const size_t a = cell_of(azimuths_, azimuth);
  const double s =
      std::clamp((azimuth - azimuths_[a]) / (azimuths_[a + 1] - azimuths_[a]), 0.0, 1.0);
  const double lo = along(a), hi = along(a + 1);
  return lo + s * (hi - lo);
}

double IntensityDistribution::at(double azimuth, double polar) const {
  if (!(polar >= polars_.front() && polar <= polars_.back())) return 0;
  if (type_ == PhotometricType::kC) {
    azimuth = std::fmod(azimuth, 360.0);
    if (azimuth < 0) azimuth += 360;
  } else if (!(azimuth >= azimuths_.front() && azimuth <= azimuths_.back())) {
    return 0;
  }
  return table_at(azimuth, polar);
}

void IntensityDistribution::range_within(double az_lo, double az_hi, double pol_lo,
                                         double pol_hi, IntensityRange& r, bool& any) const {
  const std::vector<double> az = azimuths_.size() == 1 ? std::vector<double>{azimuths_.front()}
                                                       : breakpoints(azimuths_, az_lo, az_hi);
  const std::vector<double> pol = breakpoints(polars_, pol_lo, pol_hi);
  for (double a : az) {
    for (double p : pol) {
      const double v = table_at(a, p);
      r.min = any ? std::min(r.min, v) : v;
      r.max = any ? std::max(r.max, v) : v;
      any = true;
    }
  }
}

IntensityRange IntensityDistribution::range(double az_lo, double az_hi, double pol_lo,
                                            double pol_hi) const {
  IntensityRange r;
  bool any = false;
  // Directions outside the measured range see 0.
  auto include_zero = [&] {
    r.min = 0;
    if (!any) r.max = 0;
    any = true;
  };
  const double p_lo = std::max(pol_lo, polars_.front()), p_hi = std::min(pol_hi, polars_.back());
  const bool beyond_polar = pol_lo < polars_.front() || pol_hi > polars_.back();
  if (p_lo > p_hi) {
    include_zero();
    return r;
  }
  if (type_ == PhotometricType::kC) {
    if (azimuths_.size() == 1 || az_hi - az_lo >= 360) {
      range_within(0, 360, p_lo, p_hi, r, any);
    } else {
      const double shift = 360 * std::floor(az_lo / 360);
      const double lo = az_lo - shift, hi = az_hi - shift;
      range_within(lo, std::min(hi, 360.0), p_lo, p_hi, r, any);
      if (hi > 360) range_within(0, hi - 360, p_lo, p_hi, r, any);
    }
  } else {
    const double a_lo = std::max(az_lo, azimuths_.front());
    const double a_hi = std::min(az_hi, azimuths_.back());
    if (a_lo <= a_hi) range_within(a_lo, a_hi, p_lo, p_hi, r, any);
    if (az_lo < azimuths_.front() || az_hi > azimuths_.back()) include_zero();
  }
  if (beyond_polar) include_zero();
  return r;
}

double IntensityDistribution::flux() const {
  // Per cell: I is linear in azimuth, so its azimuth mean is the mean of the two planes; the
  // polar integral of a linear function times sin (type C) or cos (type B) is in closed form.
  auto weight_integrals = [&](double p0, double p1) -> std::pair<double, double> {
    const double a = p0 * kDegree, b = p1 * kDegree, d = b - a;
    if (type_ == PhotometricType::kC) {  // dOmega = sin(gamma) dgamma dC
      return {std::cos(a) - std::cos(b), -d * std::cos(b) + std::sin(b) - std::sin(a)};
    }
    return {std::sin(b) - std::sin(a), d * std::sin(b) + std::cos(b) - std::cos(a)};
  };
  auto plane_integral = [&](const std::vector<double>& g) {
    double sum = 0;
    for (size_t p = 0; p + 1 < polars_.size(); ++p) {
      const auto [w0, w1] = weight_integrals(polars_[p], polars_[p + 1]);
      const double d = (polars_[p + 1] - polars_[p]) * kDegree;
      sum += g[p] * w0 + (g[p + 1] - g[p]) / d * w1;
    }
    return sum;
  };
  if (azimuths_.size() == 1) return 2 * std::numbers::pi * plane_integral(candela_[0]);
  double total = 0;
  std::vector<double> mean(polars_.size());
  for (size_t a = 0; a + 1 < azimuths_.size(); ++a) {
    for (size_t p = 0; p < polars_.size(); ++p)
      mean[p] = (candela_[a][p] + candela_[a + 1][p]) / 2;
    total += (azimuths_[a + 1] - azimuths_[a]) * kDegree * plane_integral(mean);
  }
  return total;
}

}  // namespace luxbound::photometry

#include "luxbound/photometry/intensity_distribution.h"

#include <cmath>
#include <numbers>
#include <random>

#include "gtest/gtest.h"

namespace luxbound::photometry {
namespace {

// The bilinear model evaluated from scratch: find the cell by a linear scan.
double reference_bilinear(const std::vector<double>& az, const std::vector<double>& pol,
                          const std::vector<std::vector<double>>& v, double a, double p) {
  if (p < pol.front() || p > pol.back()) return 0;
  size_t j = 0;
  while (j + 2 < pol.size() && p > pol[j + 1]) ++j;
  const double t = (p - pol[j]) / (pol[j + 1] - pol[j]);
  auto plane = [&](size_t i) { return (1 - t) * v[i][j] + t * v[i][j + 1]; };
  if (az.size() == 1) return plane(0);
  if (a < az.front() || a > az.back()) return 0;
  size_t i = 0;
  while (i + 2 < az.size() && a > az[i + 1]) ++i;
  const double s = (a - az[i]) / (az[i + 1] - az[i]);
  return (1 - s) * plane(i) + s * plane(i + 1);
}

struct Table {
  std::vector<double> az, pol;
  std::vector<std::vector<double>> v;
};

Table random_type_c(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1000);
  Table t;
  for (double a = 0; a <= 360; a += 22.5) t.az.push_back(a);
  for (double g = 0; g <= 90; g += 7.5) t.pol.push_back(g);
  t.pol.push_back(97);  // uneven steps
  t.v.assign(t.az.size(), std::vector<double>(t.pol.size()));
  for (auto& plane : t.v)
    for (double& x : plane) x = u(rng);
  t.v.back() = t.v.front();  // C360 = C0
  return t;
}

TEST(IntensityDistributionTest, AtMatchesAnIndependentBilinearEvaluation) {
  std::mt19937 rng(7);
  const Table t = random_type_c(rng);
  const IntensityDistribution d(PhotometricType::kC, t.az, t.pol, t.v);
  std::uniform_real_distribution<double> c(-720, 720), g(-5, 110);
  for (int k = 0; k < 2000; ++k) {
    const double a = c(rng), p = g(rng);
    const double folded = a - 360 * std::floor(a / 360);
    EXPECT_NEAR(d.at(a, p), reference_bilinear(t.az, t.pol, t.v, folded, p), 1e-9)
        << a << " " << p;
  }
  // Nodes exactly, and 0 just beyond the last gamma.
  EXPECT_DOUBLE_EQ(d.at(45, 15), t.v[2][2]);
  EXPECT_EQ(d.at(45, 97.0001), 0);
}

TEST(IntensityDistributionTest, RangeContainsDenseSamplesAndIsTight) {
  std::mt19937 rng(11);
  const Table t = random_type_c(rng);
  const IntensityDistribution d(PhotometricType::kC, t.az, t.pol, t.v);
  std::uniform_real_distribution<double> c(-400, 400), w(0, 90), g(-10, 110), h(0, 40);
  for (int k = 0; k < 200; ++k) {
    const double a0 = c(rng), a1 = a0 + w(rng), p0 = g(rng), p1 = p0 + h(rng);
    const IntensityRange r = d.range(a0, a1, p0, p1);
    constexpr int n = 120;
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const double v = d.at(a0 + (a1 - a0) * i / n, p0 + (p1 - p0) * j / n);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        ASSERT_GE(v, r.min - 1e-9);
        ASSERT_LE(v, r.max + 1e-9);
      }
    }
    // Exact: the dense samples come within one sample step of slope of both ends.
    const double step = std::max((a1 - a0), (p1 - p0)) / n;
    EXPECT_LE(r.max - hi, d.max_slope() * step * 2 + 1e-9);
    EXPECT_LE(lo - r.min, d.max_slope() * step * 2 + 1e-9);
  }
}

TEST(IntensityDistributionTest, TypeBIsZeroOutsideTheMeasuredHorizontalRange) {
  const IntensityDistribution d(PhotometricType::kB, {-90, 0, 90}, {-90, 0, 90},
                                {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
  EXPECT_DOUBLE_EQ(d.at(45, 45), reference_bilinear({-90, 0, 90}, {-90, 0, 90},
                                                    {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}, 45, 45));
  EXPECT_EQ(d.at(100, 0), 0);
  const IntensityRange r = d.range(80, 120, -10, 10);
  EXPECT_EQ(r.min, 0);
  EXPECT_DOUBLE_EQ(r.max, d.at(90, 10));
}

TEST(IntensityDistributionTest, FluxOfAnIsotropicSourceIsFourPiI) {
  const IntensityDistribution d(PhotometricType::kC, {0}, {0, 45, 180}, {{100, 100, 100}});
  EXPECT_NEAR(d.flux(), 400 * std::numbers::pi, 1e-9);
  const IntensityDistribution b(PhotometricType::kB, {-180, 180}, {-90, 90},
                                {{100, 100}, {100, 100}});
  EXPECT_NEAR(b.flux(), 400 * std::numbers::pi, 1e-9);
}

TEST(IntensityDistributionTest, FluxMatchesAMidpointQuadratureOfTheBilinearModel) {
  std::mt19937 rng(3);
  const Table t = random_type_c(rng);
  const IntensityDistribution d(PhotometricType::kC, t.az, t.pol, t.v);
  constexpr int na = 720, np = 2000;
  double sum = 0;
  const double da = 2 * std::numbers::pi / na, dp = std::numbers::pi / np;
  for (int i = 0; i < na; ++i) {
    for (int j = 0; j < np; ++j) {
      const double a = (i + 0.5) * da, p = (j + 0.5) * dp;
      sum += reference_bilinear(t.az, t.pol, t.v, a * 180 / std::numbers::pi,
                                p * 180 / std::numbers::pi) *
             std::sin(p) * da * dp;
    }
  }
  // The quadrature's own error: the model is not smooth across cells and at 97 degrees.
  EXPECT_NEAR(d.flux(), sum, 2e-3 * sum);
}

}  // namespace
}  // namespace luxbound::photometry

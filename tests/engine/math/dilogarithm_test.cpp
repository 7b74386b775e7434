#include "src/math/dilogarithm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace luxbound {
namespace {

constexpr double kPi = std::numbers::pi;

// The defining series in long double, summed until its tail (below q^j / (j^2 (1 - q))) is
// negligible: an independent reference for q < 1.
long double series(long double q, long double alpha) {
  long double sum = 0, power = 1;
  for (int j = 1; j < 2000000; ++j) {
    power *= q;
    sum += power * std::sin(j * alpha) / (static_cast<long double>(j) * j);
    if (power / (static_cast<long double>(j) * j * (1 - q)) < 1e-22L) break;
  }
  return sum;
}

TEST(Dilogarithm, ClausenFunctionAtKnownValues) {
  // Cl2(pi/2) is Catalan's constant; Cl2(pi/3) the function's maximum; Cl2(2 pi/3) = 2/3 of it.
  EXPECT_NEAR(clausen2(kPi / 2), 0.915965594177219015054603514932, 2e-15);
  EXPECT_NEAR(clausen2(kPi / 3), 1.014941606409653625021202554275, 2e-15);
  EXPECT_NEAR(clausen2(2 * kPi / 3), 0.676627737606435750014135036183, 2e-15);
  EXPECT_NEAR(clausen2(-kPi / 2), -0.915965594177219015054603514932, 2e-15);
  EXPECT_NEAR(clausen2(kPi / 2 + 2 * kPi), 0.915965594177219015054603514932, 1e-14);
  EXPECT_EQ(clausen2(0), 0);
  EXPECT_NEAR(clausen2(kPi), 0, 1e-15);
  // Cl2'(theta) = -ln |2 sin(theta / 2)|, by central differences.
  for (double t : {0.1, 0.7, 1.9, 2.8, -2.2}) {
    const double h = 1e-5;
    const double slope = (clausen2(t + h) - clausen2(t - h)) / (2 * h);
    EXPECT_NEAR(slope, -std::log(std::fabs(2 * std::sin(t / 2))), 1e-8) << t;
  }
}

TEST(Dilogarithm, MatchesTheSeriesInsideTheDisc) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> angle(-3 * kPi, 3 * kPi), unit(0, 1);
  double worst = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    // q over (0, 0.999], crowded near the switch at 1/2 and near 1.
    const double u = unit(rng);
    const double q = trial % 3 == 0   ? 0.5 + (u - 0.5) * 1e-3
                     : trial % 3 == 1 ? 1 - std::pow(10.0, -3 * u) * (1 - 0.999) * 1000
                                      : u * 0.999;
    if (!(q > 0 && q <= 0.999)) continue;
    const double a = angle(rng);
    const long double ref = series(q, a);
    const double got = imaginary_dilogarithm(q, a);
    worst = std::max(worst, static_cast<double>(std::fabs(got - ref)));
    ASSERT_NEAR(got, static_cast<double>(ref), kDilogarithmError) << "q " << q << " alpha " << a;
  }
  RecordProperty("worst_abs_error", std::to_string(worst));
}

TEST(Dilogarithm, ContinuousUpToTheCircle) {
  // Near q = 1 the value approaches Clausen's function (|Li2(q z) - Li2(z)| <= (1 - q) pi^2/6
  // roughly, as the derivative is -ln(1 - qz)/q): checked at q = 1 - 1e-9.
  for (double a : {0.3, 1.0, 2.0, 3.1, -1.4}) {
    EXPECT_NEAR(imaginary_dilogarithm(1 - 1e-9, a), clausen2(a), 1e-7) << a;
  }
  EXPECT_EQ(imaginary_dilogarithm(0, 1.0), 0);
}

}  // namespace
}  // namespace luxbound

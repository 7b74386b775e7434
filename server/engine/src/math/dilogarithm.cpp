#include "src/math/dilogarithm.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace luxbound {
namespace {

constexpr double kPi = std::numbers::pi;
// Terms of the Bernoulli series at most: with |w| <= 3.3 each term is at most 0.28 times the
// one before, so the 37th is below 1e-20; fewer suffice for smaller |w| (terms_for()).
constexpr int kBernoulliTerms = 36;

// c_k = B_2k / (2k (2k+1)!) = (-1)^(k+1) 2 zeta(2k) / ((2 pi)^2k 2k (2k+1)), from zeta's
// closed forms for 2k <= 10 and its (fast: 2k >= 12) series beyond.
std::array<double, kBernoulliTerms + 1> bernoulli_coefficients() {
  std::array<double, kBernoulliTerms + 1> c{};
  const double pi2 = kPi * kPi;
  const double zeta_closed[6] = {0,
                                 pi2 / 6,
                                 pi2 * pi2 / 90,
                                 pi2 * pi2 * pi2 / 945,
                                 pi2 * pi2 * pi2 * pi2 / 9450,
                                 pi2 * pi2 * pi2 * pi2 * pi2 / 93555};
  double scale = 1;  // (2 pi)^2k
  for (int k = 1; k <= kBernoulliTerms; ++k) {
    scale *= 4 * pi2;
    double zeta = 0;
    if (k <= 5) {
      zeta = zeta_closed[k];
    } else {
      for (int n = 60; n >= 1; --n) zeta += std::pow(static_cast<double>(n), -2.0 * k);
    }
    const double sign = k % 2 == 1 ? 1 : -1;
    c[k] = sign * 2 * zeta / (scale * (2.0 * k) * (2.0 * k + 1));
  }
  return c;
}

// Im Li2(e^w) for |w| < 2 pi off the cut w in [0, 2 pi), with Re w <= 0:
// Li2(e^w) = zeta(2) + w (1 - log(-w)) - w^2 / 4 - sum_k c_k w^(2k+1).
double from_logarithm(double x, double y) {
  static const auto c = bernoulli_coefficients();
  const double modulus2 = x * x + y * y;
  if (modulus2 == 0) return 0;
  // Term k is below 2 |w| (|w| / 2 pi)^2k / (2k (2k+1)): stop once that is under 1e-18.
  const double ratio = modulus2 / (4 * kPi * kPi);
  int terms = kBernoulliTerms;
  if (ratio < 0.25) terms = std::min(terms, static_cast<int>(std::ceil(-41.4 / std::log(ratio))));
  // Im[w (1 - log(-w))] with log(-w) = ln |w| + i arg(-w); Im[-w^2 / 4] = -x y / 2.
  const double log_modulus = 0.5 * std::log(modulus2), arg = std::atan2(-y, -x);
  double sum = y * (1 - log_modulus) - x * arg - 0.5 * x * y;
  // - sum_k c_k Im w^(2k+1), the powers by real arithmetic.
  const double w2x = x * x - y * y, w2y = 2 * x * y;
  double px = x * w2x - y * w2y, py = x * w2y + y * w2x;  // w^3
  for (int k = 1; k <= terms; ++k) {
    sum -= c[k] * py;
    const double nx = px * w2x - py * w2y;
    py = px * w2y + py * w2x;
    px = nx;
  }
  return sum;
}

// The defining series, for q <= 1/4: the tail after term j is below 2 q^(j+1) / (j+1)^2.
double from_series(double q, double alpha) {
  const double c = std::cos(alpha), sn = std::sin(alpha);
  double px = q * c, py = q * sn, magnitude = q;  // (q e^{i alpha})^j and q^j
  double sum = 0;
  for (int j = 1; j < 200; ++j) {
    sum += py / (static_cast<double>(j) * j);
    magnitude *= q;
    if (2 * magnitude / ((j + 1.0) * (j + 1.0)) < 1e-20) break;
    const double nx = (px * c - py * sn) * q;
    py = (px * sn + py * c) * q;
    px = nx;
  }
  return sum;
}

}  // namespace

double imaginary_dilogarithm(double q, double alpha) {
  if (!(q > 0)) return 0;
  // The angle into (-pi, pi]: the function has period 2 pi in alpha (callers pass a few pi at
  // most; std::remainder for the rest).
  double a = alpha;
  if (!(std::fabs(a) <= 4 * kPi)) a = std::remainder(a, 2 * kPi);
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  if (q <= 0.25) return from_series(q, a);
  return from_logarithm(std::log(std::min(q, 1.0)), a);
}

}  // namespace luxbound

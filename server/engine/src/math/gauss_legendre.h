// Gauss-Legendre rules on [-1, 1], computed once (Newton on the Legendre recurrence in
// long double) rather than transcribed, so no table can hold a typo.
#pragma once

#include <array>
#include <cmath>
#include <numbers>

namespace luxbound {

template <int N>
struct GaussLegendreRule {
  std::array<long double, N> nodes{};
  std::array<long double, N> weights{};

  GaussLegendreRule() {
    for (int i = 0; i < N; ++i) {
      long double x = std::cos(std::numbers::pi_v<long double> * (i + 0.75L) / (N + 0.5L));
      long double dp = 0;
      for (int iter = 0; iter < 100; ++iter) {
        long double p0 = 1, p1 = x;
        for (int k = 2; k <= N; ++k) {
          const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = N * (x * p1 - p0) / (x * x - 1);
        const long double dx = p1 / dp;
        x -= dx;
        if (std::fabs(dx) < 1e-19L) break;
      }
      nodes[i] = x;
      weights[i] = 2 / ((1 - x * x) * dp * dp);
    }
  }
};

template <int N>
const GaussLegendreRule<N>& gauss_legendre() {
  static const GaussLegendreRule<N> rule;
  return rule;
}

}  // namespace luxbound

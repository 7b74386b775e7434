#include "src/math/gauss_legendre.h"

#include <gtest/gtest.h>

#include <cmath>

namespace luxbound {
namespace {

template <int N>
void expect_exact_to_degree() {
  const auto& rule = gauss_legendre<N>();
  for (int degree = 0; degree < 2 * N; ++degree) {
    long double sum = 0;
    for (int i = 0; i < N; ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], degree);
    const long double exact = degree % 2 ? 0 : 2.0L / (degree + 1);
    EXPECT_NEAR(double(sum), double(exact), 1e-16) << "N=" << N << " degree " << degree;
  }
}

TEST(GaussLegendre, IntegratesPolynomialsUpToDegree2NMinus1Exactly) {
  expect_exact_to_degree<6>();
  expect_exact_to_degree<10>();
  expect_exact_to_degree<16>();
}

TEST(GaussLegendre, MatchesPublishedEightPointNodes) {
  const auto& rule = gauss_legendre<8>();
  EXPECT_NEAR(double(rule.nodes[0]), 0.9602898564975363, 2e-16);  // nodes descend from +1
  EXPECT_NEAR(double(rule.weights[0]), 0.1012285362903763, 2e-16);
}

}  // namespace
}  // namespace luxbound

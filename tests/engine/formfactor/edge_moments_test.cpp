#include "src/formfactor/edge_moments.h"

#include <gtest/gtest.h>

#include <cmath>

namespace luxbound {
namespace {

// Composite Simpson in long double with many panels, graded near s = 0: a brute reference.
EdgeMoments<long double> brute(long double s0, long double s1, long double h) {
  EdgeMoments<long double> m;
  const int panels = 200000;
  const long double step = (s1 - s0) / panels;
  for (int i = 0; i <= panels; ++i) {
    const long double s = s0 + i * step;
    const long double w = (i == 0 || i == panels) ? 1 : (i % 2 ? 4 : 2);
    const long double q = s * s + h * h;
    m.A2 += w / (q * q);
    m.B2 += w * s / (q * q);
    m.A3 += w / (q * q * q);
    m.B3 += w * s / (q * q * q);
    m.C3 += w * s * s / (q * q * q);
  }
  const long double f = step / 3;
  m.A2 *= f, m.B2 *= f, m.A3 *= f, m.B3 *= f, m.C3 *= f;
  return m;
}

EdgeMoments<double> moments(double s0, double s1, double h) {
  const double q0 = s0 * s0 + h * h, q1 = s1 * s1 + h * h;
  const double gamma = std::atan2(h * (s1 - s0), h * h + s0 * s1);
  return edge_moments(s0, s1, h, q0, q1, 1 / q0, 1 / q1, 1 / (h * h), gamma / h, gamma, true);
}

void expect_match(double s0, double s1, double h) {
  const auto got = moments(s0, s1, h);
  const auto ref = brute(s0, s1, h);
  auto near = [](double a, long double b) {
    return std::fabs(a - double(b)) <= 1e-9 * std::fabs(double(b));
  };
  EXPECT_TRUE(near(got.A2, ref.A2)) << s0 << " " << s1 << " " << h << " A2 " << got.A2;
  EXPECT_TRUE(near(got.B2, ref.B2) || std::fabs(got.B2 - double(ref.B2)) < 1e-9 * got.A2 * h);
  EXPECT_TRUE(near(got.A3, ref.A3)) << s0 << " " << s1 << " " << h << " A3 " << got.A3;
  EXPECT_TRUE(near(got.C3, ref.C3)) << s0 << " " << s1 << " " << h << " C3 " << got.C3;
}

TEST(EdgeMoments, ClosedFormsMatchBruteQuadrature) {
  expect_match(-0.5, 0.5, 1.0);   // foot inside, gamma ~ 0.9
  expect_match(0.2, 1.2, 0.3);    // foot outside, gamma ~ 0.9
  expect_match(-1.0, 2.0, 0.05);  // close to the edge
}

TEST(EdgeMoments, QuadratureMatchesBruteQuadratureAtSmallAngles) {
  expect_match(10.0, 10.5, 1.0);  // far edge: gamma ~ 0.005
  expect_match(-0.5, 0.5, 20.0);  // far, foot inside
  expect_match(0.01, 3.0, 1e-4);  // on the line's extension, graded partition
  expect_match(-3.0, -0.01, 1e-4);
}

TEST(EdgeMoments, BothRegimesAgreeAtTheSwitch) {
  // Configurations just below and above the switching angle give continuous results.
  for (double h : {0.05, 0.2, 1.0}) {
    for (double t0 : {-0.7, 0.4, 1.3}) {  // angle of the near end, seen from the point
      // Choose s1 so that the subtended angle straddles kQuadratureAngle.
      for (double factor : {0.999, 1.001}) {
        const double s0 = h * std::tan(t0);
        const double s1 = h * std::tan(t0 + kQuadratureAngle * factor);
        expect_match(s0, s1, h);
      }
    }
  }
}

}  // namespace
}  // namespace luxbound

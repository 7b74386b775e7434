// The imaginary part of the dilogarithm on the closed unit disc, Im Li2(q e^{i alpha}) =
// sum_{j>=1} q^j sin(j alpha) / j^2 for 0 <= q <= 1 (Clausen's function Cl2 at q = 1): the one
// non-elementary function in the first moment of the point-to-polygon kernel (MATH.md 6c;
// Chen & Arvo 2000 meet the same function for linearly varying luminaires).
#pragma once

namespace luxbound {

// Absolute error of imaginary_dilogarithm() for every argument, as its test measures it
// against long-double references (largest seen about 1e-15).
inline constexpr double kDilogarithmError = 1e-14;

// q in [0, 1], alpha any finite angle.
double imaginary_dilogarithm(double q, double alpha);

// Cl2(theta) = sum_{j>=1} sin(j theta) / j^2.
inline double clausen2(double theta) { return imaginary_dilogarithm(1, theta); }

}  // namespace luxbound

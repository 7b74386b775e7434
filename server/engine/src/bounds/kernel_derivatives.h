// Bounds on the derivatives of the point-to-point kernel over a pair of polygons, for the
// second-order scheme (MATH.md 6c, 6d). With d = z - y (y on the receiver R, z on the source
// S), r = |d|, a = n_R.d and b = n_S.(y - z), the kernel is K = a b / (pi r^4) while both are
// positive, and F(y) = integral over S of K(y, z) dz.
#pragma once

#include "luxbound/polygon.h"

namespace luxbound {

// The kernel, its derivative along the source plane (unit t with n_S.t = 0) and its second
// derivative along the receiver plane (unit u, w with n_R.u = n_R.w = 0), exactly as MATH.md
// writes them; the tests check them against finite differences.
double kernel(const Vec3& y, const Vec3& n_r, const Vec3& z, const Vec3& n_s);
double kernel_source_derivative(const Vec3& y, const Vec3& n_r, const Vec3& z, const Vec3& n_s,
                                const Vec3& t);
double kernel_receiver_second_derivative(const Vec3& y, const Vec3& n_r, const Vec3& z,
                                         const Vec3& n_s, const Vec3& u, const Vec3& w);

// Extremes of a and b over the pair (at vertex pairs: both are bilinear) and the distance
// range (the minimum exactly, the maximum at a vertex pair: the distance is convex).
struct PairExtent {
  double a_min = 0, a_max = 0, b_min = 0, b_max = 0, r_min = 0, r_max = 0;
  // The kernel formula holds and is smooth over the whole pair: each polygon lies in front of
  // the other's plane (a, b >= 0: no horizon or back side inside) and they do not meet.
  bool smooth() const { return a_min >= 0 && b_min >= 0 && r_min > 0; }
};
PairExtent pair_extent(const ConvexPolygon& receiver, const ConvexPolygon& source);
// The same for a receiver point x with unit normal n (a receiver of zero size).
PairExtent pair_extent(const Vec3& x, const Vec3& n, const ConvexPolygon& source);

// sup over the pair and unit t in the source plane of |dK/dt| <= 5 b_max / (pi r_min^4)
// (MATH.md 6c); +infinity unless smooth().
double source_gradient_bound(const PairExtent& e);

// J_S = integral over S of |z - c_S|^2 dz, c_S the centroid: the polar moment (exact).
double polar_moment(const ConvexPolygon& source);

// |g.M1(y)| <= |g| G1 J_S for every y in R, where M1(y) = integral over S of K(y, z) (z - c_S) dz
// and g is any vector in S's plane (the source's radiosity slope): since the integral of
// z - c_S vanishes, M1 = integral of (K(y, z) - K(y, c_S)) (z - c_S) dz, and the kernel moves
// by at most G1 = source_gradient_bound per metre along S (MATH.md 6c). +infinity unless the
// pair is smooth (partly occluded links need the first-order fallback of 6c instead).
double source_moment_bound(const ConvexPolygon& receiver, const ConvexPolygon& source,
                           double slope);

// sup over the pair of the operator norm of the receiver-tangential Hessian of K:
// (a_max / pi) (8 / r_min^5 + 28 b_max / r_min^6) (MATH.md 6d); +infinity unless smooth().
double receiver_hessian_bound(const PairExtent& e);

// The same along the source plane (unit t, w with n_S.t = n_S.w = 0): the kernel is
// symmetric in its two ends, so the bound is the receiver's with a and b exchanged.
double source_hessian_bound(const PairExtent& e);

// sigma^2 = sup over y in R of sum_i lambda_i(y) |y - v_i|^2 for the interpolation I at R's
// vertices: linear on a triangle (the circumradius^2, or the longest edge^2 / 4 when the
// circumcentre is outside), bilinear on a parallelogram ((|e_1|^2 + |e_2|^2) / 4).
// +infinity for other quads (their bilinear map does not reproduce linear functions).
double interpolation_sigma2(const ConvexPolygon& receiver);

// (1/2) A_S H, or where the source is large next to its distance the smaller sum of
// (1/2) A_j H(R, S_j) over the pieces of a midpoint subdivision of S (up to `depth` levels;
// triangles and quads only): F is the sum of the pieces' F_j, each with its own r_min, so
// |F - I F| <= this times sigma^2 on R. +infinity unless the undivided pair is smooth.
double curvature_coefficient(const ConvexPolygon& receiver, const ConvexPolygon& source, int depth);

// |F(y) - (I F)(y)| <= (1/2) A_S H sigma^2 for every y in R, with H = receiver_hessian_bound,
// for an unoccluded link (Taylor's theorem along each segment y - v_i, which stays in R);
// +infinity where the curvature bound does not apply.
double interpolation_error_bound(const ConvexPolygon& receiver, const ConvexPolygon& source);

}  // namespace luxbound

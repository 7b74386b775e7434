// The first moment of the point-to-polygon kernel, M(x) = integral over S of K(x, y) (y - c) dy
// (K the kernel of form_factor.h, c any point of S's plane), in closed form: what a source of
// linear radiosity b + g.(y - c) sends to x is b F(x) + g.M(x) exactly (MATH.md 6c). The
// derivation (boundary integrals over the source's plane; one edge integral needs the
// imaginary part of the dilogarithm, src/math/dilogarithm.h) is in point_moment.cpp.
#pragma once

#include "luxbound/polygon.h"
#include "luxbound/vec3.h"

namespace luxbound {

struct PointMoment {
  Vec3 moment;            // integral of K (y - c): a vector in the source's plane, m
  double F = 0;           // integral of K, from the same edge sums (the tests compare it)
  double abs_error = 0;   // bound model on |moment - exact| (m): 16x the rounding estimate
  bool singular = false;  // x lies on the closed source: nothing is returned
};

// x with unit normal n, the convex one-sided `source` (as make_convex_polygon returns it),
// clipped to the half-space in front of the receiver; zero at and behind the source's plane.
PointMoment point_moment(const Vec3& x, const Vec3& n, const ConvexPolygon& source, const Vec3& c);

}  // namespace luxbound

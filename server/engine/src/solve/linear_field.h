// A linear function over one planar element, l(y) = b + g.(y - c) (MATH.md 6a): the
// second-order scheme's estimate of irradiance or radiosity on an element, with c the
// element's area centroid (so b is l's mean over it) and g tangent to its plane.
#pragma once

#include <array>
#include <span>

#include "luxbound/polygon.h"
#include "luxbound/tangent_frame.h"
#include "luxbound/vec3.h"

namespace luxbound {

struct LinearField {
  double b = 0;
  Vec3 g;  // tangent to the element's plane
  Vec3 c;  // the element's area centroid

  double at(const Vec3& y) const { return b + dot(g, y - c); }
  // Its extremes over the polygon are at vertices (it is linear).
  double min_over(const ConvexPolygon& p) const;
  double max_over(const ConvexPolygon& p) const;
};

// The area centroid of a convex polygon (the vertex average only for triangles and
// parallelograms).
Vec3 area_centroid(const ConvexPolygon& p);

// Least-squares linear function in the polygon's plane through `values` at its vertices
// (interpolation on a triangle), centred on `centroid`.
LinearField fit_to_vertices(const ConvexPolygon& p, const Vec3& centroid,
                            std::span<const double> values);

// A parent's field from its children's (MATH.md 6a): the L2 projection of the piecewise
// linear field onto linear functions over the parent (b the area-weighted mean, g from the
// second moments), so that what is left, child - parent, integrates to zero against every
// linear function over the parent: a source's transfer then errs only by the kernel's
// curvature times that deviation (residual_scheme.cpp). The parent's error bounds are
// measured against it (largest_deviation).
LinearField fit_to_children(const ConvexPolygon& parent, const Vec3& centroid,
                            std::span<const LinearField> children,
                            std::span<const ConvexPolygon> child_shapes);

// The integral of (z - about)(z - about)^T over the polygon in `frame`'s plane
// coordinates: {xx, xy, yy}.
std::array<double, 3> second_moment(const ConvexPolygon& p, const TangentFrame& frame,
                                    const Vec3& about);

// max over the child's vertices of child(v) - parent(v): with the child's own error bound e+,
// the parent's is e+ plus this (the difference of two linear functions peaks at a vertex).
double largest_deviation(const LinearField& child, const ConvexPolygon& child_shape,
                         const LinearField& parent);
double smallest_deviation(const LinearField& child, const ConvexPolygon& child_shape,
                          const LinearField& parent);

}  // namespace luxbound

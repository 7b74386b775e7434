// Euclidean distance between two convex planar polygons in space (0 when they meet).
#pragma once

#include <span>

#include "luxbound/vec3.h"

namespace luxbound {

double distance_point_segment(const Vec3& p, const Vec3& a, const Vec3& b);
double distance_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);
// `n` is the polygon's unit normal.
double distance_point_polygon(const Vec3& p, std::span<const Vec3> poly, const Vec3& n);

// The closest pair of two disjoint convex polygons involves a vertex and a face or two edges;
// polygons that meet are detected by an edge piercing the other's face.
double distance_polygon_polygon(std::span<const Vec3> a, const Vec3& na, std::span<const Vec3> b,
                                const Vec3& nb);

}  // namespace luxbound

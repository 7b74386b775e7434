// A validated convex planar polygon: the only shape the form-factor kernel and the bounds accept.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "luxbound/vec3.h"

namespace luxbound {

// Limits and tolerances of polygon validation, all relative to the polygon's diameter.
inline constexpr int kMaxPolygonVertices = 32;
inline constexpr double kMaxCoordinate = 1e9;        // metres from the origin
inline constexpr double kPlanarityTolerance = 1e-9;  // out-of-plane distance / diameter
inline constexpr double kMinEdgeLength = 1e-12;      // edge length / diameter
inline constexpr double kMinArea = 1e-20;            // area / diameter^2

struct ConvexPolygon {
  std::vector<Vec3> vertices;  // counter-clockwise seen from the front
  Vec3 normal;                 // unit right-hand normal: (v1 - v0) x (v2 - v1) direction
  double area = 0;             // m^2
  double diameter = 0;         // largest vertex-to-vertex distance, m
};

// Checks that `vertices` form a convex planar polygon (>= 3 finite vertices, planar within
// kPlanarityTolerance, convex, non-zero area) and returns it with its normal and area.
// Errors are INVALID_ARGUMENT and name the offending vertex or edge, prefixed by `what`
// (e.g. "emitter: vertex 3 is reflex, the polygon is not convex").
absl::StatusOr<ConvexPolygon> make_convex_polygon(std::span<const Vec3> vertices,
                                                  std::string_view what = "polygon");

// Newell's normal (not normalised): twice the vector area of the polygon.
Vec3 newell_normal(std::span<const Vec3> vertices);

}  // namespace luxbound

// A cone of directions (axis + half-angle) that contains every normal of a set of polygons, for
// the conservative cosines of the cluster transfer bounds (bounds/cluster_transfer_bound.h).
#pragma once

#include <numbers>
#include <span>

#include "luxbound/vec3.h"

namespace luxbound {

// The angle between two non-zero vectors in [0, pi], accurate near 0 and pi (atan2, not acos).
double angle_between(const Vec3& a, const Vec3& b);

struct NormalCone {
  Vec3 axis{0, 0, 1};                    // unit
  double half_angle = std::numbers::pi;  // radians in [0, pi]; pi: any direction

  // Widened by kMargin so that rounding in angle_between cannot leave a member normal out.
  static constexpr double kMargin = 1e-9;

  bool contains(const Vec3& unit) const { return angle_between(axis, unit) <= half_angle; }

  // The cone around the (weighted) mean of `normals`, wide enough for every one of them; the
  // whole sphere when they cancel out. `weights` may be empty (all 1).
  static NormalCone around(std::span<const Vec3> normals, std::span<const double> weights = {});
};

}  // namespace luxbound

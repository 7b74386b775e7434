// Conservative upper bounds on what a receiver gathers from a cluster of source polygons
// (issue 14; Smits, Arvo & Greenberg 1994, Stamminger, Slusallek & Seidel 1998): the sum over
// the members j of the point form factor F(x, n -> j), bounded at once for every receiving
// point x and normal n of the receiver, the pointwise quantity a link carries (link.h).
//
// With omega the unit direction from x to a member point y, r = |y - x|, the kernel of every
// F is cos+(n . omega) cos+(-n_j . omega) / (pi r^2) (one-sided members, the receiver's
// horizon), so for every receiver point and normal
//   sum_j F <= A cos_r cos_s / (pi d^2)                                           (area bound)
// with A the members' total area, d the least distance between the receiver's and the
// cluster's boxes, and cos_r, cos_s the largest receiver and member cosines over the
// directions from the receiver's box to the cluster's (a cone containing them, widened by the
// normal cones). It holds with or without occlusion and for members that overlap in
// projection. With occlusion, and members that block light themselves (every source does:
// sources are normal surfaces), a direction from x meets at most one visible member, so the
// *visible* sum is at most the cosine-weighted solid angle of the cluster's box over pi
// (at most 1): the sum of F to the box faces that face x. That one does not hold without
// occlusion (stacked members count twice). No bound is claimed for boxes that touch or
// overlap: the caller must open the cluster.
#pragma once

#include "luxbound/polygon.h"
#include "src/hierarchy/cluster_tree.h"
#include "src/hierarchy/normal_cone.h"
#include "src/math/box.h"

namespace luxbound {

// A set of receiving points: every point of `box`, each with any unit normal in `cone`.
struct ClusterReceiver {
  Box box;
  NormalCone cone;
  static ClusterReceiver point(const Vec3& x, const Vec3& unit_normal);
  static ClusterReceiver polygon(const ConvexPolygon& p);
  static ClusterReceiver cluster(const ClusterNode& c) { return {c.box, c.cone}; }
};

struct SourceCluster {
  Box box;          // contains every member
  NormalCone cone;  // contains every member's normal
  double area = 0;  // the members' total area
  static SourceCluster of(const ClusterNode& c) { return {c.box, c.cone, c.area}; }
};

struct ClusterTransferBound {
  // False when the boxes touch or overlap: then both bounds are +infinity (refine instead).
  bool separated = false;
  // >= sum_j F at every receiving point, unoccluded (so also occluded).
  double unoccluded = 1e300;
  // >= the same sum with occlusion by the members and any other occluders: min(unoccluded,
  // 1), or for a point receiver, min(unoccluded, the box's projected solid angle / pi).
  double visible = 1e300;
};

// For elements and clusters (and points, without the solid-angle bound).
ClusterTransferBound cluster_transfer_bound(const ClusterReceiver& receiver,
                                            const SourceCluster& source);

// For a calculation point at `x` with unit normal `n`: both bounds.
ClusterTransferBound point_cluster_transfer_bound(const Vec3& x, const Vec3& n,
                                                  const SourceCluster& source);

// The cosine-weighted solid angle of `box` seen from `x` (normal `n`) over pi, rounded up; x
// must be outside the box.
double box_projected_solid_angle(const Vec3& x, const Vec3& n, const Box& box);

}  // namespace luxbound

#include "src/bounds/cluster_transfer_bound.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "luxbound/form_factor.h"

namespace luxbound {
namespace {

// Outward rounding of the products and sums below (a few ulps each), with a wide margin.
constexpr double kRoundUp = 1 + 1e-9;
// Added to every angle's slack: angle_between is accurate to a few ulps of pi.
constexpr double kAngleMargin = 1e-9;

struct DirectionCone {
  Vec3 axis;  // unit
  double half_angle;
};

// The largest cosine between a direction within `spread` of `dir` and a unit vector in `cone`,
// clamped at 0 (one-sided kernels): cos(max(0, angle - both half-angles)).
double max_cosine(const NormalCone& cone, const Vec3& dir, double spread) {
  const double gap = angle_between(cone.axis, dir) - cone.half_angle - spread - kAngleMargin;
  if (gap <= 0) return 1;
  if (gap >= std::numbers::pi / 2) return 0;
  return std::cos(gap);
}

// Cones containing every direction y - x, x in `from`, y in `to`: the difference box
// D = [to.lo - from.hi, to.hi - from.lo] (which misses the origin) seen from the origin, once
// through its bounding sphere and once per axis along which it lies on one side.
std::vector<DirectionCone> direction_cones(const Box& from, const Box& to) {
  const Vec3 lo = to.lo - from.hi, hi = to.hi - from.lo;
  std::vector<DirectionCone> cones;
  const Vec3 centre = (lo + hi) * 0.5;
  const double radius = norm(hi - lo) * 0.5, dist = norm(centre);
  if (dist > radius) cones.push_back({centre / dist, std::asin(std::min(1.0, radius / dist))});
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double mi = std::max(std::fabs(lo[i]), std::fabs(hi[i]));
    const double mj = std::max(std::fabs(lo[j]), std::fabs(hi[j]));
    const double side = std::hypot(mi, mj);
    Vec3 axis;
    double near = 0;
    if (lo[k] > 0) {
      near = lo[k];
      axis = Vec3{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
    } else if (hi[k] < 0) {
      near = -hi[k];
      axis = Vec3{k == 0 ? -1.0 : 0.0, k == 1 ? -1.0 : 0.0, k == 2 ? -1.0 : 0.0};
    } else {
      continue;
    }
    cones.push_back({axis, std::atan2(side, near)});
  }
  return cones;
}

// The least distance between the boxes (0 when they touch or overlap).
double box_distance(const Box& a, const Box& b) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double gap = std::max({0.0, b.lo[k] - a.hi[k], a.lo[k] - b.hi[k]});
    sum += gap * gap;
  }
  return std::sqrt(sum);
}

}  // namespace

ClusterReceiver ClusterReceiver::point(const Vec3& x, const Vec3& unit_normal) {
  ClusterReceiver r;
  r.box.add(x);
  r.cone = {unit_normal, 0};
  return r;
}

ClusterReceiver ClusterReceiver::polygon(const ConvexPolygon& p) {
  ClusterReceiver r;
  for (const Vec3& v : p.vertices) r.box.add(v);
  r.cone = {p.normal, 0};
  return r;
}

ClusterTransferBound cluster_transfer_bound(const ClusterReceiver& receiver,
                                            const SourceCluster& source) {
  ClusterTransferBound out;
  const double d = box_distance(receiver.box, source.box);
  if (!(d > 0)) return out;
  out.separated = true;
  // The product of the cosines for the best cone; a cone that leaves either cosine at 0
  // proves that every member faces away or lies behind every receiving point's horizon.
  double cosines = 1;
  for (const DirectionCone& c : direction_cones(receiver.box, source.box)) {
    const double cos_r = max_cosine(receiver.cone, c.axis, c.half_angle);
    const double cos_s = max_cosine(source.cone, -c.axis, c.half_angle);
    cosines = std::min(cosines, cos_r * cos_s);
  }
  out.unoccluded = source.area * cosines / (std::numbers::pi * d * d) * kRoundUp;
  out.visible = std::min(out.unoccluded, 1.0);
  return out;
}

double box_projected_solid_angle(const Vec3& x, const Vec3& n, const Box& box) {
  // The faces facing x (x beyond their plane) cover the box's directions without overlap.
  double sum = 0, error = 0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      const double plane = side ? box.hi[k] : box.lo[k];
      if (side ? !(x[k] > plane) : !(x[k] < plane)) continue;
      if (!(box.hi[i] > box.lo[i]) || !(box.hi[j] > box.lo[j])) continue;  // no area
      auto corner = [&](double a, double b) {
        double c[3];
        c[k] = plane;
        c[i] = a;
        c[j] = b;
        return Vec3{c[0], c[1], c[2]};
      };
      std::vector<Vec3> face{corner(box.lo[i], box.lo[j]), corner(box.hi[i], box.lo[j]),
                             corner(box.hi[i], box.hi[j]), corner(box.lo[i], box.hi[j])};
      Vec3 outward;
      double sign = side ? 1 : -1;
      outward = Vec3{k == 0 ? sign : 0.0, k == 1 ? sign : 0.0, k == 2 ? sign : 0.0};
      // (e_i, e_j, e_k) is right-handed, so this winding faces +e_k; reverse it for -e_k.
      if (!side) std::reverse(face.begin(), face.end());
      const PointFormFactor f = point_form_factor<double>(x, n, face, outward, Derivatives::kNone);
      sum += f.F;
      error += f.abs_error;
    }
  }
  return (sum + error) * kRoundUp;
}

ClusterTransferBound point_cluster_transfer_bound(const Vec3& x, const Vec3& n,
                                                  const SourceCluster& source) {
  ClusterTransferBound out = cluster_transfer_bound(ClusterReceiver::point(x, n), source);
  if (!out.separated) return out;
  out.visible = std::min(out.unoccluded, box_projected_solid_angle(x, n, source.box));
  return out;
}

}  // namespace luxbound

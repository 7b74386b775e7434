// A bounding volume hierarchy over the occluding polygons, so that a link's candidate occluders
// come from a traversal instead of a test of every occluder (issue 14): a box the link's shaft
// is proven separated from is skipped whole, and only the polygons of the boxes that stay open
// go on to the exact polygon test (shaft.h). Built once per solve, single-threaded and from the
// input order alone, so the candidates, and with them the results, do not depend on threads.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "luxbound/polygon.h"
#include "src/math/box.h"

namespace luxbound {

// The separating axes of the shaft conv(a ∪ b) that can separate it from an axis-aligned box
// (the coordinate axes, the hull's side planes, and edge-axis cross products), with the
// shaft's extent along each: computed once per link, then each box costs a few multiplies.
class ShaftAxes {
 public:
  ShaftAxes(std::span<const Vec3> a, std::span<const Vec3> b);
  // True only when some axis proves that the box at most touches the shaft: then no polygon
  // inside the box can block more than a set of measure zero of the segments from a to b.
  bool separates(const Box& box) const;

 private:
  struct Axis {
    Vec3 d;
    double lo, hi;
  };
  std::vector<Axis> axes_;
  double scale_ = 0;
};

class OccluderBvh {
 public:
  // `occluders`: (id, polygon) pairs; the polygons must outlive the hierarchy.
  explicit OccluderBvh(const std::vector<std::pair<int, const ConvexPolygon*>>& occluders);

  // The ids of the occluders in every leaf box that `shaft` does not separate, ascending, into
  // `out` (cleared first). Adds the number of box tests to `box_tests`. Stops and returns false
  // (with `out` cleared) once more than `limit` are found.
  bool gather(const ShaftAxes& shaft, std::vector<int>& out, int64_t& box_tests,
              size_t limit = SIZE_MAX) const;

  // Every occluder's id, ascending (no culling).
  std::vector<int> ids() const;
  size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    Box box;
    int first = 0;  // leaf: first item; interior: first child (the second follows it)
    int count = 0;  // items in a leaf, 0 for an interior node
  };
  void build(int node, int begin, int end, std::vector<Vec3>& centres);

  std::vector<Node> nodes_;
  std::vector<int> ids_;
  std::vector<Box> boxes_;  // per item, in the same order as ids_
};

}  // namespace luxbound

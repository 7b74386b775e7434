// The cluster hierarchy over the root polygons of a scene (issue 14): a binary tree whose
// nodes know their bounding box, a cone containing every member's normal, their members'
// total area and radiosity bounds, so that one link can stand for the transfer from many
// polygons (bounds/cluster_transfer_bound.h). Built once per scene by a binned surface-area
// heuristic on one thread, from the input order alone: the same scene gives the same tree.
#pragma once

#include <span>
#include <vector>

#include "luxbound/polygon.h"
#include "src/hierarchy/normal_cone.h"
#include "src/math/box.h"

namespace luxbound {

struct ClusterNode {
  Box box;          // contains every vertex of every member
  NormalCone cone;  // contains every member's normal
  double area = 0;  // the members' total area, m^2
  // Members are members()[begin, end) of the tree; children are first_child, first_child + 1.
  int begin = 0, end = 0;
  int first_child = -1;
  // Bounds of the radiosity (lm/m^2) at every point of every member, once set.
  double b_min = 0, b_max = 0;
  bool leaf() const { return first_child < 0; }
  int size() const { return end - begin; }
};

class ClusterTree {
 public:
  static constexpr int kMaxLeafMembers = 4;

  // Members are the indices into `polygons`, which need not outlive the tree. Empty input
  // gives an empty tree (no nodes).
  explicit ClusterTree(std::span<const ConvexPolygon* const> polygons);

  const std::vector<ClusterNode>& nodes() const { return nodes_; }
  const ClusterNode& root() const { return nodes_.front(); }
  bool empty() const { return nodes_.empty(); }
  // The members of `node`, as indices into the polygons the tree was built from.
  std::span<const int> members(const ClusterNode& node) const {
    return std::span<const int>(members_).subspan(node.begin, node.size());
  }

  // Sets every node's b_min / b_max from its members' bounds (indexed like the polygons):
  // the least lower and the greatest upper bound below it.
  void set_radiosity(std::span<const double> b_min, std::span<const double> b_max);

 private:
  struct Item {
    Box box;
    Vec3 centre;
    Vec3 normal;
    double area = 0;
  };
  void build(int node, int begin, int end);

  std::vector<ClusterNode> nodes_;
  std::vector<int> members_;
  std::vector<Item> items_;  // per member, in the order of members_ (during the build)
};

}  // namespace luxbound

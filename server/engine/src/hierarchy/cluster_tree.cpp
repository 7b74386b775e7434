#include "src/hierarchy/cluster_tree.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>

#include "src/math/sah_split.h"

namespace luxbound {
ClusterTree::ClusterTree(std::span<const ConvexPolygon* const> polygons) {
  if (polygons.empty()) return;
  members_.resize(polygons.size());
  std::iota(members_.begin(), members_.end(), 0);
  items_.reserve(polygons.size());
  for (const ConvexPolygon* p : polygons) {
    Item it;
    for (const Vec3& v : p->vertices) it.box.add(v);
    it.centre = (it.box.lo + it.box.hi) * 0.5;
    it.normal = p->normal;
    it.area = p->area;
    items_.push_back(it);
  }
  nodes_.reserve(2 * polygons.size());
  nodes_.push_back({});
  // An explicit stack: a lopsided heuristic split must not be able to overflow the call stack.
  std::vector<std::tuple<int, int, int>> todo{{0, 0, static_cast<int>(polygons.size())}};
  while (!todo.empty()) {
    const auto [node, begin, end] = todo.back();
    todo.pop_back();
    build(node, begin, end);
    const ClusterNode& made = nodes_[node];
    if (made.leaf()) continue;
    const int mid = nodes_[made.first_child].end;
    todo.push_back({made.first_child + 1, mid, end});
    todo.push_back({made.first_child, begin, mid});
  }
  items_.clear();
  items_.shrink_to_fit();
}

// Fills `node` for the members [begin, end) and, unless they fit in a leaf, partitions them
// and appends two (still empty) children whose ranges are set here.
void ClusterTree::build(int node, int begin, int end) {
  ClusterNode& out = nodes_[node];
  out.begin = begin;
  out.end = end;
  Box centre_box;
  std::vector<Vec3> normals;
  std::vector<double> areas;
  for (int i = begin; i < end; ++i) {
    out.box.add(items_[i].box);
    centre_box.add(items_[i].centre);
    out.area += items_[i].area;
    normals.push_back(items_[i].normal);
    areas.push_back(items_[i].area);
  }
  out.cone = NormalCone::around(normals, areas);
  const int n = end - begin;
  if (n <= kMaxLeafMembers) return;

  std::vector<Box> boxes;
  std::vector<Vec3> centres;
  for (int i = begin; i < end; ++i) {
    boxes.push_back(items_[i].box);
    centres.push_back(items_[i].centre);
  }
  const SahSplit split = best_sah_split(boxes, centres, centre_box);
  int mid = begin + n / 2;  // the median in input order when no plane separates the centres
  if (split.axis >= 0) {
    const double lo = centre_box.lo[split.axis];
    const double extent = centre_box.hi[split.axis] - lo;
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), begin);
    auto left = [&](int i) {
      return sah_bin(items_[i].centre[split.axis], lo, extent) <= split.bin;
    };
    std::stable_partition(order.begin(), order.end(), left);
    mid = begin + static_cast<int>(std::count_if(order.begin(), order.end(), left));
    std::vector<int> members(n);
    std::vector<Item> items(n);
    for (int k = 0; k < n; ++k) {
      members[k] = members_[order[k]];
      items[k] = items_[order[k]];
    }
    std::copy(members.begin(), members.end(), members_.begin() + begin);
    std::copy(items.begin(), items.end(), items_.begin() + begin);
  }
  const int first_child = static_cast<int>(nodes_.size());
  nodes_[node].first_child = first_child;  // `out` may dangle after the pushes below
  nodes_.push_back({});
  nodes_.push_back({});
  nodes_[first_child].begin = begin;
  nodes_[first_child].end = mid;
  nodes_[first_child + 1].begin = mid;
  nodes_[first_child + 1].end = end;
}

void ClusterTree::set_radiosity(std::span<const double> b_min, std::span<const double> b_max) {
  // Children come after their parent, so a backward pass sees every child first.
  for (int i = static_cast<int>(nodes_.size()) - 1; i >= 0; --i) {
    ClusterNode& node = nodes_[i];
    if (node.leaf()) {
      node.b_min = 1e300;
      node.b_max = -1e300;
      for (int m : members(node)) {
        node.b_min = std::min(node.b_min, b_min[m]);
        node.b_max = std::max(node.b_max, b_max[m]);
      }
    } else {
      const ClusterNode &a = nodes_[node.first_child], &b = nodes_[node.first_child + 1];
      node.b_min = std::min(a.b_min, b.b_min);
      node.b_max = std::max(a.b_max, b.b_max);
    }
  }
}

}  // namespace luxbound

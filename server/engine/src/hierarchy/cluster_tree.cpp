#include "src/hierarchy/cluster_tree.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>

namespace luxbound {
namespace {

// Binned surface-area heuristic, as in the occluder hierarchy: a few bins suffice.
constexpr int kBins = 16;

}  // namespace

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

  double best_cost = 1e300;
  int best_axis = -1, best_bin = 0;
  auto bin_of = [&](int i, int axis) {
    const double lo = centre_box.lo[axis], extent = centre_box.hi[axis] - lo;
    return std::min(kBins - 1, static_cast<int>(kBins * (items_[i].centre[axis] - lo) / extent));
  };
  for (int axis = 0; axis < 3; ++axis) {
    if (!(centre_box.hi[axis] - centre_box.lo[axis] > 0)) continue;
    std::array<Box, kBins> bin_box;
    std::array<int, kBins> bin_count{};
    for (int i = begin; i < end; ++i) {
      const int k = bin_of(i, axis);
      bin_box[k].add(items_[i].box);
      ++bin_count[k];
    }
    std::array<double, kBins> right_area{};
    std::array<int, kBins> right_count{};
    Box acc;
    int count = 0;
    for (int k = kBins - 1; k > 0; --k) {
      if (bin_count[k]) acc.add(bin_box[k]);
      count += bin_count[k];
      right_area[k] = count ? acc.half_area() : 0;
      right_count[k] = count;
    }
    acc = Box{};
    count = 0;
    for (int k = 0; k + 1 < kBins; ++k) {
      if (bin_count[k]) acc.add(bin_box[k]);
      count += bin_count[k];
      if (count == 0 || right_count[k + 1] == 0) continue;
      const double cost = count * acc.half_area() + right_count[k + 1] * right_area[k + 1];
      if (cost < best_cost) {  // strict: ties keep the first axis and bin, deterministically
        best_cost = cost;
        best_axis = axis;
        best_bin = k;
      }
    }
  }
  int mid = begin + n / 2;  // the median in input order when no plane separates the centres
  if (best_axis >= 0) {
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), begin);
    auto left = [&](int i) { return bin_of(i, best_axis) <= best_bin; };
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

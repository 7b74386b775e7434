#include "src/solve/cluster_walk.h"

#include <queue>

namespace luxbound {

ClusterWalk walk_clusters(const ClusterTree& tree, std::span<const int> start_nodes, double share,
                          const std::function<double(const ClusterNode&)>& bound) {
  ClusterWalk out;
  constexpr double kMustOpen = 1e300;
  // (bound, node): the largest first; ties by node index, so the walk is deterministic.
  std::priority_queue<std::pair<double, int>> open;
  double total = 0;
  auto push = [&](int node) {
    const double b = bound(tree.nodes()[node]);
    if (b == 0) return;  // every member faces away or lies behind the receiver's horizon
    const double key = b < 0 || !(b < kMustOpen) ? kMustOpen : b;
    if (key < kMustOpen) total += key;
    open.push({key, node});
  };
  for (int node : start_nodes) push(node);
  while (!open.empty() && (open.top().first >= kMustOpen || total > share)) {
    const auto [b, index] = open.top();
    open.pop();
    if (b < kMustOpen) total -= b;
    const ClusterNode& node = tree.nodes()[index];
    if (node.leaf()) {
      for (int m : tree.members(node)) out.members.push_back(m);
      continue;
    }
    push(node.first_child);
    push(node.first_child + 1);
  }
  for (; !open.empty(); open.pop()) out.clusters.push_back({open.top().second, open.top().first});
  return out;
}

}  // namespace luxbound

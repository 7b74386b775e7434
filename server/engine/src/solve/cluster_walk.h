// The budgeted walk of a source cluster tree for one receiver (issue 14): opens the cluster of
// largest transfer bound, or any the receiver's box touches, until the bounds of the clusters
// left add up to at most `share`. Those become cluster links ([0, bound] of form factor); the
// members of the opened leaves become polygon links; clusters proven to send nothing (bound 0)
// are dropped. Every member of the start nodes ends in exactly one of the three.
#pragma once

#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "src/hierarchy/cluster_tree.h"

namespace luxbound {

struct ClusterWalk {
  std::vector<int> members;                      // tree member indices, to link one by one
  std::vector<std::pair<int, double>> clusters;  // (node index, transfer bound) to link whole
};

// `bound(node)`: an upper bound on the receiver's (visible) transfer from the node's members,
// or a negative value when none can be claimed (the boxes touch: the node must be opened).
ClusterWalk walk_clusters(const ClusterTree& tree, std::span<const int> start_nodes, double share,
                          const std::function<double(const ClusterNode&)>& bound);

}  // namespace luxbound

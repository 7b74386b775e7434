// A link of the hierarchy (MATH.md 4): what a receiver element (or calculation point) gathers
// from one source element, with its form-factor range and the occluders that may block it.
#pragma once

#include <memory>
#include <vector>

#include "luxbound/form_factor_bounds.h"

namespace luxbound {

struct Link {
  int receiver = -1;  // element index, or point index for point links
  int source = -1;    // element index
  double f_min = 0, f_max = 0, f_est = 0;
  std::vector<int> candidates;  // occluder elements that may block it
  // Too many occluders may block it to resolve now (SolveOptions::max_link_candidates): its
  // range is [0, the unoccluded upper bound], `candidates` is empty, and the links that
  // refinement makes below it gather their own.
  bool visibility_deferred = false;
  // The unoccluded bounds with their linear part (method kLinear, where F is concave), kept to
  // bound F on each element below the receiver; null otherwise. Occlusion only lowers F, so
  // their upper side holds for an occluded link too; their lower side only when unoccluded.
  std::unique_ptr<const FormFactorBounds> linear;
  bool linear_lower = false;

  bool may_be_occluded() const { return visibility_deferred || !candidates.empty(); }

  static Link between(int receiver, int source) {
    Link l;
    l.receiver = receiver;
    l.source = source;
    return l;
  }
};

// A link from a receiver (element or point) to a whole cluster of source polygons
// (src/hierarchy/cluster_tree.h): its form factor, summed over the members, is in [0, f_max]
// at every point of the receiver (src/bounds/cluster_transfer_bound.h).
struct ClusterLink {
  int receiver = -1;  // element index, or point index for point links
  int node = -1;      // cluster tree node
  double f_max = 0;
};

}  // namespace luxbound

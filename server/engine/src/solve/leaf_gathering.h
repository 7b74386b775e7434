// What each leaf element gathers through links with linear bounds (MATH.md 2f): one term per
// such link into the leaf or into an ancestor, with the link's linear bound evaluated on the
// leaf itself, much narrower than the link's own range on a leaf deep below its receiver.
// Kept per leaf and rebuilt only where the links above a leaf changed. Links without linear
// bounds have one range for their whole receiver, and the bound sweeps read it there.
#pragma once

#include <span>
#include <vector>

#include "oneapi/tbb/task_arena.h"
#include "src/hierarchy/element_tree.h"
#include "src/solve/link.h"

namespace luxbound {

struct GatherTerm {
  int source = -1;
  // The part of the range that splitting the leaf would remove: the width beyond the link's
  // linear error (0 without linear bounds).
  float splittable = 0;
  double f_min = 0, f_max = 0, f_est = 0;
};

class LeafGathering {
 public:
  // The links into `element` changed (added, removed or replaced).
  void mark_changed(int element);
  // Brings every leaf's terms up to date with the tree and the links; elements added since the
  // last update count as changed. Nothing is kept when no link has linear bounds.
  void update(const ElementTree& tree, const std::vector<Link>& links,
              const std::vector<std::vector<int>>& links_into, tbb::task_arena& arena);
  // Empty for an element added since the last update.
  std::span<const GatherTerm> terms(int leaf) const {
    if (leaf >= static_cast<int>(terms_.size())) return {};
    return terms_[leaf];
  }
  int64_t term_count() const { return term_count_; }

 private:
  std::vector<std::vector<GatherTerm>> terms_;  // per element; empty except for leaves
  std::vector<char> changed_;                   // per element, since the last update
  int64_t term_count_ = 0;
};

}  // namespace luxbound

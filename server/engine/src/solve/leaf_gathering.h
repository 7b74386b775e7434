// What each leaf element gathers through links with linear bounds (MATH.md 2f): one term per
// such link into the leaf or into an ancestor, with the link's bounds evaluated on the leaf
// itself as affine functions, given by their values at the leaf's vertices. Much narrower than the
// link's own range on a leaf deep below its receiver, and summed vertex by vertex they keep what
// constant ranges lose: one link's F rising across the leaf where another's falls. Kept per leaf
// and rebuilt only where the links above a leaf changed. Links without linear bounds have one range
// for their whole receiver, and the bound sweeps read it there.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "oneapi/tbb/task_arena.h"
#include "src/hierarchy/element_tree.h"
#include "src/solve/link.h"

namespace luxbound {

struct GatherTerm {
  int source = -1;
  // F(v) in [lower[k], upper[k]] at the leaf's vertex k, each side affine over the leaf (so
  // its extremes are at vertices). Rounded outward to float; a triangle leaves slot 3 unused.
  std::array<float, 4> lower{}, upper{};
  float f_est = 0;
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
  std::vector<std::vector<int>> groups_;        // per leaf, how many terms come from each ancestor
  std::vector<char> changed_;                   // per element, since the last update
  int64_t term_count_ = 0;
};

}  // namespace luxbound

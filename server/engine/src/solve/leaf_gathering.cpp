#include "src/solve/leaf_gathering.h"

#include <algorithm>

#include "oneapi/tbb/parallel_for.h"

namespace luxbound {

void LeafGathering::mark_changed(int element) {
  if (element >= static_cast<int>(changed_.size())) changed_.resize(element + 1, 1);
  changed_[element] = 1;
}

void LeafGathering::update(const ElementTree& tree, const std::vector<Link>& links,
                           const std::vector<std::vector<int>>& links_into,
                           tbb::task_arena& arena) {
  const auto& el = tree.elements();
  const size_t n = el.size();
  terms_.resize(n);
  changed_.resize(n, 1);
  // Parents come before their children, so staleness flows down in one pass.
  std::vector<char> stale(n, 0);
  std::vector<int> rebuild;
  for (size_t e = 0; e < n; ++e) {
    stale[e] = changed_[e] || (el[e].parent >= 0 && stale[el[e].parent]);
    if (!el[e].leaf()) {
      std::vector<GatherTerm>().swap(terms_[e]);  // split since: its children gather now
    } else if (stale[e]) {
      rebuild.push_back(static_cast<int>(e));
    }
  }
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, rebuild.size(), [&](size_t k) {
      const int leaf = rebuild[k];
      const ConvexPolygon& region = el[leaf].poly;
      std::vector<GatherTerm>& out = terms_[leaf];
      out.clear();
      for (int a = leaf; a >= 0; a = el[a].parent) {
        for (int li : links_into[a]) {
          const Link& l = links[li];
          if (!l.linear) continue;
          GatherTerm t{l.source, 0, l.f_min, l.f_max, l.f_est};
          const FormFactorBounds::Interval in = l.linear->over_region(el[a].poly, region.vertices);
          if (l.linear_lower) t.f_min = std::max(t.f_min, in.lower);
          t.f_max = std::max(t.f_min, std::min(t.f_max, in.upper));
          t.f_est = a == leaf ? std::clamp(l.f_est, t.f_min, t.f_max) : (t.f_min + t.f_max) / 2;
          t.splittable =
              static_cast<float>(std::max(0.0, t.f_max - t.f_min - *l.linear->linear_error));
          out.push_back(t);
        }
      }
      out.shrink_to_fit();
    });
  });
  std::fill(changed_.begin(), changed_.end(), 0);
  term_count_ = 0;
  for (size_t e = 0; e < n; ++e) term_count_ += static_cast<int64_t>(terms_[e].size());
}

}  // namespace luxbound

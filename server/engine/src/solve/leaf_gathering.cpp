#include "src/solve/leaf_gathering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "oneapi/tbb/parallel_for.h"

namespace luxbound {
namespace {

float round_down(double x) {
  float f = static_cast<float>(x);
  return f > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float round_up(double x) {
  float f = static_cast<float>(x);
  return f < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

// Each side of the term is the affine bound or the link's constant one, whichever is the
// tighter on average over the leaf: both hold everywhere, and each stays affine.
GatherTerm term_on(const Link& l, const FormFactorBounds::RegionBounds& in, size_t n, bool own) {
  double lo_mean = 0, hi_mean = 0;
  for (size_t k = 0; k < n; ++k) {
    lo_mean += in.lower[k] / n;
    hi_mean += in.upper[k] / n;
  }
  const bool affine_lower = l.linear_lower && lo_mean > l.f_min;
  const bool affine_upper = hi_mean < l.f_max;
  GatherTerm t;
  t.source = l.source;
  for (size_t k = 0; k < 4; ++k) {
    const size_t v = k < n ? k : 0;
    t.lower[k] = round_down(affine_lower ? in.lower[v] : l.f_min);
    t.upper[k] = round_up(affine_upper ? in.upper[v] : l.f_max);
  }
  const double lo = std::max(0.0, affine_lower ? lo_mean : l.f_min);
  const double hi = std::max(lo, affine_upper ? hi_mean : l.f_max);
  t.f_est = static_cast<float>(own ? std::clamp(l.f_est, lo, hi) : (lo + hi) / 2);
  return t;
}

}  // namespace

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
  groups_.resize(n);
  changed_.resize(n, 1);
  // Parents come before their children, so staleness flows down in one pass.
  std::vector<char> stale(n, 0);
  std::vector<int> rebuild;
  for (size_t e = 0; e < n; ++e) {
    stale[e] = changed_[e] || (el[e].parent >= 0 && stale[el[e].parent]);
    if (!el[e].leaf()) {
      // Split since: its children gather now.
      std::vector<GatherTerm>().swap(terms_[e]);
      std::vector<int>().swap(groups_[e]);
    } else if (stale[e]) {
      rebuild.push_back(static_cast<int>(e));
    }
  }
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, rebuild.size(), [&](size_t k) {
      const int leaf = rebuild[k];
      const ConvexPolygon& poly = el[leaf].poly;
      std::vector<int> ancestors;
      for (int a = leaf; a >= 0; a = el[a].parent) ancestors.push_back(a);
      // Terms come in one group per ancestor, the leaf's own first; only the groups of
      // ancestors whose links changed are computed again.
      const bool keep = groups_[leaf].size() == ancestors.size();
      std::vector<GatherTerm> out;
      std::vector<int> groups(ancestors.size(), 0);
      size_t old_start = 0;
      for (size_t d = 0; d < ancestors.size(); ++d) {
        const int a = ancestors[d];
        const size_t before = out.size();
        if (keep && !changed_[a]) {
          out.insert(out.end(), terms_[leaf].begin() + old_start,
                     terms_[leaf].begin() + old_start + groups_[leaf][d]);
        } else {
          std::optional<ReceiverRegion> region;
          for (int li : links_into[a]) {
            const Link& l = links[li];
            if (!l.linear) continue;
            if (!region) region.emplace(el[a].poly, poly.vertices);
            out.push_back(
                term_on(l, l.linear->over_region(*region), poly.vertices.size(), a == leaf));
          }
        }
        if (keep) old_start += groups_[leaf][d];
        groups[d] = static_cast<int>(out.size() - before);
      }
      out.shrink_to_fit();
      terms_[leaf] = std::move(out);
      groups_[leaf] = std::move(groups);
    });
  });
  std::fill(changed_.begin(), changed_.end(), 0);
  term_count_ = 0;
  for (size_t e = 0; e < n; ++e) term_count_ += static_cast<int64_t>(terms_[e].size());
}

}  // namespace luxbound

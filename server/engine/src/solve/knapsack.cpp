#include "src/solve/knapsack.h"

#include <algorithm>

namespace luxbound {

KnapsackBound knapsack_upper(std::vector<KnapsackItem>& items) {
  KnapsackBound out;
  double budget = 1;
  for (const KnapsackItem& it : items) {
    out.value += it.f_min * it.b;
    budget -= it.f_min;
  }
  const auto brighter = [](const KnapsackItem& x, const KnapsackItem& y) { return x.b > y.b; };
  if (budget <= 0) {  // nothing to add
    if (!items.empty()) out.threshold = std::max_element(items.begin(), items.end(), brighter)->b;
    return out;
  }
  // The greedy fill from the brightest source, without sorting everything: the budget is
  // usually used up by a few bright sources, so select by halves (expected linear time).
  auto first = items.begin(), last = items.end();
  while (first != last) {
    const auto mid = first + (last - first) / 2;
    std::nth_element(first, mid, last, brighter);  // [first, mid) at least as bright as mid
    double room = 0;
    for (auto it = first; it != mid; ++it) room += it->f_max - it->f_min;
    if (room >= budget && mid != first) {
      last = mid;  // the budget runs out among the brighter half
      continue;
    }
    for (auto it = first; it != mid; ++it) out.value += (it->f_max - it->f_min) * it->b;
    budget -= room;
    const double take = std::min(mid->f_max - mid->f_min, budget);
    out.value += take * mid->b;
    budget -= take;
    if (budget <= 0) {
      out.threshold = mid->b;  // the source that used up the budget
      return out;
    }
    first = mid + 1;
  }
  return out;
}

double knapsack_dual_upper(std::span<const KnapsackItem> items, double lambda) {
  double total = lambda;
  for (const KnapsackItem& it : items) total += knapsack_dual_term(it, lambda);
  return total;
}

}  // namespace luxbound

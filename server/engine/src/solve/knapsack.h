// The upper bound of a gathered sum (MATH.md 4, "knapsack tightening"): the largest
// sum_l f_l B_l with f_min_l <= f_l <= f_max_l and sum_l f_l <= 1, since the true form
// factors from one point to disjoint sources add up to at most 1.
#pragma once

#include <span>
#include <vector>

namespace luxbound {

struct KnapsackItem {
  double b = 0;                 // the source's radiosity upper bound
  double f_min = 0, f_max = 0;  // the link's form-factor bounds
};

struct KnapsackBound {
  double value = 0;      // the maximum
  double threshold = 0;  // lambda: sources brighter than it are taken at f_max
};

// The exact maximum, by filling greedily from the brightest source (reorders `items`).
KnapsackBound knapsack_upper(std::vector<KnapsackItem>& items);

// The Lagrangian dual bound lambda + sum_l max over f_l of f_l (B_l - lambda): an upper bound
// for every lambda >= 0, in one pass without sorting, and equal to the maximum at its
// threshold. The bound iterations reuse a threshold while the B_l move a little.
double knapsack_dual_upper(std::span<const KnapsackItem> items, double lambda);

// One item's term of the dual bound, for callers that sum it on the fly.
inline double knapsack_dual_term(const KnapsackItem& it, double lambda) {
  const double excess = it.b - lambda;
  return (excess > 0 ? it.f_max : it.f_min) * excess;
}

}  // namespace luxbound

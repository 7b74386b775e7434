// The gathered-sum upper bound: the greedy maximum against a brute-force vertex enumeration,
// and the dual bound against both.
#include "src/solve/knapsack.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace luxbound {
namespace {

// The LP's optimum lies at a vertex: all but at most one f at a bound. Try them all.
double brute_force(const std::vector<KnapsackItem>& items) {
  const size_t n = items.size();
  double best = -1;
  for (size_t free = 0; free <= n; ++free) {
    for (unsigned mask = 0; mask < (1u << n); ++mask) {
      double f_sum = 0, total = 0;
      for (size_t i = 0; i < n; ++i) {
        if (i == free) continue;
        const double f = (mask >> i) & 1 ? items[i].f_max : items[i].f_min;
        f_sum += f;
        total += f * items[i].b;
      }
      if (free < n) {
        const double f = std::clamp(1 - f_sum, items[free].f_min, items[free].f_max);
        f_sum += f;
        total += f * items[free].b;
      }
      if (f_sum <= 1 + 1e-12) best = std::max(best, total);
    }
  }
  return best;
}

TEST(Knapsack, GreedyIsTheMaximumAndTheDualBoundsIt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<KnapsackItem> items(1 + trial % 7);
    double f_min_sum = 0;
    for (KnapsackItem& it : items) {
      it.b = 1000 * u(rng);
      it.f_min = 0.2 * u(rng) / items.size();
      it.f_max = it.f_min + 0.6 * u(rng);
      f_min_sum += it.f_min;
    }
    ASSERT_LE(f_min_sum, 1);
    const double exact = brute_force(items);
    std::vector<KnapsackItem> sorted = items;
    const KnapsackBound greedy = knapsack_upper(sorted);
    EXPECT_NEAR(greedy.value, exact, 1e-9 * (1 + exact)) << trial;
    EXPECT_NEAR(knapsack_dual_upper(items, greedy.threshold), exact, 1e-9 * (1 + exact))
        << "the dual is tight at the greedy threshold, trial " << trial;
    for (double lambda : {0.0, 10 * u(rng), 100 * u(rng), 1000 * u(rng), 5000.0})
      EXPECT_GE(knapsack_dual_upper(items, lambda), exact - 1e-9 * (1 + exact)) << trial;
  }
}

// The greedy fill in brightness order, spelled out: what the selection must reproduce on the
// hundreds of sources a leaf gathers from.
double sorted_greedy(std::vector<KnapsackItem> items) {
  std::sort(items.begin(), items.end(),
            [](const KnapsackItem& x, const KnapsackItem& y) { return x.b > y.b; });
  double value = 0, budget = 1;
  for (const KnapsackItem& it : items) {
    value += it.f_min * it.b;
    budget -= it.f_min;
  }
  for (const KnapsackItem& it : items) {
    const double take = std::clamp(budget, 0.0, it.f_max - it.f_min);
    value += take * it.b;
    budget -= take;
  }
  return value;
}

TEST(Knapsack, SelectionMatchesTheSortedGreedyOnManySources) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<KnapsackItem> items(1 + trial * 7 % 900);
    const double slack = trial % 3 == 0 ? 0.2 : 2.5;  // budget binding or not
    for (KnapsackItem& it : items) {
      it.b = trial % 5 == 0 ? std::floor(10 * u(rng)) : 1000 * u(rng);  // ties too
      it.f_min = 0.9 * u(rng) / items.size();
      it.f_max = it.f_min + slack * u(rng) / items.size();
    }
    const double expected = sorted_greedy(items);
    std::vector<KnapsackItem> work = items;
    const KnapsackBound b = knapsack_upper(work);
    EXPECT_NEAR(b.value, expected, 1e-12 * (1 + expected)) << trial;
    EXPECT_NEAR(knapsack_dual_upper(items, b.threshold), expected, 1e-9 * (1 + expected)) << trial;
  }
}

TEST(Knapsack, WithoutABindingBudgetEverySourceIsAtItsMaximum) {
  std::vector<KnapsackItem> items = {{100, 0.1, 0.2}, {50, 0.1, 0.3}};
  const KnapsackBound b = knapsack_upper(items);
  EXPECT_DOUBLE_EQ(b.value, 100 * 0.2 + 50 * 0.3);
  EXPECT_EQ(b.threshold, 0);
}

}  // namespace
}  // namespace luxbound

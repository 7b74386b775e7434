// The solver with SolveOptions::cluster_linking (issue 14): in a closed room of one radiosity
// (the furnace: walls cut into many quads, closed furniture boxes inside, every polygon
// emitting e and reflecting rho, so the illuminance at every point in the room facing any way
// is exactly e / (1 - rho)), the ranges contain that value, the first answer needs fewer links
// than without clusters, refinement opens cluster links until a 10% target is met, and the
// result does not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "luxbound/solve.h"
#include "support/polygons.h"

namespace luxbound {
namespace {

constexpr double kE = 100, kRho = 0.5, kExact = kE / (1 - kRho);

// An axis-aligned box [lo, hi] as 6 faces cut into n x n quads, facing in or out.
void add_box(Scene& scene, const std::string& id, const Vec3& lo, const Vec3& hi, int n,
             bool inward) {
  Surface s;
  s.id = id;
  s.reflectance = kRho;
  s.exitance_lm_per_m2 = kE;
  const Vec3 d = hi - lo;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    auto axis = [&](int a, double len) {
      Vec3 v;
      if (a == 0) v.x = len;
      if (a == 1) v.y = len;
      if (a == 2) v.z = len;
      return v;
    };
    const Vec3 u = axis(i, d[i] / n), v = axis(j, d[j] / n);
    for (int side = 0; side < 2; ++side) {
      const Vec3 o = lo + axis(k, side ? d[k] : 0);
      // u x v points along +k: that faces out on the high side and in on the low side.
      const bool along_u_v = (side == 1) != inward;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          const Vec3 c = o + u * a + v * b;
          if (along_u_v) {
            s.polygons.push_back(testing::polygon({c, c + u, c + u + v, c + v}));
          } else {
            s.polygons.push_back(testing::polygon({c, c + v, c + u + v, c + u}));
          }
        }
    }
  }
  scene.surfaces.push_back(std::move(s));
}

// A room `size` x `size` x 3 m (faces cut into `cuts` x `cuts` quads) with k x k desks (closed
// slabs) and four points: in the air, above a desk, under it facing sideways, at a wall.
Scene furnished_furnace(double size, int cuts, int k) {
  Scene scene;
  add_box(scene, "room", {0, 0, 0}, {size, size, 3}, cuts, true);
  const double pitch = size / k;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const Vec3 lo{pitch * (i + 0.2), pitch * (j + 0.2), 0.7};
      add_box(scene, "desk" + std::to_string(i * k + j), lo, lo + Vec3{0.4, 0.3, 0.05} * pitch, 1,
              false);
    }
  scene.points = {{"centre", {size / 2, size / 2, 1.5}, {0, 0, 1}},
                  {"desk", {pitch * 0.4, pitch * 0.3, 0.75 + 0.05 * pitch}, {0, 0, 1}},
                  {"under", {pitch * 0.4, pitch * 0.3, 0.3}, Vec3{0, 0.6, 0.8}},
                  {"wall", {0.05, size / 2, 1}, {1, 0, 0}}};
  return scene;
}

struct Outcome {
  SolveResult result;
  int64_t first_links = -1;
};

Outcome solve_with(const Scene& scene, bool clusters, int threads, const Targets& targets) {
  SolveOptions options;
  options.cluster_linking = clusters;
  options.threads = threads;
  Outcome run;
  options.on_progress = [&](const Progress& p) {
    if (run.first_links < 0) run.first_links = p.links;
  };
  auto r = solve(scene, targets, options);
  EXPECT_TRUE(r.ok()) << r.status();
  if (r.ok()) run.result = *r;
  return run;
}

void expect_contains(const SolveResult& r, const char* what) {
  ASSERT_EQ(r.points.size(), 4u) << what;
  for (const PointResult& p : r.points) {
    EXPECT_LE(p.illuminance_lux.lower, kExact * (1 + 1e-9)) << what << " " << p.id;
    EXPECT_GE(p.illuminance_lux.upper, kExact * (1 - 1e-9)) << what << " " << p.id;
    EXPECT_TRUE(std::isfinite(p.illuminance_lux.upper)) << what << " " << p.id;
  }
}

TEST(ClusterLinking, FirstAnswerContainsTheFurnaceValueWithFewerLinks) {
  const Scene scene = furnished_furnace(12, 4, 5);  // 96 + 150 polygons
  Targets targets;
  targets.max_relative_width = 1;  // met by the first answer
  const Outcome on = solve_with(scene, true, 2, targets),
                off = solve_with(scene, false, 2, targets);
  expect_contains(on.result, "clusters");
  expect_contains(off.result, "polygons");
  // The cost of a first answer is the polygon links computed (shaft tests and form-factor
  // bounds; those that turn out 0 are dropped afterwards), not the links kept.
  std::printf(
      "first answer: %lld polygon links computed and %lld cluster links with clusters, %lld "
      "computed without; %lld and %lld links kept\n",
      static_cast<long long>(on.result.stats.form_factor_evaluations),
      static_cast<long long>(on.result.stats.cluster_links),
      static_cast<long long>(off.result.stats.form_factor_evaluations),
      static_cast<long long>(on.result.stats.links),
      static_cast<long long>(off.result.stats.links));
  EXPECT_GT(on.result.stats.cluster_links, 0);
  EXPECT_EQ(off.result.stats.cluster_links, 0);
  EXPECT_LT(on.result.stats.form_factor_evaluations,
            off.result.stats.form_factor_evaluations * 3 / 4);
}

TEST(ClusterLinking, RefinementOpensClustersUntilTheTargetIsMet) {
  const Scene scene = furnished_furnace(6, 6, 2);  // 216 + 24 polygons
  Targets targets;
  targets.max_relative_width = 0.25;
  targets.budget.max_seconds = 60;
  const Outcome on = solve_with(scene, true, 2, targets);
  expect_contains(on.result, "clusters");
  for (const PointResult& p : on.result.points) EXPECT_TRUE(p.target_met) << p.id;
  EXPECT_EQ(on.result.stats.stop_reason, StopReason::kTargetsMet);
  EXPECT_GT(on.result.stats.cluster_links_opened, 0);
  std::printf("%lld cluster links opened, %lld left, %lld links in all, %.1f s\n",
              static_cast<long long>(on.result.stats.cluster_links_opened),
              static_cast<long long>(on.result.stats.cluster_links),
              static_cast<long long>(on.result.stats.links), on.result.stats.seconds_total);
}

TEST(ClusterLinking, ResultsDoNotDependOnTheThreadCount) {
  const Scene scene = furnished_furnace(12, 4, 5);
  Targets targets;
  targets.max_relative_width = 1e-6;
  targets.budget.max_links = 100000;
  const Outcome one = solve_with(scene, true, 1, targets),
                two = solve_with(scene, true, 2, targets);
  ASSERT_EQ(one.result.points.size(), two.result.points.size());
  for (size_t i = 0; i < one.result.points.size(); ++i) {
    EXPECT_EQ(one.result.points[i].illuminance_lux.lower,
              two.result.points[i].illuminance_lux.lower);
    EXPECT_EQ(one.result.points[i].illuminance_lux.upper,
              two.result.points[i].illuminance_lux.upper);
  }
  EXPECT_EQ(one.result.stats.links, two.result.stats.links);
  EXPECT_GT(one.result.stats.cluster_links_opened, 0);
  expect_contains(one.result, "one thread");
}

}  // namespace
}  // namespace luxbound

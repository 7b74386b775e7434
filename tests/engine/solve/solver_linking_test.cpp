// The initial linking honours the budget and the cancel flag (issue 14): a furnace box whose
// faces are cut into thousands of polygons (millions of initial links) under tight limits must
// stop early with valid ranges and say why, and a cancel during the linking must end the solve.
// Also: gathering candidates through the occluder hierarchy gives ranges as valid as testing
// every occluder, and the same at every thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include "luxbound/solve.h"
#include "support/polygons.h"

namespace luxbound {
namespace {

using Clock = std::chrono::steady_clock;

// A closed 2 x 2 x 2 m box, each face cut into n x n quads facing inwards; every quad emits e
// and reflects rho, so B = e / (1 - rho) everywhere and so is the illuminance at any inner
// point (the furnace).
Scene furnace(int n, double e, double rho) {
  Scene scene;
  const double s = 2.0 / n;
  // (origin, u, v) of each face, u x v pointing into the box.
  const Vec3 faces[6][3] = {{{0, 0, 0}, {s, 0, 0}, {0, s, 0}}, {{0, 0, 2}, {0, s, 0}, {s, 0, 0}},
                            {{0, 0, 0}, {0, s, 0}, {0, 0, s}}, {{2, 0, 0}, {0, 0, s}, {0, s, 0}},
                            {{0, 0, 0}, {0, 0, s}, {s, 0, 0}}, {{0, 2, 0}, {s, 0, 0}, {0, 0, s}}};
  for (int f = 0; f < 6; ++f) {
    Surface surface;
    surface.id = "face" + std::to_string(f);
    surface.reflectance = rho;
    surface.exitance_lm_per_m2 = e;
    const auto& [o, u, v] = faces[f];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Vec3 c = o + u * i + v * j;
        surface.polygons.push_back(testing::polygon({c, c + u, c + u + v, c + v}));
      }
    scene.surfaces.push_back(std::move(surface));
  }
  scene.points = {{"mid", {1, 1, 1}, {0, 0, 1}}, {"low", {0.3, 1.2, 0.05}, Vec3{0, 0.6, 0.8}}};
  return scene;
}

void expect_contains(const SolveResult& r, double exact, const char* what) {
  ASSERT_EQ(r.points.size(), 2u) << what;
  for (const PointResult& p : r.points) {
    EXPECT_LE(p.illuminance_lux.lower, exact * (1 + 1e-9)) << what << " " << p.id;
    EXPECT_GE(p.illuminance_lux.upper, exact * (1 - 1e-9)) << what << " " << p.id;
    EXPECT_TRUE(std::isfinite(p.illuminance_lux.upper)) << what << " " << p.id;
  }
}

// This process's resident memory (VmRSS), bytes.
int64_t resident_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::atoll(line.c_str() + 6) * 1024;
  return 0;
}

constexpr double kE = 100, kRho = 0.5, kExact = kE / (1 - kRho);

TEST(SolverLinking, TimeBudgetStopsTheLinkingWithValidRanges) {
  const Scene scene = furnace(20, kE, kRho);  // 2400 polygons, 5.8 million initial links
  Targets t;
  t.max_relative_width = 0.01;
  t.budget.max_seconds = 0.5;
  const auto start = Clock::now();
  auto r = solve(scene, t);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->stats.stop_reason, StopReason::kMaxSeconds);
  EXPECT_FALSE(r->all_targets_met);
  expect_contains(*r, kExact, "time");
  // Linking them all takes minutes; stopping within a batch of the budget takes well under
  // this (a generous bound for a loaded machine, not a speed claim).
  EXPECT_LT(seconds, 10);
}

TEST(SolverLinking, MemoryAndLinkBudgetsStopTheLinkingWithValidRanges) {
  const Scene scene = furnace(20, kE, kRho);
  for (bool memory : {true, false}) {
    Targets t;
    t.max_relative_width = 0.01;
    if (memory) {
      // 24 MiB more than the process has now; the links alone would need ~800 MiB.
      t.budget.max_memory_bytes = resident_bytes() + (int64_t{24} << 20);
    } else {
      t.budget.max_links = 20000;
    }
    auto r = solve(scene, t);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->stats.stop_reason, memory ? StopReason::kMaxMemory : StopReason::kMaxLinks);
    if (!memory) {
      EXPECT_LE(r->stats.links, 20000);
    }
    expect_contains(*r, kExact, memory ? "memory" : "links");
  }
}

TEST(SolverLinking, AReceiverCutOffMidwayKeepsItsLinksAndAValidRange) {
  // A 2 x 2 m luminous ceiling of 33 x 33 tiles (B = e exactly: they reflect nothing) 1 m above
  // a point facing it: E = e F = e 0.5541264240 (MATH.md 1). The tiles see nothing of each
  // other, so the only links are the point's 1089; the link budget stops them after the first
  // batch of 1024. (Polygon links: with clusters the point would link a few clusters instead.)
  const double e = 1000, exact = e * 0.5541264240;
  Scene scene;
  Surface ceiling;
  ceiling.id = "ceiling";
  ceiling.exitance_lm_per_m2 = e;
  const int n = 33;
  const double s = 2.0 / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 c{-1 + i * s, -1 + j * s, 1};
      ceiling.polygons.push_back(
          testing::polygon({c, c + Vec3{0, s, 0}, c + Vec3{s, s, 0}, c + Vec3{s, 0, 0}}));
    }
  scene.surfaces.push_back(ceiling);
  scene.points = {{"below", {0, 0, 0}, {0, 0, 1}}};
  Targets t;
  t.budget.max_links = 1050;
  SolveOptions polygon_links;
  polygon_links.cluster_linking = false;
  auto r = solve(scene, t, polygon_links);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->stats.stop_reason, StopReason::kMaxLinks);
  EXPECT_EQ(r->stats.links, 1024);
  const Range& range = r->points[0].illuminance_lux;
  EXPECT_LE(range.lower, exact * (1 + 1e-9));
  EXPECT_GE(range.upper, exact * (1 - 1e-9));
  // The links it has count from below; from above, the tiles it has not linked may fill what
  // the linked ones leave of a form factor of 1, at most at radiosity e.
  EXPECT_GT(range.lower, 0.3 * exact);
  EXPECT_LE(range.upper, e * (1 + 1e-9));
}

TEST(SolverLinking, CancelDuringTheLinkingEndsTheSolve) {
  const Scene scene = furnace(20, kE, kRho);
  std::atomic<bool> cancel{false};
  SolveOptions o;
  o.cancel = &cancel;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel = true;
  });
  const auto start = Clock::now();
  auto r = solve(scene, {}, o);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  canceller.join();
  EXPECT_EQ(r.status().code(), absl::StatusCode::kCancelled);
  EXPECT_LT(seconds, 10);  // linking them all takes minutes
}

TEST(SolverLinking, HierarchyAndEveryOccluderGiveValidRangesAtAnyThreadCount) {
  // A lit room with a table and a screen between the lamp and some points: candidates from the
  // hierarchy or from every occluder, on 1 and 2 threads.
  Scene scene = furnace(3, 0, 0.5);
  Surface lamp;
  lamp.id = "lamp";
  lamp.exitance_lm_per_m2 = 5000;
  lamp.polygons.push_back(
      testing::polygon({{0.8, 0.8, 1.99}, {0.8, 1.2, 1.99}, {1.2, 1.2, 1.99}, {1.2, 0.8, 1.99}}));
  Surface table;
  table.id = "table";
  table.reflectance = 0.4;
  table.polygons.push_back(
      testing::polygon({{0.5, 0.5, 0.7}, {1.5, 0.5, 0.7}, {1.5, 1.5, 0.7}, {0.5, 1.5, 0.7}}));
  table.polygons.push_back(
      testing::polygon({{0.5, 0.5, 0.7}, {0.5, 1.5, 0.7}, {1.5, 1.5, 0.7}, {1.5, 0.5, 0.7}}));
  scene.surfaces.push_back(lamp);
  scene.surfaces.push_back(table);
  scene.points = {{"under", {1, 1, 0.1}, {0, 0, 1}},
                  {"edge", {1.55, 1, 0.3}, {0, 0, 1}},
                  {"open", {0.2, 0.2, 0.8}, {0, 0, 1}}};
  Targets t;
  t.max_relative_width = 0.05;
  t.budget.max_elements = 3000;
  std::vector<SolveResult> results;
  for (bool every : {false, true}) {
    for (int threads : {1, 2}) {
      SolveOptions o;
      o.threads = threads;
      o.test_every_occluder = every;
      auto r = solve(scene, t, o);
      ASSERT_TRUE(r.ok()) << r.status();
      results.push_back(*r);
    }
  }
  // Same answers at any thread count; hierarchy and full list both valid, so they overlap.
  for (size_t k : {0u, 2u}) {
    for (size_t p = 0; p < results[k].points.size(); ++p) {
      EXPECT_EQ(results[k].points[p].illuminance_lux.lower,
                results[k + 1].points[p].illuminance_lux.lower);
      EXPECT_EQ(results[k].points[p].illuminance_lux.upper,
                results[k + 1].points[p].illuminance_lux.upper);
    }
  }
  for (size_t p = 0; p < results[0].points.size(); ++p) {
    const Range& a = results[0].points[p].illuminance_lux;
    const Range& b = results[2].points[p].illuminance_lux;
    EXPECT_LE(a.lower, b.upper) << results[0].points[p].id;
    EXPECT_LE(b.lower, a.upper) << results[0].points[p].id;
  }
  // Under the table the lamp is hidden: only reflected light, far below the open point's.
  EXPECT_LT(results[0].points[0].illuminance_lux.upper, results[0].points[2].illuminance_lux.lower);
}

}  // namespace
}  // namespace luxbound

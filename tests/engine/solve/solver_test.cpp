#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "absl/strings/str_cat.h"
#include "luxbound/form_factor.h"
#include "luxbound/solve.h"
#include "support/polygons.h"
#include "support/scheme_names.h"
#include "support/shadowed_irradiance.h"

namespace luxbound {
namespace {

using testing::polygon;

Surface surface(std::string id, std::vector<std::vector<Vec3>> polys, double rho, double m) {
  Surface s;
  s.id = std::move(id);
  for (auto& p : polys) s.polygons.push_back(polygon(p));
  s.reflectance = rho;
  s.exitance_lm_per_m2 = m;
  return s;
}

// Axis-aligned box faces, inward-facing, of [0,a]x[0,b]x[0,c].
std::vector<std::vector<Vec3>> box_faces(double a, double b, double c) {
  return {{{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}},   // floor, faces +z
          {{0, b, c}, {a, b, c}, {a, 0, c}, {0, 0, c}},   // ceiling, faces -z
          {{0, 0, 0}, {0, b, 0}, {0, b, c}, {0, 0, c}},   // x = 0, faces +x
          {{a, 0, c}, {a, b, c}, {a, b, 0}, {a, 0, 0}},   // x = a, faces -x
          {{0, 0, c}, {a, 0, c}, {a, 0, 0}, {0, 0, 0}},   // y = 0, faces +y
          {{0, b, 0}, {a, b, 0}, {a, b, c}, {0, b, c}}};  // y = b, faces -y
}

// Every test here runs for both schemes of interreflection bounds (MATH.md 4 and 6).
class Solver : public ::testing::TestWithParam<Scheme> {
 protected:
  Targets targets() const {
    Targets t;
    t.scheme = GetParam();
    return t;
  }
};

SolveResult solved(const Scene& scene, const Targets& targets) {
  auto r = solve(scene, targets);
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *r : SolveResult{};
}

TEST_P(Solver, SingleEmitterOverABlackFloorGivesExactPointValues) {
  Scene scene;
  const double m = 1000;
  scene.surfaces.push_back(
      surface("panel", {{{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}}}, 0, m));
  scene.surfaces.push_back(
      surface("floor", {{{-3, -3, 0}, {3, -3, 0}, {3, 3, 0}, {-3, 3, 0}}}, 0, 0));
  scene.points = {{"centre", {0, 0, 0}, {0, 0, 1}},
                  {"corner", {1, 1, 0}, {0, 0, 1}},
                  {"far", {2.5, -1, 0}, {0, 0, 1}},
                  {"tilted", {0.3, 0.2, 0.1}, Vec3{0.6, 0, 0.8}}};
  Targets t = targets();
  t.max_relative_width = 1e-6;
  const SolveResult r = solved(scene, t);
  ASSERT_EQ(r.points.size(), 4u);
  const ConvexPolygon panel = scene.surfaces[0].polygons[0];
  for (const PointResult& p : r.points) {
    const CalculationPoint& c = *std::find_if(scene.points.begin(), scene.points.end(),
                                              [&](auto& q) { return q.id == p.id; });
    const double exact = m * point_form_factor(c.position, c.normal, panel, Derivatives::kNone).F;
    EXPECT_LE(p.illuminance_lux.lower, exact) << p.id;
    EXPECT_GE(p.illuminance_lux.upper, exact) << p.id;
    EXPECT_TRUE(p.target_met) << p.id;
    EXPECT_TRUE(p.guaranteed);
  }
  EXPECT_NEAR(r.points[0].illuminance_lux.estimate, m * 0.5541264240, 1e-6);
  EXPECT_EQ(r.stats.stop_reason, StopReason::kTargetsMet);
}

TEST_P(Solver, KeptElementsTileTheSurfacesAndContainTheExactIrradiance) {
  const double m = 1000;
  Scene scene;
  scene.surfaces.push_back(
      surface("panel", {{{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}}}, 0, m));
  scene.surfaces.push_back(
      surface("floor", {{{-3, -3, 0}, {3, -3, 0}, {3, 3, 0}, {-3, 3, 0}}}, 0, 0));
  Targets t = targets();
  t.max_relative_width = 0.05;
  t.budget.max_elements = 2000;
  SolveOptions o;
  o.keep_elements = true;
  auto r = solve(scene, t, o);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_FALSE(r->elements.empty());
  const ConvexPolygon panel = scene.surfaces[0].polygons[0];
  double floor_area = 0;
  for (const ElementSolution& e : r->elements) {
    ASSERT_TRUE(e.vertices.size() == 3 || e.vertices.size() == 4);
    if (e.surface != 1) continue;
    const ConvexPolygon poly = polygon(e.vertices);
    floor_area += poly.area;
    Vec3 centre;
    for (const Vec3& v : e.vertices) centre += v / e.vertices.size();
    const double exact = m * point_form_factor(centre, {0, 0, 1}, panel, Derivatives::kNone).F;
    EXPECT_LE(e.irradiance_lux.lower, exact + 1e-9);
    EXPECT_GE(e.irradiance_lux.upper, exact - 1e-9);
  }
  EXPECT_NEAR(floor_area, 36, 1e-9);
  SolveOptions without;
  EXPECT_TRUE(solve(scene, t, without)->elements.empty());
}

TEST_P(Solver, FurnaceRangesContainTheExactValueAndNarrowWithTheBudget) {
  // Every face of a closed box emits e and reflects rho: B = e / (1 - rho) everywhere, and so
  // is the illuminance at any inner point. The shared edges of a closed box keep the constant
  // scheme's lower bounds converging slowly, so this checks validity at every budget and that
  // more budget buys narrower ranges.
  const double e = 100, rho = 0.5, exact = e / (1 - rho);
  Scene scene;
  const auto faces = box_faces(1, 1.5, 2);
  const char* names[] = {"floor", "ceiling", "x0", "x1", "y0", "y1"};
  for (int i = 0; i < 6; ++i) scene.surfaces.push_back(surface(names[i], {faces[i]}, rho, e));
  scene.points = {{"mid", {0.5, 0.75, 0.3}, {0, 0, 1}}, {"low", {0.2, 0.2, 1e-3}, {0, 0, 1}}};
  double previous = 1e300;
  for (int64_t elements : {100, 1000, 5000}) {
    Targets t = targets();
    t.max_relative_width = 0.01;
    t.budget.max_elements = elements;
    const SolveResult r = solved(scene, t);
    double widest = 0;
    for (const PointResult& p : r.points) {
      EXPECT_LE(p.illuminance_lux.lower, exact * (1 + 1e-9)) << p.id << " budget " << elements;
      EXPECT_GE(p.illuminance_lux.upper, exact * (1 - 1e-9)) << p.id << " budget " << elements;
      widest = std::max(widest, p.illuminance_lux.width());
    }
    if (GetParam() == Scheme::kResidual) {
      // Centred in a proven closed room, a room of one radiosity has no residual at all.
      EXPECT_TRUE(r.all_targets_met);
      EXPECT_LT(widest, 1e-6 * exact);
      continue;
    }
    EXPECT_LT(widest, previous) << "budget " << elements;
    EXPECT_FALSE(r.all_targets_met);  // 1% is out of reach at these budgets
    EXPECT_EQ(r.stats.stop_reason, StopReason::kMaxElements) << "budget " << elements;
    previous = widest;
  }
}

TEST_P(Solver, SaysWhichLimitStoppedIt) {
  // The furnace box again, lit by its ceiling alone (the uniform furnace is exact for the
  // residual scheme), with a target out of reach: each limit in turn ends the solve.
  Scene scene;
  const auto faces = box_faces(1, 1.5, 2);
  for (int i = 0; i < 6; ++i)
    scene.surfaces.push_back(surface(std::to_string(i), {faces[i]}, 0.5, i == 1 ? 100 : 0));
  scene.points = {{"mid", {0.5, 0.75, 0.3}, {0, 0, 1}}};
  auto stopped_by = [&](auto&& limit, const SolveOptions& options = {}) {
    Targets t = targets();
    t.max_relative_width = 1e-4;
    limit(t);
    auto r = solve(scene, t, options);
    EXPECT_TRUE(r.ok()) << r.status();
    EXPECT_FALSE(r.ok() && r->all_targets_met);
    return r.ok() ? r->stats.stop_reason : std::nullopt;
  };
  EXPECT_EQ(stopped_by([](Targets& t) { t.budget.max_links = 2000; }), StopReason::kMaxLinks);
  EXPECT_EQ(stopped_by([](Targets& t) { t.budget.max_elements = 300; }), StopReason::kMaxElements);
  EXPECT_EQ(stopped_by([](Targets& t) { t.budget.max_memory_bytes = 1 << 20; }),
            StopReason::kMaxMemory);
  EXPECT_EQ(stopped_by([](Targets& t) { t.budget.max_seconds = 1e-9; }), StopReason::kMaxSeconds);
  SolveOptions unsplittable;
  unsplittable.min_element_size_m = 10;  // larger than every face: nothing can be split
  EXPECT_EQ(stopped_by([](Targets&) {}, unsplittable), StopReason::kNoFurtherRefinement);
}

TEST_P(Solver, EnergyBalanceInAClosedRoom) {
  // CIE 171 TC 5.8 style: all light emitted by the ceiling ends up incident on the room's
  // surfaces, with interreflections: sum A E_avg = M A_c / (1 - rho) for a uniform rho.
  const double m = 500, rho = 0.4;
  Scene scene;
  const auto faces = box_faces(2, 3, 2.5);
  const char* names[] = {"floor", "ceiling", "x0", "x1", "y0", "y1"};
  for (int i = 0; i < 6; ++i)
    scene.surfaces.push_back(surface(names[i], {faces[i]}, rho, i == 1 ? m : 0));
  Targets t = targets();
  t.max_relative_width = 0.2;
  t.budget.max_elements = 3000;
  const SolveResult r = solved(scene, t);
  ASSERT_EQ(r.surfaces.size(), 6u);  // no points: every surface is an output
  double lo = 0, hi = 0;
  for (const SurfaceResult& s : r.surfaces) {
    lo += s.area_m2 * s.e_avg_lux.lower;
    hi += s.area_m2 * s.e_avg_lux.upper;
  }
  const double exact = m * 6.0 / (1 - rho);
  EXPECT_LE(lo, exact);
  EXPECT_GE(hi, exact);
}

// Only the requested outputs are targets. Surfaces that reflect or emit are reported anyway,
// with ranges that hold (they take part in the light transport), but marked not requested: a
// wide range there must not keep the solver from saying that the requested point is met. A
// black surface that nobody asked for gets no links, so it has no range to report.
TEST_P(Solver, ReportsUnrequestedSurfacesWithoutTargetingThem) {
  const double m = 1000, rho = 0.5;
  Scene scene;
  scene.surfaces.push_back(
      surface("panel", {{{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}}}, 0, m));
  scene.surfaces.push_back(
      surface("floor", {{{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}}}, rho, 0));
  scene.surfaces.push_back(
      surface("black", {{{3, -1, 0}, {4, -1, 0}, {4, 1, 0}, {3, 1, 0}}}, 0, 0));
  scene.points.push_back({"p", {0, 0, 0.5}, {0, 0, -1}});  // facing the floor
  Targets t = targets();
  t.max_relative_width = 0.5;
  t.outputs.points = {"p"};
  const SolveResult r = solved(scene, t);
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_TRUE(r.points[0].target_met);
  EXPECT_TRUE(r.all_targets_met) << "only the point is a target";
  std::map<std::string, SurfaceResult> by_id;
  for (const SurfaceResult& s : r.surfaces) by_id[s.id] = s;
  EXPECT_EQ(by_id.count("black"), 0u);
  ASSERT_EQ(by_id.count("floor"), 1u);
  ASSERT_EQ(by_id.count("panel"), 1u);
  EXPECT_FALSE(by_id["floor"].requested);
  EXPECT_FALSE(by_id["panel"].requested);
  // The floor's range holds the exact direct illuminance under the panel's centre (the panel
  // is black, so nothing comes back to the floor).
  const double exact =
      m *
      point_form_factor({0, 0, 0}, {0, 0, 1}, scene.surfaces[0].polygons[0], Derivatives::kNone).F;
  EXPECT_LE(by_id["floor"].e_max_lux.lower, exact + 1e-9);
  EXPECT_GE(by_id["floor"].e_max_lux.upper, exact - 1e-9);

  t.outputs.surfaces = {"floor"};
  const SolveResult with_floor = solved(scene, t);
  for (const SurfaceResult& s : with_floor.surfaces) EXPECT_EQ(s.requested, s.id == "floor");
}

TEST_P(Solver, ResultsDoNotDependOnTheThreadCount) {
  // A closed room with an occluder and a grid: parallel link computation and Jacobi bound
  // sweeps (and, with linear bounds, the per-leaf terms) must give bit-identical ranges for any
  // number of threads.
  Scene scene;
  const auto faces = box_faces(3, 2, 2.5);
  const char* names[] = {"floor", "ceiling", "x0", "x1", "y0", "y1"};
  for (int i = 0; i < 6; ++i)
    scene.surfaces.push_back(surface(names[i], {faces[i]}, 0.5, i == 1 ? 800 : 0));
  const std::vector<Vec3> table{{1, 0.5, 0.7}, {2, 0.5, 0.7}, {2, 1.5, 0.7}, {1, 1.5, 0.7}};
  scene.surfaces.push_back(surface("table", {table}, 0.3, 0));
  scene.grids.push_back({"grid", {0.2, 0.2, 0.8}, {2.6, 0, 0}, {0, 1.6, 0}, 5, 3, {0, 0, 1}});
  for (Criterion criterion : {Criterion::kExhaustive, Criterion::kExhaustiveLinear}) {
    Targets t = targets();
    t.criterion = criterion;
    t.max_relative_width = 0.05;
    t.budget.max_elements = 1200;
    t.budget.max_seconds = 60;
    std::vector<SolveResult> results;
    for (int threads : {1, 2, 3}) {
      SolveOptions o;
      o.threads = threads;
      auto r = solve(scene, t, o);
      ASSERT_TRUE(r.ok()) << r.status();
      results.push_back(*r);
    }
    for (size_t k = 1; k < results.size(); ++k) {
      ASSERT_EQ(results[k].stats.elements, results[0].stats.elements);
      ASSERT_EQ(results[k].stats.links, results[0].stats.links);
      ASSERT_EQ(results[k].grids.size(), 1u);
      const auto& a = results[0].grids[0].cells;
      const auto& b = results[k].grids[0].cells;
      ASSERT_EQ(a.size(), b.size());
      for (size_t c = 0; c < a.size(); ++c) {
        EXPECT_EQ(a[c].lower, b[c].lower) << c;
        EXPECT_EQ(a[c].upper, b[c].upper) << c;
        EXPECT_EQ(a[c].estimate, b[c].estimate) << c;
      }
    }
    EXPECT_GT(results[0].stats.refinement_rounds, 1) << "the test needs a few rounds of splits";
  }
}

double shadowed(const Vec3& p, const ConvexPolygon& emitter, const std::vector<Vec3>& occluder,
                double m) {
  return testing::shadowed_irradiance(p, emitter, {occluder}, m);
}

// A 1 m panel at z = 2 emitting m, a blocker at z = 1 and a black floor of half-width h.
const std::vector<Vec3> kBlocker{{-0.3, -0.4, 1}, {0.4, -0.4, 1}, {0.4, 0.3, 1}, {-0.3, 0.3, 1}};
Scene panel_blocker_floor(double m, double h) {
  Scene scene;
  scene.surfaces.push_back(
      surface("panel", {{{-0.5, -0.5, 2}, {-0.5, 0.5, 2}, {0.5, 0.5, 2}, {0.5, -0.5, 2}}}, 0, m));
  const std::vector<Vec3>& b = kBlocker;
  // A two-sided blocker: both faces, so it also blocks as a "surface" facing either way.
  scene.surfaces.push_back(surface("blocker", {b, {b[3], b[2], b[1], b[0]}}, 0, 0));
  scene.surfaces.push_back(
      surface("floor", {{{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}}}, 0, 0));
  return scene;
}

TEST_P(Solver, OccluderRangesContainTheExactShadowedValues) {
  const double m = 1000;
  Scene scene = panel_blocker_floor(m, 3);
  const std::vector<Vec3>& occ = kBlocker;
  std::vector<Vec3> xs;
  for (double x : {-1.2, -0.6, -0.2, 0.0, 0.3, 0.7, 1.3}) {
    for (double y : {-0.9, 0.0, 0.5}) {
      scene.points.push_back({absl::StrCat("p", xs.size()), {x, y, 0}, {0, 0, 1}});
      xs.push_back({x, y, 0});
    }
  }
  Targets t = targets();
  t.max_width_lux = 2;
  t.budget.max_seconds = 20;
  const SolveResult r = solved(scene, t);
  const ConvexPolygon panel = scene.surfaces[0].polygons[0];
  int met = 0;
  for (size_t i = 0; i < r.points.size(); ++i) {
    const double exact = shadowed(xs[i], panel, occ, m);
    EXPECT_LE(r.points[i].illuminance_lux.lower, exact + 1e-9) << r.points[i].id;
    EXPECT_GE(r.points[i].illuminance_lux.upper, exact - 1e-9) << r.points[i].id;
    met += r.points[i].target_met;
  }
  // From a point, one occluder's shadow is computed exactly: every range meets 2 lux.
  EXPECT_EQ(met, static_cast<int>(r.points.size()));
}

// Element ranges, not just point ranges, behind an occluder: every floor element's range holds
// the exact shadowed value at its centre and vertices. The upper bounds of partly hidden
// elements come from the maximal emitter, the lower ones from the minimal emitter; with
// linear bounds, from the links' linear bounds evaluated on each element below them.
// A solve for the surface "floor" alone, keeping every leaf element's range.
absl::StatusOr<SolveResult> floor_with_elements(const Scene& scene, Scheme scheme, Criterion c,
                                                double relative, int64_t max_elements) {
  Targets t;
  t.scheme = scheme;
  t.criterion = c;
  t.max_relative_width = relative;
  t.outputs.surfaces = {"floor"};
  t.budget.max_elements = max_elements;
  SolveOptions o;
  o.keep_elements = true;
  return solve(scene, t, o);
}

TEST_P(Solver, ShadowedElementRangesContainTheExactValues) {
  const double m = 1000;
  const Scene scene = panel_blocker_floor(m, 2);
  const std::vector<Vec3>& occ = kBlocker;
  const ConvexPolygon panel = scene.surfaces[0].polygons[0];
  for (Criterion c : {Criterion::kExhaustive, Criterion::kExhaustiveLinear}) {
    const auto r = floor_with_elements(scene, GetParam(), c, 0.05, 4000);
    ASSERT_TRUE(r.ok()) << r.status();
    int floor_elements = 0;
    for (const ElementSolution& e : r->elements) {
      if (e.surface != 2) continue;
      ++floor_elements;
      for (const Vec3& p : testing::vertices_and_centre(e.vertices)) {
        const double exact = shadowed(p, panel, occ, m);
        ASSERT_LE(e.irradiance_lux.lower, exact + 1e-9)
            << "criterion " << int(c) << " at " << p.x << "," << p.y;
        ASSERT_GE(e.irradiance_lux.upper, exact - 1e-9)
            << "criterion " << int(c) << " at " << p.x << "," << p.y << " element from "
            << e.vertices[0].x << "," << e.vertices[0].y << " to " << e.vertices[2].x << ","
            << e.vertices[2].y << ", lower " << e.irradiance_lux.lower;
      }
    }
    EXPECT_GT(floor_elements, 100) << "the floor should be refined";
  }
}

// The linear variant refines differently: its links stay coarse where F is concave, and the
// elements below them are split instead (MATH.md 2f), so for the same budget it has fewer
// links per element; its element ranges hold the exact irradiance all the same.
TEST_P(Solver, LinearBoundsNeedFewerLinksAndStayValid) {
  const double m = 1000;
  Scene scene;
  scene.surfaces.push_back(
      surface("panel", {{{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}}}, 0, m));
  scene.surfaces.push_back(
      surface("floor", {{{-1.5, -1.5, 0}, {1.5, -1.5, 0}, {1.5, 1.5, 0}, {-1.5, 1.5, 0}}}, 0, 0));
  const ConvexPolygon panel = scene.surfaces[0].polygons[0];
  std::map<Criterion, SolveResult> results;
  for (Criterion c : {Criterion::kExhaustive, Criterion::kExhaustiveLinear}) {
    const auto r = floor_with_elements(scene, GetParam(), c, 0.02, 3000);
    ASSERT_TRUE(r.ok()) << r.status();
    for (const ElementSolution& e : r->elements) {
      if (e.surface != 1) continue;
      for (const Vec3& p : e.vertices) {
        const double exact = m * point_form_factor(p, {0, 0, 1}, panel, Derivatives::kNone).F;
        ASSERT_LE(e.irradiance_lux.lower, exact + 1e-9);
        ASSERT_GE(e.irradiance_lux.upper, exact - 1e-9);
      }
    }
    results[c] = *r;
  }
  const SolveStats& ex = results[Criterion::kExhaustive].stats;
  const SolveStats& lin = results[Criterion::kExhaustiveLinear].stats;
  std::printf("exhaustive: %ld elements, %ld links; linear: %ld elements, %ld links\n",
              static_cast<long>(ex.elements), static_cast<long>(ex.links),
              static_cast<long>(lin.elements), static_cast<long>(lin.links));
  for (Criterion c : {Criterion::kExhaustive, Criterion::kExhaustiveLinear}) {
    const auto& all = results[c].surfaces;
    const auto floor = std::find_if(all.begin(), all.end(),
                                    [](const SurfaceResult& r) { return r.id == "floor"; });
    ASSERT_NE(floor, all.end());
    const SurfaceResult& f = *floor;
    std::printf("%s: floor E_avg %.1f-%.1f lx, E_max %.1f-%.1f lx\n",
                c == Criterion::kExhaustive ? "exhaustive" : "linear", f.e_avg_lux.lower,
                f.e_avg_lux.upper, f.e_max_lux.lower, f.e_max_lux.upper);
  }
  EXPECT_LT(static_cast<double>(lin.links) / lin.elements,
            0.8 * static_cast<double>(ex.links) / ex.elements);
}

TEST_P(Solver, RejectsBadTargetsAndUnknownOutputs) {
  Scene scene;
  scene.surfaces.push_back(surface("panel", {{{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}}, 0, 10));
  Targets t = targets();
  t.max_relative_width = 1.5;
  EXPECT_THAT(solve(scene, t).status().message(),
              ::testing::HasSubstr("targets.max_relative_width"));
  t = {};
  t.outputs.points = {"nope"};
  EXPECT_THAT(solve(scene, t).status().message(),
              ::testing::HasSubstr("targets.outputs.points[0]: no such id \"nope\""));
  scene.surfaces[0].reflectance = 1.2;
  EXPECT_THAT(solve(scene, {}).status().message(),
              ::testing::HasSubstr("surfaces[0].reflectance: 1.2 is outside [0, 1)"));
  scene.surfaces[0].reflectance = 0;
  scene.points = {{"tilted", {0.5, 0.5, 0}, {0.3, 0, 0.95}}};
  EXPECT_THAT(solve(scene, {}).status().message(),
              ::testing::HasSubstr("points[0].normal: not a unit vector"));
  scene.points = {};
  scene.grids = {{"g", {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 2, 2, {0, 0, 2}}};
  EXPECT_THAT(solve(scene, {}).status().message(),
              ::testing::HasSubstr("grids[0].normal: not a unit vector (length 2)"));
}

TEST_P(Solver, CancelledBeforeTheFirstRound) {
  Scene scene;
  scene.surfaces.push_back(surface("panel", {{{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}}, 0, 10));
  scene.points = {{"p", {0.5, 0.5, 0}, {0, 0, 1}}};
  std::atomic<bool> cancel{true};
  SolveOptions o;
  o.cancel = &cancel;
  EXPECT_EQ(solve(scene, {}, o).status().code(), absl::StatusCode::kCancelled);
}

INSTANTIATE_TEST_SUITE_P(Schemes, Solver, ::testing::Values(Scheme::kConstant, Scheme::kResidual),
                         testing::scheme_name);

}  // namespace
}  // namespace luxbound

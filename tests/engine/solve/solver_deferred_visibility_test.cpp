// Links whose shafts meet many occluders are made with their visibility deferred
// (SolveOptions::max_link_candidates): [0, the unoccluded upper bound] until refinement splits
// them. The ranges must hold the exact values all the same, refinement must resolve what a
// target needs, and the answers must not depend on the thread count.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "luxbound/solve.h"
#include "support/polygons.h"
#include "support/shadowed_irradiance.h"

namespace luxbound {
namespace {

using testing::polygon;

constexpr double kExitance = 1000;

// A 2 x 2 m panel at z = 2 facing down, a 6 x 6 grid of 0.15 m two-sided slats at z = 1 (pitch
// 0.3 m: a floor point's shaft to the panel meets dozens of them), and a floor of half-width
// 1.5 m at z = 0. Slats and floor reflect `rho`.
struct SlatRoom {
  Scene scene;
  std::vector<std::vector<Vec3>> slats;  // one winding of each
};

SlatRoom slat_room(double rho) {
  SlatRoom room;
  Surface panel;
  panel.id = "panel";
  panel.exitance_lm_per_m2 = kExitance;
  panel.polygons.push_back(polygon({{-1, -1, 2}, {-1, 1, 2}, {1, 1, 2}, {1, -1, 2}}));
  Surface slats;
  slats.id = "slats";
  slats.reflectance = rho;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double x = -0.75 + 0.3 * i, y = -0.75 + 0.3 * j, h = 0.075;
      const std::vector<Vec3> up{
          {x - h, y - h, 1}, {x + h, y - h, 1}, {x + h, y + h, 1}, {x - h, y + h, 1}};
      slats.polygons.push_back(polygon(up));
      slats.polygons.push_back(polygon({up[3], up[2], up[1], up[0]}));
      room.slats.push_back(up);
    }
  }
  Surface floor;
  floor.id = "floor";
  floor.reflectance = rho;
  floor.polygons.push_back(
      polygon({{-1.5, -1.5, 0}, {1.5, -1.5, 0}, {1.5, 1.5, 0}, {-1.5, 1.5, 0}}));
  room.scene.surfaces = {panel, slats, floor};
  for (double x : {-1.2, -0.5, -0.05, 0.0, 0.33, 0.9}) {
    for (double y : {-0.7, 0.0, 0.41}) {
      room.scene.points.push_back(
          {"p" + std::to_string(room.scene.points.size()), {x, y, 0}, {0, 0, 1}});
    }
  }
  return room;
}

SolveResult solved(const Scene& scene, const Targets& targets, const SolveOptions& options) {
  auto r = solve(scene, targets, options);
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *r : SolveResult{};
}

TEST(SolverDeferredVisibility, PointRangesHoldTheExactShadowedValuesAndMeetTheTarget) {
  const SlatRoom room = slat_room(0);
  const ConvexPolygon& panel = room.scene.surfaces[0].polygons[0];
  Targets t;
  t.max_width_lux = 2;
  t.budget.max_seconds = 60;
  for (int limit : {-1, 0, 16}) {
    SolveOptions o;
    o.max_link_candidates = limit;
    o.min_element_size_m = 0.02;  // a limit of 0 defers every link down to this size
    const SolveResult r = solved(room.scene, t, o);
    ASSERT_EQ(r.points.size(), room.scene.points.size());
    for (size_t i = 0; i < r.points.size(); ++i) {
      const double exact =
          testing::shadowed_irradiance(room.scene.points[i].position, panel, room.slats, kExitance);
      EXPECT_LE(r.points[i].illuminance_lux.lower, exact + 1e-9)
          << "limit " << limit << " " << r.points[i].id;
      EXPECT_GE(r.points[i].illuminance_lux.upper, exact - 1e-9)
          << "limit " << limit << " " << r.points[i].id;
    }
    // Refinement resolves the deferred links that the target needs.
    EXPECT_TRUE(r.all_targets_met) << "limit " << limit;
    if (limit < 0) {
      EXPECT_EQ(r.stats.links_deferred, 0);
    } else {
      EXPECT_GT(r.stats.links_deferred, 0) << "limit " << limit;
    }
  }
}

TEST(SolverDeferredVisibility, ElementRangesHoldTheExactShadowedValues) {
  const SlatRoom room = slat_room(0);
  const ConvexPolygon& panel = room.scene.surfaces[0].polygons[0];
  Targets t;
  t.max_relative_width = 0.05;
  t.outputs.surfaces = {"floor"};
  t.budget.max_elements = 1500;
  for (int limit : {0, 16}) {
    SolveOptions o;
    o.keep_elements = true;
    o.max_link_candidates = limit;
    o.min_element_size_m = 0.02;  // a limit of 0 defers every link down to this size
    const SolveResult r = solved(room.scene, t, o);
    EXPECT_GT(r.stats.links_deferred, 0) << "limit " << limit;
    int floor_elements = 0;
    for (const ElementSolution& e : r.elements) {
      if (e.surface != 2) continue;
      ++floor_elements;
      for (const Vec3& p : testing::vertices_and_centre(e.vertices)) {
        const double exact = testing::shadowed_irradiance(p, panel, room.slats, kExitance);
        ASSERT_LE(e.irradiance_lux.lower, exact + 1e-9)
            << "limit " << limit << " at " << p.x << "," << p.y;
        ASSERT_GE(e.irradiance_lux.upper, exact - 1e-9)
            << "limit " << limit << " at " << p.x << "," << p.y;
      }
    }
    EXPECT_GT(floor_elements, 100) << "the floor should be refined";
    std::printf("limit %d: %d floor elements checked\n", limit, floor_elements);
  }
}

// Every polygon emits 100 and reflects 0.5 inside a closed box (the furnace): the illuminance
// at every point is 200 lx exactly, whatever blocks what. With interreflections through
// deferred links, on 1 and 2 threads.
TEST(SolverDeferredVisibility, FurnaceRangesHoldTheExactValueAtAnyThreadCount) {
  SlatRoom room = slat_room(0.5);
  Scene& scene = room.scene;
  scene.surfaces.erase(scene.surfaces.begin());  // the panel: the box's ceiling lights instead
  Surface walls;
  walls.id = "walls";
  const double a = 1.5, c = 2;
  walls.polygons = {polygon({{-a, a, c}, {a, a, c}, {a, -a, c}, {-a, -a, c}}),
                    polygon({{-a, -a, 0}, {-a, a, 0}, {-a, a, c}, {-a, -a, c}}),
                    polygon({{a, -a, c}, {a, a, c}, {a, a, 0}, {a, -a, 0}}),
                    polygon({{-a, -a, c}, {a, -a, c}, {a, -a, 0}, {-a, -a, 0}}),
                    polygon({{-a, a, 0}, {a, a, 0}, {a, a, c}, {-a, a, c}})};
  scene.surfaces.push_back(walls);
  for (Surface& s : scene.surfaces) {
    s.exitance_lm_per_m2 = 100;
    s.reflectance = 0.5;
  }
  scene.points.push_back({"air", {0.1, 0.2, 1.5}, {0.6, 0, 0.8}});
  scene.points.push_back({"under a slat", {0.75, 0.75, 0.95}, {0, 0, 1}});
  Targets t;
  t.max_relative_width = 0.05;
  t.budget.max_elements = 2000;
  std::vector<SolveResult> results;
  for (int threads : {1, 2}) {
    SolveOptions o;
    o.threads = threads;
    results.push_back(solved(scene, t, o));
  }
  EXPECT_GT(results[0].stats.links_deferred, 0);
  ASSERT_EQ(results[0].points.size(), results[1].points.size());
  for (size_t i = 0; i < results[0].points.size(); ++i) {
    const Range& r = results[0].points[i].illuminance_lux;
    EXPECT_LE(r.lower, 200 * (1 + 1e-9)) << results[0].points[i].id;
    EXPECT_GE(r.upper, 200 * (1 - 1e-9)) << results[0].points[i].id;
    EXPECT_EQ(r.lower, results[1].points[i].illuminance_lux.lower);
    EXPECT_EQ(r.upper, results[1].points[i].illuminance_lux.upper);
  }
}

}  // namespace
}  // namespace luxbound

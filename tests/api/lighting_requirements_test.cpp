// The EN 12464-1 requirements of a scene: validation with field paths, the defaults, the step
// below on the illuminance scale, and the outputs they add to a solve.
#include "server/api/lighting_requirements.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "server/api/scene_conversion.h"
#include "server/api/scene_json.h"
#include "server/api/scene_validation.h"

namespace luxbound::api {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

std::vector<std::string> lines(const std::vector<FieldViolation>& violations) {
  std::vector<std::string> out;
  for (const FieldViolation& v : violations) out.push_back(to_string(v));
  return out;
}

// A floor, a wall and two grids, with `requirements` (JSON) added.
v1::Scene room(const std::string& requirements) {
  const std::string json = R"({
    "surfaces": [{"id": "floor", "reflectance": 0.5,
                  "polygons": [{"vertices": [{}, {"x": 2}, {"x": 2, "y": 2}, {"y": 2}]}]},
                 {"id": "wall", "reflectance": 0.5,
                  "polygons": [{"vertices": [{}, {"z": 2}, {"x": 2, "z": 2}, {"x": 2}]}]},
                 {"id": "lamp", "exitance_lm_per_m2": 1000,
                  "polygons": [{"vertices": [{"z": 2}, {"y": 2, "z": 2}, {"x": 2, "y": 2, "z": 2},
                                             {"x": 2, "z": 2}]}]}],
    "points": [{"id": "p", "position": {"z": 0.8}, "normal": {"z": 1}}],
    "grids": [{"id": "task", "origin": {"x": 0.5, "y": 0.5, "z": 0.8}, "edge_u": {"x": 1},
               "edge_v": {"y": 1}, "count_u": 2, "count_v": 2, "normal": {"z": 1}},
              {"id": "band", "origin": {"z": 0.8}, "edge_u": {"x": 2}, "edge_v": {"y": 0.5},
               "count_u": 4, "count_v": 1, "normal": {"z": 1}}],
    "requirements": )" + requirements +
                           "}";
  absl::StatusOr<v1::Scene> scene = scene_from_json(json);
  EXPECT_TRUE(scene.ok()) << scene.status();
  return scene.value_or(v1::Scene{});
}

TEST(LightingRequirements, AValidSetHasNoProblemsAndTakesTheDefaults) {
  const v1::Scene scene = room(R"({"task_grid_ids": ["task"], "surrounding_grid_ids": ["band"],
                                   "wall_surface_ids": ["wall"]})");
  EXPECT_THAT(lines(validate_scene(scene)), IsEmpty());
  const Requirements r = resolve_requirements(scene.requirements());
  EXPECT_THAT(r.task_grids, ElementsAre("task"));
  EXPECT_THAT(r.surrounding_grids, ElementsAre("band"));
  EXPECT_THAT(r.wall_surfaces, ElementsAre("wall"));
  EXPECT_EQ(r.task_lux, 500);
  EXPECT_EQ(r.task_uniformity, 0.6);
  EXPECT_EQ(r.surrounding_lux, 300);
  EXPECT_EQ(r.wall_lux, 75);
  EXPECT_EQ(r.ceiling_lux, 50);
}

TEST(LightingRequirements, EveryProblemHasItsFieldPath) {
  const v1::Scene scene =
      room(R"({"task_grid_ids": ["task", "nope"], "surrounding_grid_ids": ["task"],
               "wall_surface_ids": ["floor"], "ceiling_surface_ids": ["floor", "p"],
               "task_lux": 400, "task_uniformity": 1.5, "wall_lux": -1,
               "ceiling_lux": 1e10})");
  EXPECT_THAT(
      lines(validate_requirements(scene)),
      ElementsAre("requirements.task_grid_ids[1]: \"nope\" is not the id of a grid of the scene",
                  "requirements.surrounding_grid_ids[0]: \"task\" is named twice in the "
                  "requirements",
                  "requirements.ceiling_surface_ids[0]: \"floor\" is named twice in the "
                  "requirements",
                  "requirements.ceiling_surface_ids[1]: \"p\" is not the id of a surface of the "
                  "scene",
                  "requirements.task_lux: 400 is not on the EN 12464-1 scale (20, 30, 50, 75, "
                  "100, 150, 200, 300, 500, 750, 1000, 1500, 2000, 3000, 5000 lx; 0 means 500)",
                  "requirements.task_uniformity: 1.5 is outside (0, 1] (0 means 0.6)",
                  "requirements.wall_lux: -1 is outside [0, 1e9] lx (0 means the default)",
                  "requirements.ceiling_lux: 1e+10 is outside [0, 1e9] lx (0 means the default)"));
  // validate_scene reports them too, and an empty set of requirements is an error.
  EXPECT_THAT(lines(validate_scene(room("{}"))),
              ElementsAre("requirements: names no area: give task_grid_ids, "
                          "surrounding_grid_ids, wall_surface_ids or ceiling_surface_ids (or "
                          "leave requirements out)"));
}

TEST(LightingRequirements, TheSurroundingBandIsOneStepBelowOnTheScale) {
  EXPECT_EQ(surrounding_lux(500), 300);
  EXPECT_EQ(surrounding_lux(750), 500);
  EXPECT_EQ(surrounding_lux(300), 200);
  EXPECT_EQ(surrounding_lux(5000), 3000);
  EXPECT_EQ(surrounding_lux(20), 20);  // the scale's least step has none below
}

TEST(LightingRequirements, TheirAreasAreAlwaysSolvedAsOutputs) {
  const v1::Scene scene = room(R"({"task_grid_ids": ["task"], "wall_surface_ids": ["wall"]})");
  // Default outputs (none named): every point and grid, and the wall.
  absl::StatusOr<Targets> all = to_engine_targets(v1::Targets{}, scene);
  ASSERT_TRUE(all.ok()) << all.status();
  EXPECT_THAT(all->outputs.points, ElementsAre("p"));
  EXPECT_THAT(all->outputs.grids, ElementsAre("task", "band"));
  EXPECT_THAT(all->outputs.surfaces, ElementsAre("wall"));
  // Named outputs keep theirs and gain the requirements' areas.
  v1::Targets targets;
  targets.mutable_outputs()->add_points("p");
  absl::StatusOr<Targets> named = to_engine_targets(targets, scene);
  ASSERT_TRUE(named.ok()) << named.status();
  EXPECT_THAT(named->outputs.points, ElementsAre("p"));
  EXPECT_THAT(named->outputs.grids, ElementsAre("task"));
  EXPECT_THAT(named->outputs.surfaces, ElementsAre("wall"));
  // Without requirements nothing changes (empty stays empty: the engine's default).
  v1::Scene plain = scene;
  plain.clear_requirements();
  absl::StatusOr<Targets> plain_targets = to_engine_targets(v1::Targets{}, plain);
  ASSERT_TRUE(plain_targets.ok()) << plain_targets.status();
  EXPECT_THAT(plain_targets->outputs.grids, IsEmpty());
  EXPECT_THAT(plain_targets->outputs.surfaces, IsEmpty());
}

}  // namespace
}  // namespace luxbound::api

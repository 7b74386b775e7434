// to_engine_scene and to_engine_targets: validated proto in, engine model out.
#include "server/api/scene_conversion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "luxbound/solve.h"
#include "server/api/scene_json.h"
#include "server/api/scene_limits.h"

namespace luxbound::api {
namespace {

using ::testing::DoubleNear;
using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::SizeIs;

const std::string kCornell = LUXBOUND_SHARED_DIR "/scenes/cornell/scene.json";

v1::Scene parse(const std::string& json) {
  absl::StatusOr<v1::Scene> scene = scene_from_json(json);
  EXPECT_TRUE(scene.ok()) << scene.status();
  return scene.value_or(v1::Scene{});
}

TEST(ToEngineScene, ConvertsTheCornellReferenceScene) {
  const absl::StatusOr<v1::Scene> proto = scene_from_file(kCornell);
  ASSERT_TRUE(proto.ok()) << proto.status();
  std::vector<FieldViolation> violations = {{"stale", "entry"}};
  const absl::StatusOr<Scene> scene = to_engine_scene(*proto, &violations);
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_THAT(violations, IsEmpty());
  EXPECT_EQ(scene->name, "cornell-box-grey");
  ASSERT_THAT(scene->surfaces, SizeIs(17));
  EXPECT_THAT(scene->points, SizeIs(73));
  EXPECT_THAT(scene->grids, IsEmpty());

  const Surface& floor = scene->surfaces[0];
  EXPECT_EQ(floor.id, "floor");
  EXPECT_EQ(floor.reflectance, 0.6);
  EXPECT_EQ(floor.role, SurfaceRole::kNormal);
  ASSERT_THAT(floor.polygons, SizeIs(1));
  EXPECT_THAT(floor.polygons[0].area, DoubleNear(0.3025, 1e-15));
  EXPECT_THAT(floor.polygons[0].normal.z, DoubleNear(1, 1e-15));

  const Surface& light = scene->surfaces[6];
  EXPECT_EQ(light.id, "light");
  EXPECT_EQ(light.exitance_lm_per_m2, 50000.0);
  EXPECT_THAT(light.polygons[0].normal.z, DoubleNear(-1, 1e-15));  // faces down
}

TEST(ToEngineScene, MeshFacesBecomePolygonsAndNormalsAreNormalised) {
  const v1::Scene proto = parse(R"({
    "name": "mesh",
    "surfaces": [{"id": "desk", "reflectance": 0.3, "role": "ROLE_CALCULATION",
                  "polygons": [{"vertices": [{"z": 1}, {"x": 1, "z": 1}, {"y": 1, "z": 1}]}],
                  "mesh": {"vertices": [{}, {"x": 2}, {"x": 2, "y": 2}, {"y": 2}],
                           "indices": [0, 1, 2, 0, 2, 3]}}],
    "points": [{"id": "p", "position": {"x": 1, "y": 2, "z": 3}, "normal": {"z": 5}}],
    "grids": [{"id": "g", "origin": {"x": -1}, "edge_u": {"x": 2}, "edge_v": {"y": 3},
               "count_u": 4, "count_v": 6, "normal": {"x": 3e-300, "y": 4e-300}}]})");
  const absl::StatusOr<Scene> scene = to_engine_scene(proto);
  ASSERT_TRUE(scene.ok()) << scene.status();
  ASSERT_THAT(scene->surfaces, SizeIs(1));
  const Surface& desk = scene->surfaces[0];
  EXPECT_EQ(desk.role, SurfaceRole::kCalculation);
  EXPECT_EQ(desk.reflectance, 0.3);
  ASSERT_THAT(desk.polygons, SizeIs(3));
  EXPECT_THAT(desk.polygons[0].area, DoubleNear(0.5, 1e-15));
  EXPECT_EQ(desk.polygons[1].vertices, (std::vector<Vec3>{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}}));
  EXPECT_EQ(desk.polygons[2].vertices, (std::vector<Vec3>{{0, 0, 0}, {2, 2, 0}, {0, 2, 0}}));
  EXPECT_THAT(desk.polygons[1].area + desk.polygons[2].area, DoubleNear(4, 1e-14));

  ASSERT_THAT(scene->points, SizeIs(1));
  EXPECT_EQ(scene->points[0].id, "p");
  EXPECT_EQ(scene->points[0].position, Vec3(1, 2, 3));
  EXPECT_EQ(scene->points[0].normal, Vec3(0, 0, 1));

  ASSERT_THAT(scene->grids, SizeIs(1));
  const CalculationGrid& grid = scene->grids[0];
  EXPECT_EQ(grid.id, "g");
  EXPECT_EQ(grid.origin, Vec3(-1, 0, 0));
  EXPECT_EQ(grid.edge_u, Vec3(2, 0, 0));
  EXPECT_EQ(grid.edge_v, Vec3(0, 3, 0));
  EXPECT_EQ(grid.count_u, 4);
  EXPECT_EQ(grid.count_v, 6);
  EXPECT_THAT(grid.normal.x, DoubleNear(0.6, 1e-15));  // tiny input: scaled before the norm
  EXPECT_THAT(grid.normal.y, DoubleNear(0.8, 1e-15));
  EXPECT_EQ(grid.normal.z, 0);
}

TEST(ToEngineScene, InvalidSceneListsEveryViolationInTheStatusAndTheOutParameter) {
  const v1::Scene proto = parse(R"({
    "surfaces": [{"id": "a", "reflectance": -0.5}],
    "points": [{"id": "a", "normal": {"z": 1}}, {"id": "a"}]})");
  std::vector<FieldViolation> violations;
  const absl::StatusOr<Scene> scene = to_engine_scene(proto, &violations);
  EXPECT_EQ(scene.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(std::string(scene.status().message()),
            "surfaces[0]: has no geometry: neither polygons nor mesh faces\n"
            "surfaces[0].reflectance: -0.5 is outside [0, 1)\n"
            "points[1].id: \"a\" is also the id of points[0]\n"
            "points[1].normal: is zero (or missing), must be a nonzero vector");
  EXPECT_THAT(violations,
              ElementsAre(FieldViolation{"surfaces[0]",
                                         "has no geometry: neither polygons nor "
                                         "mesh faces"},
                          FieldViolation{"surfaces[0].reflectance", "-0.5 is outside [0, 1)"},
                          FieldViolation{"points[1].id", "\"a\" is also the id of points[0]"},
                          FieldViolation{"points[1].normal",
                                         "is zero (or missing), must be a nonzero vector"}));
  EXPECT_EQ(to_engine_scene(proto).status(), scene.status());  // the out parameter is optional
}

TEST(ToEngineTargets, DefaultsComeFromTheEngine) {
  const absl::StatusOr<Targets> targets = to_engine_targets(v1::Targets{}, v1::Scene{});
  ASSERT_TRUE(targets.ok()) << targets.status();
  const Budget defaults;
  EXPECT_FALSE(targets->max_width_lux.has_value());
  EXPECT_FALSE(targets->max_relative_width.has_value());
  EXPECT_EQ(targets->criterion, Criterion::kExhaustive);
  EXPECT_EQ(targets->scheme, Scheme::kConstant);
  EXPECT_EQ(targets->budget.max_elements, defaults.max_elements);
  EXPECT_EQ(targets->budget.max_links, defaults.max_links);
  EXPECT_EQ(targets->budget.max_seconds, defaults.max_seconds);
  EXPECT_EQ(targets->budget.max_memory_bytes, defaults.max_memory_bytes);
  EXPECT_THAT(targets->outputs.surfaces, IsEmpty());
  EXPECT_THAT(targets->outputs.points, IsEmpty());
  EXPECT_THAT(targets->outputs.grids, IsEmpty());
}

TEST(ToEngineTargets, CopiesGivenValues) {
  const v1::Scene scene = parse(R"({
    "surfaces": [{"id": "floor", "polygons": [{"vertices": [{}, {"x": 1}, {"y": 1}]}]}],
    "points": [{"id": "p", "normal": {"z": 1}}],
    "grids": [{"id": "g", "edge_u": {"x": 1}, "edge_v": {"y": 1}, "count_u": 1, "count_v": 1,
               "normal": {"z": 1}}]})");
  v1::Targets proto;
  proto.set_max_width_lux(5);
  proto.set_max_relative_width(0.05);
  proto.set_criterion(v1::CRITERION_CERTIFIED);
  proto.set_scheme(v1::SCHEME_RESIDUAL);
  proto.mutable_budget()->set_max_elements(10);
  proto.mutable_budget()->set_max_seconds(2.5);
  proto.mutable_outputs()->add_surfaces("floor");
  proto.mutable_outputs()->add_points("p");
  proto.mutable_outputs()->add_grids("g");
  const absl::StatusOr<Targets> targets = to_engine_targets(proto, scene);
  ASSERT_TRUE(targets.ok()) << targets.status();
  EXPECT_EQ(targets->max_width_lux, 5);
  EXPECT_EQ(targets->max_relative_width, 0.05);
  EXPECT_EQ(targets->criterion, Criterion::kCertified);
  EXPECT_EQ(targets->scheme, Scheme::kResidual);
  EXPECT_EQ(targets->budget.max_elements, 10);
  EXPECT_EQ(targets->budget.max_links, Budget{}.max_links);
  EXPECT_EQ(targets->budget.max_seconds, 2.5);
  EXPECT_THAT(targets->outputs.surfaces, ElementsAre("floor"));
  EXPECT_THAT(targets->outputs.points, ElementsAre("p"));
  EXPECT_THAT(targets->outputs.grids, ElementsAre("g"));
}

TEST(ToEngineTargets, MapsEveryCriterion) {
  const std::vector<std::pair<v1::Criterion, Criterion>> cases = {
      {v1::CRITERION_UNSPECIFIED, Criterion::kExhaustive},
      {v1::CRITERION_HANRAHAN, Criterion::kHanrahan},
      {v1::CRITERION_LISCHINSKI_SAMPLED, Criterion::kLischinskiSampled},
      {v1::CRITERION_SIMPLE, Criterion::kSimple},
      {v1::CRITERION_EXHAUSTIVE, Criterion::kExhaustive},
      {v1::CRITERION_EXHAUSTIVE_LINEAR, Criterion::kExhaustiveLinear},
      {v1::CRITERION_CERTIFIED, Criterion::kCertified},
  };
  ASSERT_THAT(cases, SizeIs(v1::Criterion_ARRAYSIZE));
  for (const auto& [proto, engine] : cases) {
    v1::Targets targets;
    targets.set_criterion(proto);
    const absl::StatusOr<Targets> converted = to_engine_targets(targets, v1::Scene{});
    ASSERT_TRUE(converted.ok()) << converted.status();
    EXPECT_EQ(converted->criterion, engine) << v1::Criterion_Name(proto);
  }
}

TEST(ToEngineTargets, InvalidTargetsAreInvalidArgument) {
  v1::Targets targets;
  targets.mutable_outputs()->add_points("missing");
  std::vector<FieldViolation> violations;
  const absl::StatusOr<Targets> converted = to_engine_targets(targets, v1::Scene{}, &violations);
  EXPECT_EQ(converted.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(std::string(converted.status().message()),
            "outputs.points[0]: \"missing\" is not the id of a calculation point of the scene");
  EXPECT_THAT(violations, SizeIs(1));
}

// The exitance limit keeps the guaranteed ranges finite: the Cornell box with its luminaire
// at the limit solves to finite ranges, and one near DBL_MAX (which overflowed every range to
// Infinity and was once reported as met) is refused with the field's path.
TEST(ToEngineScene, ExitanceAtTheLimitGivesFiniteRangesAndAboveIsRefused) {
  absl::StatusOr<v1::Scene> proto = scene_from_file(kCornell);
  ASSERT_TRUE(proto.ok()) << proto.status();
  int emitters = 0;
  for (v1::Surface& surface : *proto->mutable_surfaces()) {
    if (surface.exitance_lm_per_m2() > 0) {
      surface.set_exitance_lm_per_m2(kMaxExitance);
      ++emitters;
    }
  }
  ASSERT_GT(emitters, 0);
  const absl::StatusOr<Scene> scene = to_engine_scene(*proto);
  ASSERT_TRUE(scene.ok()) << scene.status();
  Targets targets;
  targets.budget.max_elements = 300;
  targets.budget.max_seconds = 20;
  const absl::StatusOr<SolveResult> result = solve(*scene, targets);
  ASSERT_TRUE(result.ok()) << result.status();
  ASSERT_THAT(result->points, SizeIs(73));
  for (const PointResult& p : result->points) {
    const Range& r = p.illuminance_lux;
    EXPECT_TRUE(std::isfinite(r.lower) && std::isfinite(r.upper) && std::isfinite(r.estimate))
        << p.id << ": [" << r.lower << ", " << r.upper << "]";
  }
  EXPECT_GT(result->points[0].illuminance_lux.upper, 0);

  for (v1::Surface& surface : *proto->mutable_surfaces()) {
    if (surface.exitance_lm_per_m2() > 0) surface.set_exitance_lm_per_m2(1.7e308);
  }
  std::vector<FieldViolation> violations;
  EXPECT_FALSE(to_engine_scene(*proto, &violations).ok());
  ASSERT_THAT(violations, SizeIs(emitters));
  EXPECT_THAT(violations[0].field, ::testing::EndsWith(".exitance_lm_per_m2"));
  EXPECT_EQ(violations[0].description, "1.7e+308 lm/m^2 is over the limit of 1e+12 lm/m^2");
}

}  // namespace
}  // namespace luxbound::api

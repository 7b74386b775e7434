// validate_scene and validate_targets: every problem at once, each with its exact field path.
#include "server/api/scene_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "server/api/scene_json.h"
#include "server/api/scene_limits.h"

namespace luxbound::api {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::SizeIs;

const std::string kCornell = LUXBOUND_SHARED_DIR "/scenes/cornell/scene.json";

std::vector<std::string> lines(const std::vector<FieldViolation>& violations) {
  std::vector<std::string> out;
  for (const FieldViolation& v : violations) out.push_back(to_string(v));
  return out;
}

v1::Scene parse(const std::string& json) {
  absl::StatusOr<v1::Scene> scene = scene_from_json(json);
  EXPECT_TRUE(scene.ok()) << scene.status();
  return scene.value_or(v1::Scene{});
}

TEST(ValidateScene, CornellReferenceSceneIsValid) {
  const absl::StatusOr<v1::Scene> scene = scene_from_file(kCornell);
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_THAT(lines(validate_scene(*scene)), IsEmpty());
}

TEST(ValidateScene, EmptySceneAndSceneWithoutLuminaireAreValid) {
  EXPECT_THAT(lines(validate_scene(v1::Scene{})), IsEmpty());
  const v1::Scene dark = parse(R"({
    "surfaces": [{"id": "floor", "reflectance": 0.5,
                  "polygons": [{"vertices": [{}, {"x": 1}, {"x": 1, "y": 1}, {"y": 1}]}]},
                 {"id": "tiles", "role": "ROLE_CALCULATION",
                  "mesh": {"vertices": [{}, {"x": 1}, {"x": 1, "y": 1}, {"y": 1}],
                           "indices": [0, 1, 2, 3], "face_size": 4}}],
    "points": [{"id": "p", "position": {"z": 0.8}, "normal": {"z": 2}}],
    "grids": [{"id": "g", "edge_u": {"x": 1}, "edge_v": {"x": 1, "y": 1}, "count_u": 1000,
               "count_v": 1000, "normal": {"z": -1}}]})");
  EXPECT_THAT(lines(validate_scene(dark)), IsEmpty());
}

// One violation per problem, in field order, with exact paths and reasons.
TEST(ValidateScene, ReportsEveryProblemWithItsFieldPath) {
  const v1::Scene scene = parse(R"({
    "surfaces": [
      {"id": "floor", "reflectance": 1.2,
       "polygons": [{"vertices": [{}, {"x": "Infinity"}, {"x": 1, "y": 1}]}]},
      {"id": "floor", "exitance_lm_per_m2": -5,
       "polygons": [{"vertices": [{}, {"x": 1}, {"x": 0.2, "y": 0.2}, {"y": 1}]}]},
      {"id": "", "role": 7},
      {"id": "tris",
       "mesh": {"vertices": [{}, {"x": 1}, {"y": 1}, {"z": "NaN"}],
                "indices": [0, 1, 2, 0, 2, 9, 1]}},
      {"id": "quads",
       "mesh": {"vertices": [{}, {"x": 1}, {"x": 0.2, "y": 0.2}, {"y": 1}],
                "indices": [0, 1, 2, 3], "face_size": 4}},
      {"id": "plane", "role": "ROLE_CALCULATION", "exitance_lm_per_m2": 10,
       "polygons": [{"vertices": [{}, {"x": 1}, {"x": 1, "y": 1}, {"y": 1}]}]},
      {"id": "pentagons", "mesh": {"vertices": [{}], "face_size": 5}}
    ],
    "points": [
      {"id": "p", "position": {"z": 1}},
      {"id": "g", "normal": {"z": 1}},
      {"id": "far", "position": {"x": 2e9}, "normal": {"z": 1}}
    ],
    "grids": [
      {"id": "g", "edge_u": {"x": 1}, "edge_v": {"x": 2}, "count_v": 3, "normal": {"z": 1}},
      {"id": "big", "edge_u": {"x": 1}, "edge_v": {"y": 1}, "count_u": 1001, "count_v": 1000,
       "normal": {"z": 1}}
    ]})");
  EXPECT_THAT(
      lines(validate_scene(scene)),
      ElementsAre(
          "surfaces[0].polygons[0].vertices[1].x: Infinity is not a finite number",
          "surfaces[0].reflectance: 1.2 is outside [0, 1)",
          "surfaces[1].id: \"floor\" is also the id of surfaces[0]",
          "surfaces[1].polygons[0]: vertex 2 is reflex, the polygon is not convex",
          "surfaces[1].exitance_lm_per_m2: -5 is negative, must be >= 0",
          "surfaces[2].id: is empty, an id is required",
          "surfaces[2]: has no geometry: neither polygons nor mesh faces",
          "surfaces[2].role: 7 is not a valid role",
          "surfaces[3].mesh.vertices[3].z: NaN is not a finite number",
          "surfaces[3].mesh.indices: has 7 entries, not a multiple of the face size 3",
          "surfaces[3].mesh.indices[5]: 9 is out of range: the mesh has 4 vertices",
          "surfaces[4].mesh: face 0 (indices[0..3]): vertex 2 is reflex, the polygon is not convex",
          "surfaces[5].exitance_lm_per_m2: 10 on a calculation surface, which cannot emit: must "
          "be 0",
          "surfaces[6].mesh.face_size: 5 is not 3 or 4 (0 means 3)",
          "surfaces[6]: has no geometry: neither polygons nor mesh faces",
          "points[0].normal: is zero (or missing), must be a nonzero vector",
          "points[2].position: has a coordinate of magnitude 2e+09 m, over the limit of 1e+09 m",
          "grids[0].id: \"g\" is also the id of points[1]",
          "grids[0].edge_v: is parallel to edge_u, the grid has no area",
          "grids[0].count_u: is 0, must be >= 1",
          "grids: have 1001000 points in all, the limit is 1000000"));
}

TEST(ValidateScene, PolygonMessagesComeFromTheEngineWithThePathPrefixed) {
  const v1::Scene scene = parse(R"({"surfaces": [{"id": "a", "polygons": [
      {"vertices": [{}, {"x": 1}, {"x": 1, "y": 1}, {"y": 1}]},
      {"vertices": [{}, {"x": 1}]},
      {"vertices": [{}, {"x": 1}, {"x": 2}]}]}]})");
  EXPECT_THAT(lines(validate_scene(scene)),
              ElementsAre("surfaces[0].polygons[1]: has 2 vertices, needs at least 3",
                          "surfaces[0].polygons[2]: has zero area (its vertices are collinear)"));
}

TEST(ValidateScene, IdsLongerThanTheLimitAreRejected) {
  v1::Scene scene;
  scene.add_points()->set_id(std::string(kMaxIdLength, 'a'));
  scene.mutable_points(0)->mutable_normal()->set_z(1);
  scene.add_points()->set_id(std::string(kMaxIdLength + 1, 'b'));
  scene.mutable_points(1)->mutable_normal()->set_z(1);
  scene.add_points()->set_id(std::string(kMaxIdLength, 'a'));
  scene.mutable_points(2)->mutable_normal()->set_z(1);
  EXPECT_THAT(lines(validate_scene(scene)),
              ElementsAre("points[1].id: has 129 characters, the limit is 128",
                          "points[2].id: \"" + std::string(kMaxIdLength, 'a') +
                              "\" is also the id of points[0]"));
}

TEST(ValidateScene, ListsAtMostTheLimitThenCountsTheRest) {
  v1::Scene scene;
  for (int i = 0; i < 1500; ++i) scene.add_surfaces();  // no id, no geometry: 2 problems each
  const std::vector<FieldViolation> violations = validate_scene(scene);
  ASSERT_THAT(violations, SizeIs(kMaxViolations + 1));
  EXPECT_EQ(to_string(violations.back()), "and 2000 more problems not listed");
}

TEST(ValidateScene, ExitanceIsBoundedByAPhysicalLimit) {
  v1::Scene scene = parse(R"({"surfaces": [{"id": "sun", "exitance_lm_per_m2": 1e12,
      "polygons": [{"vertices": [{}, {"x": 1}, {"x": 1, "y": 1}]}]}]})");
  EXPECT_THAT(lines(validate_scene(scene)), IsEmpty());
  scene.mutable_surfaces(0)->set_exitance_lm_per_m2(1.7e308);
  EXPECT_THAT(lines(validate_scene(scene)),
              ElementsAre("surfaces[0].exitance_lm_per_m2: 1.7e+308 lm/m^2 is over the limit "
                          "of 1e+12 lm/m^2"));
  scene.mutable_surfaces(0)->set_exitance_lm_per_m2(1.0000000000000002e12);
  EXPECT_THAT(lines(validate_scene(scene)),
              ElementsAre("surfaces[0].exitance_lm_per_m2: 1000000000000.0002 lm/m^2 is over the "
                          "limit of 1e+12 lm/m^2"));
}

// The engine's polygon messages: a value just over the limit is printed with the digits that
// show it is over; a bow tie is self-intersecting, not collinear.
TEST(ValidateScene, PolygonMessagesSayPreciselyWhatIsWrong) {
  const v1::Scene scene = parse(R"({"surfaces": [{"id": "a", "polygons": [
      {"vertices": [{}, {"x": 1.0000001e9}, {"x": 1, "y": 1}]},
      {"vertices": [{}, {"x": 1, "y": 1}, {"x": 1}, {"y": 1}]},
      {"vertices": [{}, {"x": 1}, {"x": 2}, {"x": 3}]}]}]})");
  EXPECT_THAT(lines(validate_scene(scene)),
              ElementsAre("surfaces[0].polygons[0]: vertex 1 has a coordinate of magnitude "
                          "1000000100 m, over the limit of 1e+09 m",
                          "surfaces[0].polygons[1]: has zero area because its outline crosses "
                          "itself (self-intersecting), not a convex polygon",
                          "surfaces[0].polygons[2]: has zero area (its vertices are collinear)"));
}

TEST(ValidateTargets, DefaultTargetsAreValid) {
  EXPECT_THAT(lines(validate_targets(v1::Targets{}, v1::Scene{})), IsEmpty());
}

TEST(ValidateTargets, ReportsEveryProblem) {
  const v1::Scene scene = parse(R"({
    "surfaces": [{"id": "floor", "polygons": [{"vertices": [{}, {"x": 1}, {"y": 1}]}]}],
    "points": [{"id": "p", "normal": {"z": 1}}]})");
  v1::Targets targets;
  targets.set_max_width_lux(-1);
  targets.set_max_relative_width(1.5);
  targets.set_criterion(static_cast<v1::Criterion>(42));
  targets.set_scheme(static_cast<v1::Scheme>(7));
  targets.mutable_budget()->set_max_elements(-1);
  targets.mutable_budget()->set_max_seconds(std::nan(""));
  targets.mutable_budget()->set_max_memory_bytes(-8);
  targets.mutable_outputs()->add_surfaces("floor");
  targets.mutable_outputs()->add_points("p");
  targets.mutable_outputs()->add_points("nope");
  targets.mutable_outputs()->add_grids("p");
  EXPECT_THAT(
      lines(validate_targets(targets, scene)),
      ElementsAre("max_width_lux: -1 is not positive, must be > 0",
                  "max_relative_width: 1.5 is outside (0, 1]",
                  "criterion: 42 is not a valid criterion", "scheme: 7 is not a valid scheme",
                  "budget.max_elements: -1 is negative, must be >= 0 (0 means the default)",
                  "budget.max_seconds: NaN is not a finite number",
                  "budget.max_memory_bytes: -8 is negative, must be >= 0 (0 means the default)",
                  "outputs.points[1]: \"nope\" is not the id of a calculation point of the scene",
                  "outputs.grids[0]: \"p\" is not the id of a calculation grid of the scene"));
}

TEST(ValidateTargets, ZeroWidthIsInvalidAndOneIsTheLargestRelativeWidth) {
  v1::Targets targets;
  targets.set_max_width_lux(0);
  targets.set_max_relative_width(1);
  EXPECT_THAT(lines(validate_targets(targets, v1::Scene{})),
              ElementsAre("max_width_lux: 0 is not positive, must be > 0"));
}

}  // namespace
}  // namespace luxbound::api

namespace luxbound::api {
namespace {

const char* const kGoodIes =
    "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 1\n0 45 90\n0\n100 80 0\n";

TEST(ValidateScene, LuminaireProblemsHaveTheirFieldPaths) {
  v1::Scene scene;
  auto* good = scene.add_luminaires();
  good->set_id("good");
  good->set_ies(kGoodIes);
  auto* bad_file = scene.add_luminaires();
  bad_file->set_id("bad-file");
  bad_file->set_ies(std::string(kGoodIes).replace(std::string(kGoodIes).find("0 45 90"), 7, "0 45"));
  auto* placement = scene.add_luminaires();
  placement->set_id("good");
  placement->set_ldt("x");
  placement->mutable_aim()->set_x(1);
  placement->mutable_c0()->set_x(-2);
  placement->set_multiplier(-1);
  placement->set_model(v1::Luminaire::MODEL_AREA);
  auto* none = scene.add_luminaires();
  none->set_id("none");
  auto* path = scene.add_luminaires();
  path->set_id("path");
  path->set_ies_file("a.ies");
  scene.set_maintenance_factor(1.5);
  EXPECT_THAT(
      lines(validate_scene(scene)),
      ElementsAre(
          "luminaires[1].ies: line 5: expected 3 vertical angles, found 2",
          "luminaires[2].id: \"good\" is also the id of luminaires[0]",
          "luminaires[2].ldt: line 1: the file ends before line 2",
          "luminaires[2].c0: is parallel to aim: the C0 plane must be off the nadir axis",
          "luminaires[2].multiplier: -1 is negative, must be > 0 (0 means 1)",
          "luminaires[3]: has no photometry: set ies or ldt (in scene files also ies_file or "
          "ldt_file)",
          "luminaires[4].ies_file: is a file path, which only the luxbound command line reads: "
          "send the file's text in ies",
          "maintenance_factor: 1.5 is outside (0, 1] (0 means 1)"));
}

// MODEL_AREA takes the file's flat opening; a file without one, or with a shape that is not
// flat, is refused at the model with what the file says.
TEST(ValidateScene, AreaModelNeedsAFlatOpeningOfNonZeroArea) {
  auto with_opening = [](const std::string& dims) {
    return absl::StrCat("IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 ", dims,
                        "\n1 1 1\n0 45 90\n0\n100 80 0\n");
  };
  v1::Scene scene;
  int n = 0;
  for (const std::string dims : {"0.6 0.6 0", "-0.2 0 0", "0 0 0", "-0.2 0 0.1", "0.5 0 0"}) {
    auto* l = scene.add_luminaires();
    l->set_id(absl::StrCat("area", n++));
    l->set_ies(with_opening(dims));
    l->set_model(v1::Luminaire::MODEL_AREA);
  }
  auto* point = scene.add_luminaires();
  point->set_id("point");
  point->set_ies(kGoodIes);  // 0 0 0: no opening, which POINT does not need
  point->set_model(v1::Luminaire::MODEL_POINT);
  EXPECT_THAT(
      lines(validate_scene(scene)),
      ElementsAre("luminaires[2].model: MODEL_AREA needs a luminous opening, but the file's "
                  "luminous opening (width, length, height) is a point (width, length and "
                  "height 0): use MODEL_POINT",
                  "luminaires[3].model: MODEL_AREA supports flat rectangles and disks only; the "
                  "file's luminous opening (width, length, height) is width -0.2 m, length 0 m, "
                  "height 0.1 m: not flat (height is not 0): use MODEL_POINT",
                  "luminaires[4].model: MODEL_AREA needs a luminous opening, but the file's "
                  "luminous opening (width, length, height) is width 0.5 m, length 0 m, height "
                  "0 m: zero area: use MODEL_POINT"));
}

}  // namespace
}  // namespace luxbound::api

namespace luxbound::api {
namespace {

TEST(ValidateScene, FluxOverrideProblemsHaveTheirFieldPaths) {
  const char* const ies =
      "IESNA:LM-63-2002\nTILT=NONE\n1 -1 1 3 1 1 2 0 0 0\n1 1 1\n0 45 90\n0\n100 80 0\n";
  const char* const dark =
      "IESNA:LM-63-2002\nTILT=NONE\n1 -1 1 3 1 1 2 0 0 0\n1 1 1\n0 45 90\n0\n0 0 0\n";
  v1::Scene scene;
  for (double flux : {-1.0, std::nan(""), 2e9, 5000.0}) {
    v1::Luminaire* l = scene.add_luminaires();
    l->set_id("l" + std::to_string(scene.luminaires_size()));
    l->set_ies(ies);
    l->set_flux_lm(flux);
  }
  v1::Luminaire* off = scene.add_luminaires();
  off->set_id("dark");
  off->set_ies(dark);
  off->set_flux_lm(1000);
  EXPECT_THAT(lines(validate_scene(scene)),
              ElementsAre("luminaires[0].flux_lm: -1 is outside [0, 1e+09] (0 keeps the file's)",
                          "luminaires[1].flux_lm: NaN is not a finite number",
                          "luminaires[2].flux_lm: 2e+09 is outside [0, 1e+09] (0 keeps the file's)",
                          "luminaires[4].flux_lm: the file emits no flux, so it cannot be scaled "
                          "to a flux"));
}

}  // namespace
}  // namespace luxbound::api

// Scene files in and results out: protobuf's JSON mapping, both name styles, strictness.
#include "server/api/scene_json.h"

#include <gmock/gmock.h>
#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "support/proto_values.h"

namespace luxbound::api {
namespace {

using google::protobuf::util::MessageDifferencer;
using ::testing::HasSubstr;
using testing::proto_range;
using ::testing::StartsWith;

const std::string kCornell = LUXBOUND_SHARED_DIR "/scenes/cornell/scene.json";

TEST(SceneFromFile, LoadsTheCornellReferenceScene) {
  const absl::StatusOr<v1::Scene> scene = scene_from_file(kCornell);
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_EQ(scene->name(), "cornell-box-grey");
  EXPECT_EQ(scene->surfaces_size(), 17);
  EXPECT_EQ(scene->points_size(), 73);
  EXPECT_EQ(scene->grids_size(), 0);
  EXPECT_EQ(scene->surfaces(6).id(), "light");
  EXPECT_EQ(scene->surfaces(6).exitance_lm_per_m2(), 50000.0);
}

TEST(SceneFromFile, MissingFileIsNotFoundAndNamesThePath) {
  const absl::StatusOr<v1::Scene> scene = scene_from_file("/nonexistent/scene.json");
  EXPECT_EQ(scene.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(scene.status().message()), StartsWith("/nonexistent/scene.json: "));
}

TEST(SceneFromFile, BadContentIsInvalidArgumentAndNamesThePath) {
  const std::string path = ::testing::TempDir() + "/scene_json_test_bad.json";
  std::ofstream(path) << R"({"surfaces": [{"id": "a", "colour": "red"}]})";
  const absl::StatusOr<v1::Scene> scene = scene_from_file(path);
  EXPECT_EQ(scene.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(scene.status().message()), StartsWith(path + ": "));
  EXPECT_THAT(std::string(scene.status().message()), HasSubstr("colour"));
}

TEST(SceneFromJson, SnakeCaseAndLowerCamelCaseGiveTheSameScene) {
  const absl::StatusOr<v1::Scene> snake = scene_from_json(R"({
    "surfaces": [{"id": "lamp", "exitance_lm_per_m2": 1000, "role": "ROLE_NORMAL",
                  "mesh": {"vertices": [{"x": 0}, {"x": 1}, {"y": 1}], "indices": [0, 1, 2],
                           "face_size": 3}}],
    "grids": [{"id": "g", "edge_u": {"x": 1}, "edge_v": {"y": 1}, "count_u": 2, "count_v": 3,
               "normal": {"z": 1}}]})");
  const absl::StatusOr<v1::Scene> camel = scene_from_json(R"({
    "surfaces": [{"id": "lamp", "exitanceLmPerM2": 1000, "role": "ROLE_NORMAL",
                  "mesh": {"vertices": [{"x": 0}, {"x": 1}, {"y": 1}], "indices": [0, 1, 2],
                           "faceSize": 3}}],
    "grids": [{"id": "g", "edgeU": {"x": 1}, "edgeV": {"y": 1}, "countU": 2, "countV": 3,
               "normal": {"z": 1}}]})");
  ASSERT_TRUE(snake.ok()) << snake.status();
  ASSERT_TRUE(camel.ok()) << camel.status();
  EXPECT_TRUE(MessageDifferencer::Equals(*snake, *camel));
  EXPECT_EQ(snake->surfaces(0).exitance_lm_per_m2(), 1000);
  EXPECT_EQ(snake->surfaces(0).mesh().face_size(), 3u);
  EXPECT_EQ(snake->grids(0).count_v(), 3u);
}

TEST(SceneFromJson, UnknownFieldIsAnErrorNamingTheField) {
  const absl::StatusOr<v1::Scene> top = scene_from_json(R"({"name": "x", "lights": []})");
  EXPECT_EQ(top.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(top.status().message()), HasSubstr("lights"));

  const absl::StatusOr<v1::Scene> nested =
      scene_from_json(R"({"surfaces": [{"id": "a"}, {"id": "b", "mesh": {"faces": 2}}]})");
  EXPECT_EQ(nested.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(nested.status().message()), HasSubstr("surfaces[1].mesh"));
  EXPECT_THAT(std::string(nested.status().message()), HasSubstr("faces"));
}

TEST(SceneFromJson, MalformedJsonAndWrongTypesAreInvalidArgument) {
  EXPECT_EQ(scene_from_json(R"({"name": "x")").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(scene_from_json("").status().code(), absl::StatusCode::kInvalidArgument);
  const absl::StatusOr<v1::Scene> negative = scene_from_json(R"({"grids": [{"count_u": -1}]})");
  EXPECT_EQ(negative.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(negative.status().message()), HasSubstr("grids[0].count_u"));
  EXPECT_EQ(scene_from_json(R"({"surfaces": [{"role": "ROLE_LAMP"}]})").status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(SceneFromJson, AUtf8ByteOrderMarkIsSkipped) {
  const absl::StatusOr<v1::Scene> scene = scene_from_json("\xEF\xBB\xBF{\"name\": \"bom\"}");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_EQ(scene->name(), "bom");
  // Only one, and only at the start.
  EXPECT_FALSE(scene_from_json("\xEF\xBB\xBF\xEF\xBB\xBF{}").ok());
  EXPECT_FALSE(scene_from_json("{\"name\": \"x\"}\xEF\xBB\xBF").ok());
}

TEST(SceneFromFile, AFileStartingWithAByteOrderMarkIsRead) {
  const std::string path = ::testing::TempDir() + "scene_json_test_bom.json";
  std::ofstream(path, std::ios::binary) << "\xEF\xBB\xBF{\"name\": \"bom\"}\n";
  const absl::StatusOr<v1::Scene> scene = scene_from_file(path);
  std::remove(path.c_str());
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_EQ(scene->name(), "bom");
}

// protobuf's parser counts the elements of a nested array in the outer array's index: an
// array at vertices[0] with 3 numbers was reported at vertices[2].
TEST(SceneFromJson, AnArrayInPlaceOfAVertexIsReportedAtItsIndex) {
  const absl::StatusOr<v1::Scene> first = scene_from_json(
      R"({"surfaces": [{"polygons": [{"vertices": [[0, 0, 0], {"x": 1}, {"y": 1}]}]}]})");
  EXPECT_EQ(first.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(first.status().message()),
              HasSubstr("surfaces[0].polygons[0].vertices[0]"));
  const absl::StatusOr<v1::Scene> second = scene_from_json(
      R"({"surfaces": [{"polygons": [{"vertices": [{}, [1, 0, 0, 5], {"y": 1}]}]}]})");
  EXPECT_THAT(std::string(second.status().message()),
              HasSubstr("surfaces[0].polygons[0].vertices[1]"));
}

TEST(ResultToJson, RoundTripsAndPrintsProtoNamesAndZeros) {
  v1::SolveResult result;
  v1::PointResult* point = result.add_points();
  point->set_id("desk");
  *point->mutable_illuminance_lux() = proto_range(512, 538.25, 525);
  point->set_target_met(true);
  point->set_guaranteed(true);
  v1::GridResult* grid = result.add_grids();
  grid->set_id("floor_grid");
  *grid->add_cells() = proto_range(0, 1e-3, 5e-4);
  *grid->add_cells() = proto_range(100, 110, 105);
  *grid->mutable_e_min_lux() = proto_range(0, 1e-3, 5e-4);
  *grid->mutable_uniformity() = proto_range(0, 1e-5, 0);
  v1::SurfaceResult* surface = result.add_surfaces();
  surface->set_id("floor");
  surface->set_area_m2(0.3025);
  *surface->mutable_e_avg_lux() = proto_range(200, 230, 215);
  result.mutable_stats()->set_elements(1234);
  result.mutable_stats()->set_seconds_total(1.5);
  result.set_all_targets_met(false);

  const std::string json = result_to_json(result);
  EXPECT_THAT(json, HasSubstr("\"illuminance_lux\""));
  EXPECT_THAT(json, HasSubstr("\"e_min_lux\""));
  EXPECT_THAT(json, HasSubstr("\"all_targets_met\": false"));
  EXPECT_THAT(json, HasSubstr("\"target_met\": false"));   // the grid's, a default value
  EXPECT_THAT(json, HasSubstr("\"shadow_rays\": \"0\""));  // int64 is a string in proto3 JSON
  EXPECT_THAT(json, HasSubstr("\n"));

  v1::SolveResult back;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(json, &back).ok());
  EXPECT_TRUE(MessageDifferencer::Equals(result, back)) << json;
}

TEST(SceneToJson, WritesASceneFileThatReadsBackEqual) {
  const absl::StatusOr<v1::Scene> scene = scene_from_file(kCornell);
  ASSERT_TRUE(scene.ok()) << scene.status();
  const std::string json = scene_to_json(*scene);
  EXPECT_THAT(json, HasSubstr("\"exitance_lm_per_m2\""));          // proto names
  EXPECT_THAT(json, HasSubstr("\"role\": \"ROLE_UNSPECIFIED\""));  // defaults printed
  const absl::StatusOr<v1::Scene> back = scene_from_json(json);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_TRUE(MessageDifferencer::Equals(*scene, *back));
}

}  // namespace
}  // namespace luxbound::api

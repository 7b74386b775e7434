// Tests of client/json_shape: values of the wrong kind, named at their own path.
#include "server/api/json_shape.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "luxbound/v1/scene.pb.h"

namespace luxbound::api {
namespace {

using ::testing::Optional;

std::optional<std::string> problem(const std::string& json) {
  return json_shape_problem(json, *v1::Scene::descriptor());
}

TEST(JsonShapeProblem, FittingShapesHaveNone) {
  EXPECT_EQ(problem(R"({"name": "x", "surfaces": [{"id": "a", "polygons": [
      {"vertices": [{"x": 1}, {}, null]}]}], "points": null, "unknown": [[1]]})"),
            std::nullopt);
  EXPECT_EQ(problem(R"({"name": 5})"), std::nullopt);  // a scalar of the wrong type: protobuf's
}

TEST(JsonShapeProblem, NamesTheFieldOfAValueOfTheWrongKind) {
  EXPECT_THAT(problem(R"({"surfaces": [{"polygons": [{"vertices": [[0, 0, 0], {"x": 1}]}]}]})"),
              Optional(std::string("surfaces[0].polygons[0].vertices[0]: is an array, but a "
                                   "luxbound.v1.Vec3 is a JSON object")));
  EXPECT_THAT(problem(R"({"surfaces": {"id": "a"}})"),
              Optional(std::string("surfaces: is an object, but the field is a list (a JSON "
                                   "array)")));
  EXPECT_THAT(problem(R"({"points": [{"id": "p", "position": 3}]})"),
              Optional(std::string("points[0].position: is a number, but a luxbound.v1.Vec3 is "
                                   "a JSON object")));
  EXPECT_THAT(problem(R"({"grids": [{"countU": [1, 2]}]})"),  // lowerCamelCase names too
              Optional(std::string("grids[0].count_u: is an array, but the field holds a single "
                                   "value")));
}

TEST(JsonShapeProblem, TheFirstInDocumentOrder) {
  EXPECT_THAT(problem(R"({"surfaces": 1, "name": [], "grids": 2})"),
              Optional(std::string("surfaces: is a number, but the field is a list (a JSON "
                                   "array)")));
}

TEST(JsonShapeProblem, MalformedOrDeeplyNestedJsonIsLeftToProtobuf) {
  EXPECT_EQ(problem(R"({"surfaces": [)"), std::nullopt);
  EXPECT_EQ(problem("[]"), std::nullopt);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(problem(R"({"surfaces": )" + deep + "}"), std::nullopt);
}

}  // namespace
}  // namespace luxbound::api

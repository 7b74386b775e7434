// The piecewise JSON printer against protobuf's own: the same bytes for every chunk size, on
// scenes, results and messages that use every kind of field.
#include "server/api/json_stream.h"

#include <google/protobuf/descriptor.pb.h>
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "server/api/demo_scene.h"
#include "server/api/scene_json.h"
#include "support/proto_values.h"

namespace luxbound::api {
namespace {

namespace pb = google::protobuf;
using testing::proto_range;
using testing::proto_vec3;

const std::string kCornell = LUXBOUND_SHARED_DIR "/scenes/cornell/scene.json";

std::string protobuf_json(const pb::Message& m) {
  pb::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  std::string json;
  EXPECT_TRUE(pb::util::MessageToJsonString(m, &json, options).ok());
  return json;
}

// The same bytes as protobuf for chunks of 1 (everything in pieces) up to whole.
void expect_same_json(const pb::Message& m) {
  const std::string expected = protobuf_json(m);
  for (int chunk : {1, 2, 3, 7, 256, 1 << 30}) {
    std::ostringstream out;
    ASSERT_TRUE(write_message_json(m, out, chunk).ok()) << "chunk " << chunk;
    ASSERT_EQ(out.str(), expected) << m.GetDescriptor()->full_name() << ", chunk " << chunk;
  }
}

TEST(WriteMessageJson, SameBytesAsProtobufForTheDemoAndCornellScenes) {
  expect_same_json(demo_office_scene());
  const absl::StatusOr<v1::Scene> cornell = scene_from_file(kCornell);
  ASSERT_TRUE(cornell.ok()) << cornell.status();
  expect_same_json(*cornell);
}

TEST(WriteMessageJson, SameBytesForALongMeshBesidePolygons) {
  v1::Scene scene;
  scene.set_name("mesh \"quoted\"\n and escaped \xC3\xA9");
  v1::Surface* s = scene.add_surfaces();
  s->set_id("ball");
  s->set_reflectance(0.25);
  v1::Mesh* mesh = s->mutable_mesh();
  for (int i = 0; i < 40; ++i) *mesh->add_vertices() = proto_vec3(i, 0.5 * i, i == 3 ? 0 : -1e-300);
  for (int i = 0; i + 2 < 40; ++i) {
    mesh->add_indices(static_cast<uint32_t>(i));
    mesh->add_indices(static_cast<uint32_t>(i + 1));
    mesh->add_indices(static_cast<uint32_t>(i + 2));
  }
  for (int p = 0; p < 9; ++p) {
    v1::Polygon* polygon = s->add_polygons();
    for (int k = 0; k < 3 + p % 2; ++k) *polygon->add_vertices() = proto_vec3(p, k, 0);
  }
  s->add_polygons();  // an empty one: printed as {"vertices": []}
  scene.add_surfaces()->set_id("empty");
  expect_same_json(scene);
}

TEST(WriteMessageJson, SameBytesForAResultWithEveryKindOfOutput) {
  v1::SolveResult result;
  for (int i = 0; i < 12; ++i) {
    v1::PointResult* point = result.add_points();
    point->set_id("p" + std::to_string(i));
    *point->mutable_illuminance_lux() = proto_range(i, i + 0.5, i + 0.25);
    point->set_target_met(i % 3 == 0);
  }
  v1::GridResult* grid = result.add_grids();
  grid->set_id("work_plane");
  for (int i = 0; i < 30; ++i) *grid->add_cells() = proto_range(100 + i, 110 + i, 105 + i);
  *grid->mutable_uniformity() = proto_range(0.5, 0.7, 0.6);
  result.add_grids()->set_id("no cells");
  result.add_surfaces()->set_id("floor");
  result.mutable_stats()->set_shadow_rays(int64_t{1} << 40);
  result.add_luminaires()->set_id("panel");
  result.set_maintenance_factor(0.8);
  expect_same_json(result);
  expect_same_json(v1::SolveResult());
}

// proto2 presence, nested enums, repeated strings and bools, maps' absence: descriptor.proto's
// own description, and well-known types, which protobuf prints whole in their own forms.
TEST(WriteMessageJson, SameBytesForDescriptorsAndWellKnownTypes) {
  pb::FileDescriptorProto file;
  pb::FileDescriptorProto::descriptor()->file()->CopyTo(&file);
  expect_same_json(file);
  v1::Scene::descriptor()->file()->CopyTo(&file);
  expect_same_json(file);

  pb::Struct s;
  pb::ListValue* list = (*s.mutable_fields())["values"].mutable_list_value();
  for (int i = 0; i < 20; ++i) list->add_values()->set_number_value(i);
  (*s.mutable_fields())["name"].set_string_value("x");
  expect_same_json(s);
}

TEST(WriteMessageJson, AFailedStreamIsDataLoss) {
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  EXPECT_EQ(write_message_json(demo_office_scene(), out, 2).code(), absl::StatusCode::kDataLoss);
}

}  // namespace
}  // namespace luxbound::api

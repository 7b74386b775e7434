// The built-in demo office: valid, the promised geometry, and the same as scenes/demo-office.json.
#include "server/api/demo_scene.h"

#include <gmock/gmock.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "luxbound/vec3.h"
#include "server/api/scene_conversion.h"
#include "server/api/scene_json.h"
#include "server/api/scene_validation.h"

namespace luxbound::api {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::SizeIs;

const Vec3 kRoomCentre = {3, 2, 1.5};

// The mean of the vertices (inside a convex polygon).
Vec3 centre(const ConvexPolygon& p) {
  Vec3 sum{0, 0, 0};
  for (const Vec3& v : p.vertices) sum += v;
  return sum / static_cast<double>(p.vertices.size());
}

const Surface* find_surface(const Scene& scene, const std::string& id) {
  for (const Surface& s : scene.surfaces) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

TEST(DemoOfficeScene, ValidatesWithoutViolations) {
  EXPECT_THAT(validate_scene(demo_office_scene()), IsEmpty());
}

TEST(DemoOfficeScene, HasSixPhotometricPanelsATaskAreaAndItsBand) {
  const v1::Scene scene = demo_office_scene();
  for (const v1::Surface& s : scene.surfaces()) EXPECT_EQ(s.exitance_lm_per_m2(), 0) << s.id();
  ASSERT_EQ(scene.luminaires_size(), 6);
  std::ifstream file(LUXBOUND_SOURCE_DIR "/scenes/luminaires/recessed-panel.ies", std::ios::binary);
  const std::string ies((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(ies.empty());
  for (const v1::Luminaire& l : scene.luminaires()) {
    EXPECT_EQ(l.ies(), ies) << l.id() << ": not the file byte for byte";
    EXPECT_EQ(l.flux_lm(), 4000) << l.id();
    EXPECT_EQ(l.position().z(), 2.99) << l.id();
    EXPECT_FALSE(l.has_aim()) << l.id();  // the default: straight down
  }
  EXPECT_EQ(scene.maintenance_factor(), 0.8);
  ASSERT_EQ(scene.grids_size(), 5);
  const v1::CalculationGrid& grid = scene.grids(0);
  EXPECT_EQ(grid.id(), kDemoWorkplaneId);
  EXPECT_EQ(grid.count_u() * grid.count_v(), 84u);
  EXPECT_EQ(grid.origin().z(), 0.8);
  EXPECT_EQ(grid.normal().z(), 1);
  EXPECT_EQ(scene.points_size(), 0);
  // The band fills the 0.5 m margin: its strips and the task area tile the room's plan.
  double area = 0;
  for (const v1::CalculationGrid& g : scene.grids()) {
    area += std::abs(g.edge_u().x() * g.edge_v().y() - g.edge_u().y() * g.edge_v().x());
    EXPECT_EQ(g.origin().z(), 0.8) << g.id();
  }
  EXPECT_NEAR(area, 6 * 4, 1e-12);
  const v1::LightingRequirements& req = scene.requirements();
  EXPECT_THAT(req.task_grid_ids(), ElementsAre("workplane"));
  EXPECT_THAT(req.surrounding_grid_ids(),
              ElementsAre("band_south", "band_north", "band_west", "band_east"));
  EXPECT_THAT(req.wall_surface_ids(),
              ElementsAre("wall_south", "wall_north", "wall_west", "wall_east"));
  EXPECT_THAT(req.ceiling_surface_ids(), ElementsAre("ceiling"));
}

TEST(DemoOfficeScene, RoomSidesFaceInward) {
  const absl::StatusOr<Scene> scene = to_engine_scene(demo_office_scene());
  ASSERT_TRUE(scene.ok()) << scene.status();
  double room_area = 0;
  for (const char* id :
       {"floor", "ceiling", "wall_south", "wall_north", "wall_west", "wall_east"}) {
    const Surface* s = find_surface(*scene, id);
    ASSERT_NE(s, nullptr) << id;
    ASSERT_THAT(s->polygons, SizeIs(1)) << id;
    const ConvexPolygon& p = s->polygons[0];
    EXPECT_GT(dot(kRoomCentre - centre(p), p.normal), 0) << id << " faces out of the room";
    room_area += p.area;
  }
  EXPECT_NEAR(room_area, 2 * (6 * 4 + 6 * 3 + 4 * 3), 1e-12);
  EXPECT_EQ(find_surface(*scene, "floor")->reflectance, 0.2);
  EXPECT_EQ(find_surface(*scene, "wall_east")->reflectance, 0.5);
  EXPECT_EQ(find_surface(*scene, "ceiling")->reflectance, 0.7);
}

TEST(DemoOfficeScene, DeskTopFacesUpAndItsUndersideDown) {
  const absl::StatusOr<Scene> scene = to_engine_scene(demo_office_scene());
  ASSERT_TRUE(scene.ok()) << scene.status();
  const Surface* top = find_surface(*scene, "desk_top");
  const Surface* under = find_surface(*scene, "desk_underside");
  ASSERT_NE(top, nullptr);
  ASSERT_NE(under, nullptr);
  EXPECT_EQ(top->reflectance, 0.4);
  EXPECT_EQ(under->reflectance, 0.4);
  EXPECT_NEAR(top->polygons[0].area, 1.6 * 0.8, 1e-12);
  EXPECT_EQ(top->polygons[0].normal.z, 1);
  EXPECT_EQ(under->polygons[0].normal.z, -1);
  EXPECT_EQ(centre(top->polygons[0]).z, 0.75);
}

TEST(DemoOfficeScene, IsTheSceneOfScenesDemoOfficeJson) {
  const absl::StatusOr<v1::Scene> file =
      scene_from_file(LUXBOUND_SOURCE_DIR "/scenes/demo-office.json");
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(*file, demo_office_scene()))
      << "regenerate with: build/bin/luxbound solve --demo --dump-scene scenes/demo-office.json";
}

}  // namespace
}  // namespace luxbound::api

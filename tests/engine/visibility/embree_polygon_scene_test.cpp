#include "luxbound/embree_polygon_scene.h"

#include <gtest/gtest.h>

#include <limits>
#include <span>
#include <vector>

namespace luxbound {
namespace {

TEST(EmbreePolygonScene, FansEachPolygonAndRemembersWhoseTriangleIsWhose) {
  const std::vector<Vec3> triangle = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<Vec3> pentagon = {{0, 0, 1}, {2, 0, 1}, {3, 1, 1}, {1, 2, 1}, {-1, 1, 1}};
  const std::vector<Vec3> segment = {{0, 0, 2}, {1, 0, 2}};  // no triangle
  const std::vector<std::span<const Vec3>> polygons = {pentagon, segment, triangle};
  absl::StatusOr<EmbreePolygonScene> s = EmbreePolygonScene::build(polygons);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_NE(s->scene(), nullptr);
  EXPECT_EQ(s->triangle_polygon(), (std::vector<int>{0, 0, 0, 2}));
}

TEST(EmbreePolygonScene, AnEmptySceneIsCommittedWithoutTriangles) {
  absl::StatusOr<EmbreePolygonScene> s = EmbreePolygonScene::build({});
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_NE(s->scene(), nullptr);
  EXPECT_TRUE(s->triangle_polygon().empty());
  EXPECT_EQ(EmbreePolygonScene().scene(), nullptr);
}

TEST(EmbreePolygonScene, MovesKeepTheScene) {
  const std::vector<Vec3> triangle = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<std::span<const Vec3>> polygons = {triangle};
  absl::StatusOr<EmbreePolygonScene> built = EmbreePolygonScene::build(polygons);
  ASSERT_TRUE(built.ok()) << built.status();
  RTCSceneTy* const scene = built->scene();
  EmbreePolygonScene moved(std::move(*built));
  EXPECT_EQ(moved.scene(), scene);
  EmbreePolygonScene assigned;
  assigned = std::move(moved);
  EXPECT_EQ(assigned.scene(), scene);
  EXPECT_EQ(assigned.triangle_polygon(), std::vector<int>{0});
}

TEST(EmbreePolygonScene, FloatRangeIsWhatFitsAFloat) {
  EXPECT_TRUE(fits_embree_float(0));
  EXPECT_TRUE(fits_embree_float(-1e38));
  EXPECT_TRUE(fits_embree_float(std::numeric_limits<float>::max()));
  EXPECT_FALSE(fits_embree_float(1e39));
  EXPECT_FALSE(fits_embree_float(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(fits_embree_float(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(to_embree_float(0.5), 0.5f);
}

}  // namespace
}  // namespace luxbound

// AREA's requirements on the opening and its clearance from surfaces in front of it.
#include "src/luminaire/area_opening_check.h"

#include <gtest/gtest.h>

#include "support/polygons.h"

namespace luxbound {
namespace {

Scene panel_beside_a_wall(double gap) {
  Scene s;
  Surface wall;  // the plane x = 0, facing +x
  wall.id = "wall";
  wall.polygons.push_back(testing::polygon({{0, 0, 0}, {0, 4, 0}, {0, 4, 3}, {0, 0, 3}}));
  Surface ceiling;  // z = 3, facing down: in the opening's plane, behind it
  ceiling.id = "ceiling";
  ceiling.polygons.push_back(testing::polygon({{0, 0, 3}, {0, 4, 3}, {4, 4, 3}, {4, 0, 3}}));
  s.surfaces = {wall, ceiling};
  Luminaire l;
  l.id = "panel";
  l.model = LuminaireModel::kArea;
  l.opening = {0.6, 0.6, false};
  l.position = {0.3 + gap, 2, 3};
  s.luminaires.push_back(l);
  return s;
}

TEST(AreaOpeningCheckTest, ZeroSizeOpeningsAreRefusedAtTheModel) {
  Scene s = panel_beside_a_wall(0.1);
  s.luminaires[0].opening = {0.6, 0, false};
  EXPECT_EQ(check_area_opening(s, 0).message(),
            "luminaires[0].model: AREA needs a luminous opening of non-zero area (length 0.6 m, "
            "width 0 m)");
  s.luminaires[0].opening = {0.3, 0, true};  // a disk needs no width
  EXPECT_TRUE(check_area_opening(s, 0).ok());
}

TEST(AreaOpeningCheckTest, AnOpeningTouchingAWallInFrontIsRefusedOneOffItIsNot) {
  EXPECT_EQ(check_area_opening(panel_beside_a_wall(0), 0).message(),
            "luminaires[0].position: the AREA opening comes within 1e-06 m of surfaces[0]."
            "polygons[0] in front of it; move the luminaire off that surface");
  // The ceiling holds the opening but lies behind it: fine, as is a 1 mm gap to the wall.
  EXPECT_TRUE(check_area_opening(panel_beside_a_wall(1e-3), 0).ok());
  // A disk's pieces' tangent polygons reach 2% of its radius beyond it.
  Scene s = panel_beside_a_wall(0);
  s.luminaires[0].opening = {0.6, 0.6, true};
  s.luminaires[0].position.x = 0.3 + 0.005;
  EXPECT_FALSE(check_area_opening(s, 0).ok());
  s.luminaires[0].position.x = 0.3 + 0.02;
  EXPECT_TRUE(check_area_opening(s, 0).ok());
}

}  // namespace
}  // namespace luxbound

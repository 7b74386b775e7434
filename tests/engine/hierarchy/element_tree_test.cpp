#include "src/hierarchy/element_tree.h"

#include <gtest/gtest.h>

namespace luxbound {
namespace {

TEST(ElementTree, SubdivisionPreservesAreaAndOrientation) {
  Scene scene;
  Surface s;
  s.id = "s";
  s.polygons.push_back(
      *make_convex_polygon(std::vector<Vec3>{{0, 0, 0}, {2, 0, 0}, {2.5, 1, 0}, {0, 1.2, 0}}));
  s.polygons.push_back(*make_convex_polygon(std::vector<Vec3>{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}));
  // A hexagon: fanned into four triangles at the root.
  std::vector<Vec3> hex;
  for (int i = 0; i < 6; ++i) hex.push_back({std::cos(i * 1.0472), std::sin(i * 1.0472), 3});
  s.polygons.push_back(*make_convex_polygon(hex));
  s.reflectance = 0.5;
  scene.surfaces.push_back(s);
  ElementTree tree(scene);
  ASSERT_EQ(tree.roots().size(), 6u);
  EXPECT_EQ(tree.polygon_count(), 3);
  double hex_area = 0;
  for (int r : tree.roots())
    if (tree.elements()[r].root_polygon == 2) hex_area += tree.elements()[r].poly.area;
  EXPECT_NEAR(hex_area, s.polygons[2].area, 1e-12);
  for (int r : std::vector<int>(tree.roots().begin(), tree.roots().end())) {
    const double area = tree.elements()[r].poly.area;
    const Vec3 n = tree.elements()[r].poly.normal;
    ASSERT_TRUE(tree.subdivide(r));
    const int first = tree.elements()[r].first_child;
    double sum = 0;
    for (int c = first; c < first + 4; ++c) {
      sum += tree.elements()[c].poly.area;
      EXPECT_NEAR(dot(tree.elements()[c].poly.normal, n), 1, 1e-12);
      EXPECT_EQ(tree.elements()[c].parent, r);
    }
    EXPECT_NEAR(sum, area, 1e-12 * area);
    // A second split of the same element would orphan its children (and their links).
    const size_t count = tree.elements().size();
    EXPECT_FALSE(tree.subdivide(r));
    EXPECT_EQ(tree.elements()[r].first_child, first);
    EXPECT_EQ(tree.elements().size(), count);
  }
}

}  // namespace
}  // namespace luxbound

// The outline a camera draws for a photometric luminaire: its opening's size and shape, in the
// plane perpendicular to aim, counter-clockwise seen from the side it faces.
#include "render/src/luminaire_outline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "luxbound/polygon.h"

namespace luxbound::render {
namespace {

Luminaire aimed(Vec3 aim, Vec3 c0, LuminousArea opening) {
  Luminaire l;
  l.position = {1, 2, 3};
  l.aim = aim;
  l.c0 = c0;
  l.opening = opening;
  return l;
}

void expect_facing(const std::vector<Vec3>& outline, const Vec3& aim, double area) {
  absl::StatusOr<ConvexPolygon> p = make_convex_polygon(outline);
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_NEAR(dot(p->normal, aim / norm(aim)), 1, 1e-12);
  EXPECT_NEAR(p->area, area, 1e-9);
}

TEST(LuminaireOutline, RectangleHasTheOpeningsLengthAlongC0) {
  const Luminaire l = aimed({0, 0, -2}, {0, 1, 0}, {0.6, 0.3, false});
  const std::vector<Vec3> outline = luminaire_outline(l);
  ASSERT_EQ(outline.size(), 4u);
  expect_facing(outline, l.aim, 0.18);
  double extent_y = 0;
  for (const Vec3& v : outline) {
    EXPECT_NEAR(v.z, 3, 1e-15);
    extent_y = std::max(extent_y, std::fabs(v.y - 2));
  }
  EXPECT_NEAR(extent_y, 0.3, 1e-15);  // half the length, along c0 = +y
}

TEST(LuminaireOutline, DiskIsA24GonInscribedInTheCircle) {
  const Luminaire l = aimed({1, 1, 0}, {0, 0, 1}, {0.4, 0.4, true});
  const std::vector<Vec3> outline = luminaire_outline(l);
  ASSERT_EQ(outline.size(), 24u);
  expect_facing(outline, l.aim, 0.5 * 24 * 0.2 * 0.2 * std::sin(2 * M_PI / 24));
  for (const Vec3& v : outline) EXPECT_NEAR(norm(v - l.position), 0.2, 1e-12);
}

TEST(LuminaireOutline, NoOpeningGivesTheMarkerSquare) {
  const Luminaire l = aimed({0, 0, -1}, {1, 0, 0}, {});
  expect_facing(luminaire_outline(l), l.aim, kLuminaireMarkerSide * kLuminaireMarkerSide);
}

}  // namespace
}  // namespace luxbound::render

#include "src/visibility/shaft.h"

#include <gtest/gtest.h>

#include "support/random_geometry.h"
#include "support/segment_blocked.h"

namespace luxbound {
namespace {

const std::vector<Vec3> kFloor{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const std::vector<Vec3> kCeiling{{0, 1, 2}, {1, 1, 2}, {1, 0, 2}, {0, 0, 2}};

TEST(Shaft, KnownCases) {
  const std::vector<Vec3> between{{0.4, 0.4, 1}, {0.6, 0.4, 1}, {0.6, 0.6, 1}, {0.4, 0.6, 1}};
  EXPECT_FALSE(separated_from_shaft(kFloor, kCeiling, between, {0, 0, 1}));
  const std::vector<Vec3> aside{{3, 0, 1}, {4, 0, 1}, {4, 1, 1}, {3, 1, 1}};
  EXPECT_TRUE(separated_from_shaft(kFloor, kCeiling, aside, {0, 0, 1}));
  // A wall through the shared edges touches the shaft only on its boundary.
  const std::vector<Vec3> wall{{0, 0, 0}, {0, 1, 0}, {0, 1, 2}, {0, 0, 2}};
  EXPECT_TRUE(separated_from_shaft(kFloor, kCeiling, wall, {1, 0, 0}));
}

// Never separated when some segment between the two polygons crosses the occluder.
TEST(Shaft, NoFalseNegativesUnderSampling) {
  testing::RandomGeometry rg(5);
  int blocking = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const auto o = make_convex_polygon(rg.convex_polygon(
        {rg.uniform(-1, 2), rg.uniform(-1, 2), rg.uniform(-0.5, 2.5)}, rg.unit_vector(),
        rg.integer(3, 5), rg.log_uniform(0.05, 1.5), rg.uniform(0.2, 1)));
    if (!o.ok()) continue;
    if (!separated_from_shaft(kFloor, kCeiling, o->vertices, o->normal)) continue;
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j)
        for (int k = 0; k <= 8; k += 2)
          for (int l = 0; l <= 8; l += 2) {
            const Vec3 x{i / 8.0, j / 8.0, 0}, y{k / 8.0, l / 8.0, 2};
            ASSERT_FALSE(testing::segment_blocked(x, y, *o)) << trial;
          }
    ++blocking;
  }
  EXPECT_GT(blocking, 500);
}

}  // namespace
}  // namespace luxbound

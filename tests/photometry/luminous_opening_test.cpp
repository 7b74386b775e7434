// The opening's shape from LM-63's sign conventions and EULUMDAT's b1 = 0.
#include "src/luminous_opening.h"

#include <array>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace luxbound::photometry {
namespace {

using ::testing::HasSubstr;

TEST(LuminousOpeningTest, IesRectangle) {
  const LuminousOpening o = classify_ies_opening(0.3, 1.2, 0);
  EXPECT_EQ(o.shape, OpeningShape::kRectangle);
  EXPECT_DOUBLE_EQ(o.width_m, 0.3);
  EXPECT_DOUBLE_EQ(o.length_m, 1.2);
  EXPECT_FALSE(o.circular);
}

TEST(LuminousOpeningTest, IesDiskIn2002And2019Forms) {
  for (double length : {0.0, -0.2}) {
    const LuminousOpening o = classify_ies_opening(-0.2, length, 0);
    EXPECT_EQ(o.shape, OpeningShape::kDisk) << length;
    EXPECT_DOUBLE_EQ(o.width_m, 0.2);
    EXPECT_DOUBLE_EQ(o.length_m, 0.2);
    EXPECT_TRUE(o.circular);
  }
}

TEST(LuminousOpeningTest, IesShapesThatAreNotFlatOrNotADiskAreUnsupported) {
  // Sphere, vertical cylinder, horizontal cylinder, luminous sides, ellipse.
  for (const auto& [w, l, h] : {std::array<double, 3>{-0.2, 0, -0.2},
                                {-0.2, 0, 0.1},
                                {0, 1.2, -0.1},
                                {0.6, 0.6, 0.1},
                                {-0.3, 0.2, 0}}) {
    const LuminousOpening o = classify_ies_opening(w, l, h);
    EXPECT_EQ(o.shape, OpeningShape::kUnsupported) << w << " " << l << " " << h;
    EXPECT_THAT(o.shape_detail, HasSubstr("width"));
  }
  EXPECT_THAT(classify_ies_opening(-0.2, 0, 0.1).shape_detail, HasSubstr("not flat"));
}

TEST(LuminousOpeningTest, IesPointAndZeroAreaHaveNoOpening) {
  EXPECT_EQ(classify_ies_opening(0, 0, 0).shape, OpeningShape::kNone);
  EXPECT_THAT(classify_ies_opening(0, 0, 0).shape_detail, HasSubstr("point"));
  EXPECT_EQ(classify_ies_opening(0.5, 0, 0).shape, OpeningShape::kNone);
  EXPECT_THAT(classify_ies_opening(0.5, 0, 0).shape_detail, HasSubstr("zero area"));
}

TEST(LuminousOpeningTest, Eulumdat) {
  const LuminousOpening r = classify_ldt_opening(1.2, 0.3, 0.01);
  EXPECT_EQ(r.shape, OpeningShape::kRectangle);
  EXPECT_DOUBLE_EQ(r.length_m, 1.2);
  EXPECT_DOUBLE_EQ(r.width_m, 0.3);
  EXPECT_DOUBLE_EQ(r.height_m, 0.01);  // the sides' mean height: the shape stays flat
  const LuminousOpening d = classify_ldt_opening(0.15, 0, 0);
  EXPECT_EQ(d.shape, OpeningShape::kDisk);
  EXPECT_DOUBLE_EQ(d.width_m, 0.15);
  EXPECT_TRUE(d.circular);
  EXPECT_EQ(classify_ldt_opening(0, 0, 0).shape, OpeningShape::kNone);
}

}  // namespace
}  // namespace luxbound::photometry

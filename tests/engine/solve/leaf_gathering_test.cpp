#include "src/solve/leaf_gathering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "luxbound/form_factor.h"

namespace luxbound {
namespace {

// A panel over the middle of a floor: F is concave below it, so links get linear bounds.
Scene panel_over_floor() {
  Scene scene;
  Surface panel;
  panel.id = "panel";
  panel.exitance_lm_per_m2 = 1000;
  panel.polygons.push_back(
      *make_convex_polygon(std::vector<Vec3>{{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}}));
  Surface floor;
  floor.id = "floor";
  floor.polygons.push_back(*make_convex_polygon(
      std::vector<Vec3>{{-0.4, -0.4, 0}, {0.4, -0.4, 0}, {0.4, 0.4, 0}, {-0.4, 0.4, 0}}));
  scene.surfaces = {panel, floor};
  return scene;
}

class LeafGatheringTest : public ::testing::Test {
 protected:
  LeafGatheringTest() : scene_(panel_over_floor()), tree_(scene_), arena_(1) {
    panel_ = tree_.roots()[0];
    floor_ = tree_.roots()[1];
  }

  // A link from the panel to `receiver`, with the linear bounds the solver would keep.
  void link(int receiver) {
    const auto& el = tree_.elements();
    auto b = form_factor_bounds(el[receiver].poly, el[panel_].poly, BoundMethod::kLinear);
    ASSERT_TRUE(b.ok());
    ASSERT_TRUE(b->linear_error.has_value()) << "F should be concave under the panel";
    Link l = Link::between(receiver, panel_);
    l.f_min = b->min;
    l.f_max = b->max;
    l.f_est = (b->min + b->max) / 2;
    l.linear = std::make_unique<const FormFactorBounds>(*b);
    l.linear_lower = true;
    links_into_.resize(el.size());
    links_into_[receiver].push_back(static_cast<int>(links_.size()));
    links_.push_back(std::move(l));
    gathering_.mark_changed(receiver);
  }

  void update() {
    links_into_.resize(tree_.elements().size());
    gathering_.update(tree_, links_, links_into_, arena_);
  }

  // What a gathering built from nothing gives for the same tree and links.
  void expect_same_as_from_scratch() {
    LeafGathering fresh;
    fresh.update(tree_, links_, links_into_, arena_);
    const auto& el = tree_.elements();
    for (int e = 0; e < static_cast<int>(el.size()); ++e) {
      const auto a = gathering_.terms(e), b = fresh.terms(e);
      ASSERT_EQ(a.size(), b.size()) << "element " << e;
      for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].source, b[i].source);
        EXPECT_EQ(a[i].lower, b[i].lower);
        EXPECT_EQ(a[i].upper, b[i].upper);
      }
    }
  }

  Scene scene_;
  ElementTree tree_;
  tbb::task_arena arena_;
  std::vector<Link> links_;
  std::vector<std::vector<int>> links_into_;
  LeafGathering gathering_;
  int panel_ = -1, floor_ = -1;
};

TEST_F(LeafGatheringTest, TermsHoldTheExactFormFactorAtEveryLeafVertex) {
  link(floor_);
  ASSERT_TRUE(tree_.subdivide(floor_));
  for (int c = 0; c < 4; ++c)
    ASSERT_TRUE(tree_.subdivide(tree_.elements()[floor_].first_child + c));
  update();
  const auto& el = tree_.elements();
  int leaves = 0;
  double span_ratio = 0;
  for (int e = 0; e < static_cast<int>(el.size()); ++e) {
    if (!el[e].leaf() || el[e].surface != 1) continue;
    ++leaves;
    ASSERT_EQ(gathering_.terms(e).size(), 1u);
    const GatherTerm& t = gathering_.terms(e)[0];
    for (size_t v = 0; v < el[e].poly.vertices.size(); ++v) {
      const double f = point_form_factor(el[e].poly.vertices[v], el[e].poly.normal, el[panel_].poly,
                                         Derivatives::kNone)
                           .F;
      EXPECT_LE(t.lower[v], f);
      EXPECT_GE(t.upper[v], f);
    }
    // On a leaf a quarter of the receiver's size, the affine bounds span less than the
    // link's constant range (here E_FF is about half of it: 0.87 measured).
    double lowest = 1, highest = 0;
    for (size_t v = 0; v < el[e].poly.vertices.size(); ++v) {
      lowest = std::min<double>(lowest, t.lower[v]);
      highest = std::max<double>(highest, t.upper[v]);
    }
    span_ratio += (highest - lowest) / (links_[0].f_max - links_[0].f_min) / 16;
  }
  std::printf("leaf range / link range: %.3f on average\n", span_ratio);
  EXPECT_LT(span_ratio, 0.95);
  EXPECT_EQ(leaves, 16);
}

// The gathering recomputes only the terms of ancestors whose links changed; whatever the
// order of changes, it must end where a rebuild from nothing does.
TEST_F(LeafGatheringTest, IncrementalUpdatesMatchARebuildFromScratch) {
  link(floor_);
  ASSERT_TRUE(tree_.subdivide(floor_));
  update();
  expect_same_as_from_scratch();
  // A link into an existing leaf: that leaf's own group changes, no other.
  const int child = tree_.elements()[floor_].first_child + 1;
  link(child);
  update();
  EXPECT_EQ(gathering_.terms(child).size(), 2u);
  expect_same_as_from_scratch();
  // New leaves below a leaf with links: all their groups are new.
  ASSERT_TRUE(tree_.subdivide(child));
  update();
  EXPECT_TRUE(gathering_.terms(child).empty()) << "not a leaf any more";
  expect_same_as_from_scratch();
  // A link high up changes under leaves that kept their own links.
  link(floor_);
  update();
  EXPECT_EQ(gathering_.terms(tree_.elements()[child].first_child).size(), 3u);
  expect_same_as_from_scratch();
}

}  // namespace
}  // namespace luxbound

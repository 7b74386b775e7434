// The cluster tree over random and degenerate scenes: every polygon in exactly one leaf, leaves
// of at most a few polygons, children partitioning their parent, and every node's box, normal
// cone, area and radiosity bounds containing what its members have (checked member by member,
// not from the tree's own summaries).
#include "src/hierarchy/cluster_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "support/random_geometry.h"

namespace luxbound {
namespace {

using testing::RandomGeometry;

std::vector<const ConvexPolygon*> pointers(const std::vector<ConvexPolygon>& polygons) {
  std::vector<const ConvexPolygon*> out;
  for (const ConvexPolygon& p : polygons) out.push_back(&p);
  return out;
}

std::vector<ConvexPolygon> random_polygons(RandomGeometry& g, int count, double half) {
  std::vector<ConvexPolygon> out;
  while (static_cast<int>(out.size()) < count) {
    auto p =
        make_convex_polygon(g.convex_polygon(g.point_in_box(half), g.unit_vector(), g.integer(3, 4),
                                             g.log_uniform(0.01, 1), g.uniform(0.3, 1)));
    if (p.ok()) out.push_back(*p);
  }
  return out;
}

// Every structural and containment property, against the members themselves.
void check_tree(const ClusterTree& tree, const std::vector<ConvexPolygon>& polygons) {
  const int n = static_cast<int>(polygons.size());
  ASSERT_FALSE(tree.empty());
  const auto& nodes = tree.nodes();
  EXPECT_EQ(tree.root().begin, 0);
  EXPECT_EQ(tree.root().end, n);
  std::vector<int> leaf_count(n, 0);
  std::vector<int> parents(nodes.size(), 0);
  for (size_t i = 0; i < nodes.size(); ++i) {
    const ClusterNode& node = nodes[i];
    ASSERT_GT(node.size(), 0);
    double area = 0;
    for (int m : tree.members(node)) {
      ASSERT_GE(m, 0);
      ASSERT_LT(m, n);
      area += polygons[m].area;
      for (const Vec3& v : polygons[m].vertices) EXPECT_TRUE(node.box.contains(v)) << i;
      EXPECT_TRUE(node.cone.contains(polygons[m].normal)) << i;
    }
    EXPECT_NEAR(node.area, area, 1e-12 * area);
    if (node.leaf()) {
      EXPECT_LE(node.size(), ClusterTree::kMaxLeafMembers);
      for (int m : tree.members(node)) ++leaf_count[m];
      continue;
    }
    ASSERT_GT(node.first_child, static_cast<int>(i));
    ASSERT_LT(node.first_child + 1, static_cast<int>(nodes.size()));
    const ClusterNode &a = nodes[node.first_child], &b = nodes[node.first_child + 1];
    ++parents[node.first_child];
    ++parents[node.first_child + 1];
    EXPECT_EQ(a.begin, node.begin);
    EXPECT_EQ(a.end, b.begin);
    EXPECT_EQ(b.end, node.end);
  }
  for (int m = 0; m < n; ++m) EXPECT_EQ(leaf_count[m], 1) << "polygon " << m;
  EXPECT_EQ(parents[0], 0);
  for (size_t i = 1; i < nodes.size(); ++i) EXPECT_EQ(parents[i], 1) << i;
}

int depth(const ClusterTree& tree, int node = 0) {
  const ClusterNode& c = tree.nodes()[node];
  if (c.leaf()) return 1;
  return 1 + std::max(depth(tree, c.first_child), depth(tree, c.first_child + 1));
}

TEST(ClusterTree, RandomScenesAtSeveralSizes) {
  RandomGeometry g(5);
  for (int n : {1, 2, 4, 5, 17, 100, 1000, 5000}) {
    SCOPED_TRACE(n);
    const auto polygons = random_polygons(g, n, 10);
    const ClusterTree tree(pointers(polygons));
    check_tree(tree, polygons);
    // Random positions split well: no deeper than a few times log2(n).
    EXPECT_LE(depth(tree), 3 * std::log2(n + 1) + 2);
  }
}

TEST(ClusterTree, OnePolygonIsOneLeaf) {
  RandomGeometry g(1);
  const auto polygons = random_polygons(g, 1, 1);
  const ClusterTree tree(pointers(polygons));
  ASSERT_EQ(tree.nodes().size(), 1u);
  EXPECT_TRUE(tree.root().leaf());
  check_tree(tree, polygons);
}

TEST(ClusterTree, EmptyInputGivesAnEmptyTree) {
  const ClusterTree tree(std::vector<const ConvexPolygon*>{});
  EXPECT_TRUE(tree.empty());
}

TEST(ClusterTree, CoplanarPolygonsWithOneNormal) {
  // A floor of 30 x 30 quads: flat boxes, every normal the same, so every cone is a ray.
  std::vector<ConvexPolygon> polygons;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) {
      auto p = make_convex_polygon(std::vector<Vec3>{{0.1 * i, 0.1 * j, 2},
                                                     {0.1 * i + 0.1, 0.1 * j, 2},
                                                     {0.1 * i + 0.1, 0.1 * j + 0.1, 2},
                                                     {0.1 * i, 0.1 * j + 0.1, 2}});
      ASSERT_TRUE(p.ok());
      polygons.push_back(*p);
    }
  const ClusterTree tree(pointers(polygons));
  check_tree(tree, polygons);
  for (const ClusterNode& node : tree.nodes()) {
    EXPECT_EQ(node.box.lo.z, 2);
    EXPECT_EQ(node.box.hi.z, 2);
    EXPECT_LT(node.cone.half_angle, 1e-8);
    EXPECT_NEAR(node.cone.axis.z, 1, 1e-15);
  }
  EXPECT_LE(depth(tree), 14);
}

TEST(ClusterTree, IdenticalPolygonsStillSplitIntoSmallLeaves) {
  // No plane separates coincident centres: the median split in input order must take over.
  RandomGeometry g(2);
  const auto one = random_polygons(g, 1, 1);
  const std::vector<ConvexPolygon> polygons(50, one[0]);
  const ClusterTree tree(pointers(polygons));
  check_tree(tree, polygons);
  EXPECT_LE(depth(tree), 6);
}

TEST(ClusterTree, OppositeNormalsGiveTheWholeSphere) {
  // A thin slab: top faces up, bottom faces down, at the same place.
  std::vector<ConvexPolygon> polygons;
  for (int i = 0; i < 3; ++i) {
    const double z = 0.001 * i;
    polygons.push_back(*make_convex_polygon(std::vector<Vec3>{{0, 0, z}, {1, 0, z}, {0, 1, z}}));
    polygons.push_back(*make_convex_polygon(std::vector<Vec3>{{0, 0, z}, {0, 1, z}, {1, 0, z}}));
  }
  const ClusterTree tree(pointers(polygons));
  check_tree(tree, polygons);
  EXPECT_EQ(tree.root().cone.half_angle, std::numbers::pi);
}

TEST(ClusterTree, TheSameInputGivesTheSameTree) {
  RandomGeometry g(9);
  const auto polygons = random_polygons(g, 700, 5);
  const ClusterTree a(pointers(polygons)), b(pointers(polygons));
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  for (size_t i = 0; i < a.nodes().size(); ++i) {
    EXPECT_EQ(a.nodes()[i].first_child, b.nodes()[i].first_child);
    EXPECT_EQ(a.nodes()[i].box.lo, b.nodes()[i].box.lo);
    EXPECT_EQ(a.nodes()[i].cone.half_angle, b.nodes()[i].cone.half_angle);
    const auto ma = a.members(a.nodes()[i]), mb = b.members(b.nodes()[i]);
    EXPECT_TRUE(std::equal(ma.begin(), ma.end(), mb.begin(), mb.end()));
  }
}

TEST(ClusterTree, RadiosityBoundsSpanTheMembers) {
  RandomGeometry g(4);
  const auto polygons = random_polygons(g, 300, 5);
  ClusterTree tree(pointers(polygons));
  std::vector<double> lo, hi;
  for (size_t i = 0; i < polygons.size(); ++i) {
    lo.push_back(g.uniform(0, 100));
    hi.push_back(lo.back() + g.uniform(0, 50));
  }
  tree.set_radiosity(lo, hi);
  for (const ClusterNode& node : tree.nodes()) {
    double want_lo = 1e300, want_hi = -1e300;
    for (int m : tree.members(node)) {
      want_lo = std::min(want_lo, lo[m]);
      want_hi = std::max(want_hi, hi[m]);
    }
    EXPECT_EQ(node.b_min, want_lo);
    EXPECT_EQ(node.b_max, want_hi);
  }
}

}  // namespace
}  // namespace luxbound

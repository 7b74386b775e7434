// The budgeted cluster walk from calculation points over random scenes: each member is linked
// one by one, covered by exactly one cluster link, or dropped, and only where its exact form
// factor is 0; the cluster links' bounds add up to at most the share and each one bounds the
// exact sum of its members' form factors.
#include "src/solve/cluster_walk.h"

#include <gtest/gtest.h>

#include <vector>

#include "luxbound/form_factor.h"
#include "src/bounds/cluster_transfer_bound.h"
#include "support/random_geometry.h"

namespace luxbound {
namespace {

using testing::RandomGeometry;

TEST(ClusterWalk, PartitionsTheMembersAndRespectsTheShare) {
  RandomGeometry g(12);
  std::vector<ConvexPolygon> polygons;
  while (polygons.size() < 400) {
    auto p = make_convex_polygon(g.convex_polygon(g.point_in_box(10), g.unit_vector(),
                                                  g.integer(3, 4), g.log_uniform(0.05, 1), 1));
    if (p.ok()) polygons.push_back(*p);
  }
  std::vector<const ConvexPolygon*> pointers;
  for (const ConvexPolygon& p : polygons) pointers.push_back(&p);
  const ClusterTree tree(pointers);
  int clustered = 0, dropped = 0, single = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 x = g.point_in_box(12), n = g.unit_vector();
    const double share = g.log_uniform(1e-3, 0.3);
    const int top = 0;
    const ClusterWalk walk =
        walk_clusters(tree, std::span<const int>(&top, 1), share, [&](const ClusterNode& c) {
          const ClusterTransferBound b = point_cluster_transfer_bound(x, n, SourceCluster::of(c));
          return b.separated ? b.visible : -1.0;
        });
    std::vector<int> seen(polygons.size(), 0);
    for (int m : walk.members) ++seen[m];
    single += static_cast<int>(walk.members.size());
    double sum = 0;
    for (const auto& [node, bound] : walk.clusters) {
      sum += bound;
      double exact = 0;
      for (int m : tree.members(tree.nodes()[node])) {
        ++seen[m];
        ++clustered;
        exact += point_form_factor(x, n, polygons[m], Derivatives::kNone).F;
      }
      EXPECT_GE(bound, exact * (1 - 1e-12)) << trial;
    }
    EXPECT_LE(sum, share * (1 + 1e-12)) << trial;
    for (size_t m = 0; m < polygons.size(); ++m) {
      ASSERT_LE(seen[m], 1) << trial;
      if (seen[m] == 0) {
        ++dropped;
        EXPECT_EQ(point_form_factor(x, n, polygons[m], Derivatives::kNone).F, 0) << trial;
      }
    }
  }
  // Every path was taken.
  EXPECT_GT(clustered, 1000);
  EXPECT_GT(dropped, 1000);
  EXPECT_GT(single, 1000);
}

}  // namespace
}  // namespace luxbound

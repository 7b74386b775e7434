// The occluder hierarchy must never lose an occluder that can block light between a receiver
// and a source: checked against brute force (every polygon's own box) and against points of
// every polygon tested against the shaft's hull (built independently), over random scenes and
// shafts, with coordinates near the origin and far from it.
#include "src/visibility/occluder_bvh.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "src/visibility/shaft.h"
#include "support/polygons.h"
#include "support/random_geometry.h"

namespace luxbound {
namespace {

using testing::RandomGeometry;

struct RandomScene {
  std::vector<ConvexPolygon> polygons;
  std::vector<std::pair<int, const ConvexPolygon*>> items;
};

RandomScene random_scene(RandomGeometry& g, int count, const Vec3& offset, double half = 5) {
  RandomScene s;
  s.polygons.reserve(count);
  while (static_cast<int>(s.polygons.size()) < count) {
    auto p = make_convex_polygon(g.convex_polygon(offset + g.point_in_box(half), g.unit_vector(),
                                                  g.integer(3, 4), g.log_uniform(0.02, 1.5),
                                                  g.uniform(0.3, 1)));
    if (p.ok()) s.polygons.push_back(*p);
  }
  for (size_t i = 0; i < s.polygons.size(); ++i)
    s.items.push_back({static_cast<int>(100 + i), &s.polygons[i]});
  return s;
}

std::vector<Vec3> random_end(RandomGeometry& g, const Vec3& offset, bool point, double half = 5) {
  const Vec3 c = offset + g.point_in_box(half);
  if (point) return {c};
  return g.convex_polygon(c, g.unit_vector(), g.integer(3, 4), g.log_uniform(0.05, 3), 1);
}

Vec3 point_in(RandomGeometry& g, const std::vector<Vec3>& poly) {
  // A random convex combination of the vertices, often on an edge or at a vertex.
  std::vector<double> w(poly.size());
  double sum = 0;
  for (double& x : w) sum += (x = g.chance(0.4) ? 0 : g.uniform(0, 1));
  if (sum == 0) return poly[0];
  Vec3 p;
  for (size_t i = 0; i < poly.size(); ++i) p += poly[i] * (w[i] / sum);
  return p;
}

class OccluderBvhTest : public ::testing::TestWithParam<double> {};

TEST_P(OccluderBvhTest, GathersEveryPolygonWhoseBoxMeetsTheShaft) {
  RandomGeometry g(7);
  const Vec3 offset{GetParam(), -GetParam() / 2, GetParam() / 3};
  for (int round = 0; round < 20; ++round) {
    const RandomScene scene = random_scene(g, g.integer(1, 400), offset);
    const OccluderBvh bvh(scene.items);
    for (int link = 0; link < 50; ++link) {
      const auto a = random_end(g, offset, link % 3 == 0), b = random_end(g, offset, false);
      const ShaftAxes shaft(a, b);
      std::vector<int> gathered;
      int64_t box_tests = 0;
      bvh.gather(shaft, gathered, box_tests);
      std::vector<int> brute;
      for (const auto& [id, poly] : scene.items) {
        Box box;
        for (const Vec3& v : poly->vertices) box.add(v);
        if (!shaft.separates(box)) brute.push_back(id);
      }
      EXPECT_EQ(gathered, brute) << "round " << round << " link " << link;
      EXPECT_GT(box_tests, 0);
      // With a limit: all of them while they are at most that many, else none and false.
      for (size_t limit : {size_t{0}, brute.size() / 2, brute.size(), brute.size() + 1}) {
        std::vector<int> capped{-1};
        int64_t capped_tests = 0;
        const bool whole = bvh.gather(shaft, capped, capped_tests, limit);
        EXPECT_EQ(whole, brute.size() <= limit) << "round " << round << " limit " << limit;
        EXPECT_EQ(capped, whole ? brute : std::vector<int>{}) << "round " << round;
        EXPECT_LE(capped_tests, box_tests);
      }
    }
  }
}

// The convex hull of two polygons (or a point and a polygon) as inward half-spaces, found by
// brute force over every plane through three of their vertices: an independent reference.
struct Hull {
  std::vector<std::pair<Vec3, double>> planes;  // n.p >= d inside
  bool contains_strictly(const Vec3& p, double margin) const {
    for (const auto& [n, d] : planes)
      if (!(dot(n, p) > d + margin)) return false;
    return !planes.empty();
  }
};

Hull hull_of(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  std::vector<Vec3> pts = a;
  pts.insert(pts.end(), b.begin(), b.end());
  Hull h;
  const size_t n = pts.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (size_t k = j + 1; k < n; ++k) {
        Vec3 normal = cross(pts[j] - pts[i], pts[k] - pts[i]);
        const double len = norm(normal);
        if (!(len > 1e-12)) continue;
        normal = normal / len;
        double lo = 0, hi = 0;
        for (const Vec3& q : pts) {
          const double s = dot(normal, q - pts[i]);
          lo = std::min(lo, s);
          hi = std::max(hi, s);
        }
        if (lo > -1e-9) h.planes.push_back({normal, dot(normal, pts[i])});
        if (hi < 1e-9) h.planes.push_back({-normal, -dot(normal, pts[i])});
      }
  return h;
}

TEST_P(OccluderBvhTest, NoPolygonThatEntersTheShaftIsLeftOut) {
  RandomGeometry g(11);
  const Vec3 offset{GetParam(), GetParam() / 7, -GetParam()};
  int entering = 0, culled_by_boxes = 0, exact_kept = 0;
  for (int round = 0; round < 6; ++round) {
    const RandomScene scene = random_scene(g, 200, offset, 3);
    const OccluderBvh bvh(scene.items);
    for (int link = 0; link < 30; ++link) {
      const auto a = random_end(g, offset, link % 4 == 0, 3), b = random_end(g, offset, false, 3);
      const Hull hull = hull_of(a, b);
      if (hull.planes.empty()) continue;  // flat: nothing can enter it
      std::vector<int> gathered;
      int64_t box_tests = 0;
      bvh.gather(ShaftAxes(a, b), gathered, box_tests);
      for (size_t i = 0; i < scene.polygons.size(); ++i) {
        const ConvexPolygon& occ = scene.polygons[i];
        const bool kept = !separated_from_shaft(a, b, occ.vertices, occ.normal);
        exact_kept += kept;
        const bool in = std::binary_search(gathered.begin(), gathered.end(), 100 + int(i));
        int inside = 0;
        for (int k = 0; k < 48; ++k)
          inside += hull.contains_strictly(point_in(g, occ.vertices), 1e-9);
        entering += inside > 0;
        if (in) continue;
        culled_by_boxes += kept;
        ASSERT_EQ(inside, 0) << "round " << round << " link " << link << " polygon " << i;
      }
    }
  }
  // The test has teeth only if many polygons do enter shafts.
  EXPECT_GT(entering, 500);
  std::printf(
      "%d polygons enter their shaft; the exact test keeps %d, of which the boxes cull %d\n",
      entering, exact_kept, culled_by_boxes);
}

INSTANTIATE_TEST_SUITE_P(NearAndFarFromTheOrigin, OccluderBvhTest, ::testing::Values(0.0, 1e5));

TEST(OccluderBvh, SeparatesOnlyBoxesBeyondTheShaft) {
  const std::vector<Vec3> a{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<Vec3> b{{0, 0, 2}, {0, 1, 2}, {1, 1, 2}, {1, 0, 2}};
  const ShaftAxes shaft(a, b);
  EXPECT_FALSE(shaft.separates(Box{{0.4, 0.4, 0.9}, {0.6, 0.6, 1.1}}));  // in the middle
  EXPECT_TRUE(shaft.separates(Box{{1.5, 0, 0}, {2, 1, 2}}));             // beside it
  EXPECT_TRUE(shaft.separates(Box{{0, 0, 2.5}, {1, 1, 3}}));             // behind the source
  // Touching counts as separate, as for polygons (coplanar neighbours block nothing)...
  EXPECT_TRUE(shaft.separates(Box{{1, 0, 0}, {2, 1, 2}}));
  EXPECT_TRUE(shaft.separates(Box{{-1, -1, 0}, {2, 2, 0}}));
  // ... but not a box that reaches into the shaft by more than rounding.
  EXPECT_FALSE(shaft.separates(Box{{1 - 1e-9, 0, 0}, {2, 1, 2}}));
}

TEST(OccluderBvh, EmptyAndSingleOccluder) {
  const OccluderBvh empty({});
  std::vector<int> out{1, 2};
  int64_t tests = 0;
  const std::vector<Vec3> a{{0, 0, 0}}, b{{0, 0, 2}, {0, 1, 2}, {1, 1, 2}, {1, 0, 2}};
  empty.gather(ShaftAxes(a, b), out, tests);
  EXPECT_TRUE(out.empty());
  const ConvexPolygon p =
      testing::polygon({{0.2, 0.2, 1}, {0.4, 0.2, 1}, {0.4, 0.4, 1}, {0.2, 0.4, 1}});
  const OccluderBvh one({{5, &p}});
  one.gather(ShaftAxes(a, b), out, tests);
  EXPECT_EQ(out, std::vector<int>{5});
}

}  // namespace
}  // namespace luxbound

// The cluster transfer bounds against independent references: the exact point form factor to
// every member, summed, at dense sample points over the receiver (points, elements, clusters),
// and a brute-force ray-sampled visible transfer with occluders between the clusters (first
// hits of cosine-distributed rays, traced here, not with the engine's visibility). Also how
// loose the bounds are far away, printed for the record.
#include "src/bounds/cluster_transfer_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "luxbound/form_factor.h"
#include "luxbound/tangent_frame.h"
#include "support/random_geometry.h"

namespace luxbound {
namespace {

using testing::RandomGeometry;

std::vector<const ConvexPolygon*> pointers(const std::vector<ConvexPolygon>& polygons) {
  std::vector<const ConvexPolygon*> out;
  for (const ConvexPolygon& p : polygons) out.push_back(&p);
  return out;
}

enum class Normals { kRandom, kToward, kAway };

// `count` polygons of size up to `half` / 3 centred in the cube of half-size `half` at
// `centre`; normals random, or within about 25 degrees of +/- `toward`.
std::vector<ConvexPolygon> random_cluster(RandomGeometry& g, const Vec3& centre, double half,
                                          int count, Normals normals, const Vec3& toward) {
  std::vector<ConvexPolygon> out;
  while (static_cast<int>(out.size()) < count) {
    Vec3 n = g.unit_vector();
    if (normals != Normals::kRandom) {
      n = toward * (normals == Normals::kToward ? 1.0 : -1.0) + g.unit_vector() * 0.4;
      n = n / norm(n);
    }
    auto p = make_convex_polygon(g.convex_polygon(centre + g.point_in_box(half * 0.6), n,
                                                  g.integer(3, 4), g.uniform(0.05, 0.35) * half,
                                                  g.uniform(0.3, 1)));
    if (p.ok()) out.push_back(*p);
  }
  return out;
}

struct Exact {
  double sum = 0, error = 0;
};

Exact exact_sum(const Vec3& x, const Vec3& n, const std::vector<ConvexPolygon>& members) {
  Exact e;
  for (const ConvexPolygon& m : members) {
    const PointFormFactor f = point_form_factor(x, n, m, Derivatives::kNone);
    e.sum += f.F;
    e.error += f.abs_error;
  }
  return e;
}

// Points of a barycentric grid over each fan triangle: vertices, edges and interior.
std::vector<Vec3> sample_points(const ConvexPolygon& p, int k) {
  std::vector<Vec3> out;
  const auto& v = p.vertices;
  for (size_t t = 1; t + 1 < v.size(); ++t)
    for (int a = 0; a <= k; ++a)
      for (int b = 0; a + b <= k; ++b) {
        const double s = double(a) / k, r = double(b) / k;
        out.push_back(v[0] * (1 - s - r) + v[t] * s + v[t + 1] * r);
      }
  return out;
}

// The distance along the ray to the convex polygon, or +inf; `front` says whether the ray
// meets its emitting side.
double ray_hit(const Vec3& o, const Vec3& w, const ConvexPolygon& p, bool& front) {
  const double denom = dot(p.normal, w);
  if (denom == 0) return 1e300;
  const double t = dot(p.normal, p.vertices[0] - o) / denom;
  if (!(t > 1e-12)) return 1e300;
  const Vec3 q = o + w * t;
  const size_t m = p.vertices.size();
  for (size_t i = 0; i < m; ++i) {
    const Vec3 e = p.vertices[(i + 1) % m] - p.vertices[i];
    if (dot(p.normal, cross(e, q - p.vertices[i])) < 0) return 1e300;
  }
  front = denom < 0;
  return t;
}

struct RayEstimate {
  double value = 0;
  double sigma = 0;  // the unstratified standard error: an upper bound on the stratified one
};

// (1/pi) * integral of cos over the directions whose first hit is a member's front: the
// visible sum of the members' form factors, by k x k stratified cosine-distributed rays.
RayEstimate visible_by_rays(const Vec3& x, const Vec3& n, const std::vector<ConvexPolygon>& members,
                            const std::vector<ConvexPolygon>& occluders, int k) {
  const TangentFrame f = TangentFrame::from_normal(n);
  int hits = 0;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double u1 = (i + 0.5) / k, u2 = (j + 0.5) / k;
      const double r = std::sqrt(u1), phi = 2 * std::numbers::pi * u2;
      const Vec3 w = f.u * (r * std::cos(phi)) + f.v * (r * std::sin(phi)) + n * std::sqrt(1 - u1);
      double best = 1e300;
      bool best_member_front = false;
      for (const ConvexPolygon& m : members) {
        bool front = false;
        const double t = ray_hit(x, w, m, front);
        if (t < best) {
          best = t;
          best_member_front = front;
        }
      }
      for (const ConvexPolygon& o : occluders) {
        bool front = false;
        const double t = ray_hit(x, w, o, front);
        if (t < best) {
          best = t;
          best_member_front = false;
        }
      }
      hits += best_member_front;
    }
  const double count = double(k) * k, p = hits / count;
  return {p, std::sqrt(std::max(p * (1 - p), 1.0 / count) / count)};
}

SourceCluster source_of(const std::vector<ConvexPolygon>& members) {
  const ClusterTree tree(pointers(members));
  return SourceCluster::of(tree.root());
}

// A random pair of clusters a random gap apart (boxes may touch or overlap at small gaps).
struct Pair {
  std::vector<ConvexPolygon> receiver, source;
};
Pair random_pair(RandomGeometry& g) {
  const double half = g.log_uniform(0.1, 2);
  const Vec3 dir = g.unit_vector();
  const double dist = half * (2 + g.log_uniform(0.05, 30));
  const int mode = g.integer(0, 2);
  const Normals rn = mode == 0 ? Normals::kRandom : Normals::kToward;
  const Normals sn = mode == 2 ? Normals::kRandom : Normals::kToward;
  const Vec3 a = g.point_in_box(3), b = a + dir * dist;
  return {random_cluster(g, a, half, g.integer(1, 10), rn, dir),
          random_cluster(g, b, half * g.uniform(0.3, 1.5), g.integer(1, 12), sn, -dir)};
}

TEST(ClusterTransferBound, UnoccludedBoundsHoldForRandomClusterPairs) {
  RandomGeometry g(21);
  int separated = 0, positive = 0, checked = 0;
  double tightest = 1e300;  // the least bound / exact seen: how close the bound comes
  const int pairs = 300;
  for (int trial = 0; trial < pairs; ++trial) {
    const Pair pair = random_pair(g);
    const SourceCluster source = source_of(pair.source);
    const ClusterTree receiver_tree(pointers(pair.receiver));
    const ClusterTransferBound cluster =
        cluster_transfer_bound(ClusterReceiver::cluster(receiver_tree.root()), source);
    if (!cluster.separated) continue;
    ++separated;
    auto check = [&](const Vec3& x, const Vec3& n, double bound, const char* kind) {
      const Exact e = exact_sum(x, n, pair.source);
      ++checked;
      if (e.sum > 1e-9) {
        ++positive;
        tightest = std::min(tightest, bound / e.sum);
      }
      EXPECT_GE(bound, e.sum - e.error) << kind << " trial " << trial;
    };
    for (const ConvexPolygon& r : pair.receiver) {
      const ClusterTransferBound element =
          cluster_transfer_bound(ClusterReceiver::polygon(r), source);
      ASSERT_TRUE(element.separated);  // inside the receiver cluster's box
      EXPECT_LE(element.unoccluded, cluster.unoccluded * (1 + 1e-12));
      for (const Vec3& x : sample_points(r, 6)) {
        check(x, r.normal, cluster.unoccluded, "cluster");
        check(x, r.normal, element.unoccluded, "element");
      }
    }
    for (int i = 0; i < 20; ++i) {
      const Vec3 lo = receiver_tree.root().box.lo, hi = receiver_tree.root().box.hi;
      const Vec3 x{g.uniform(lo.x, hi.x), g.uniform(lo.y, hi.y), g.uniform(lo.z, hi.z)};
      const Vec3 n = g.unit_vector();
      const ClusterTransferBound point = point_cluster_transfer_bound(x, n, source);
      ASSERT_TRUE(point.separated);
      check(x, n, point.unoccluded, "point");
    }
  }
  std::printf("pairs %d, separated %d, sample points %d (F > 0 at %d), least bound/exact %.3f\n",
              pairs, separated, checked, positive, tightest);
  EXPECT_GE(separated, pairs * 8 / 10);
  EXPECT_GE(positive, checked / 3);
}

TEST(ClusterTransferBound, RaySamplerMatchesTheExactFormFactor) {
  // The reference of the visibility tests, checked where it must agree with the kernel: one
  // member, nothing in between.
  RandomGeometry g(5);
  for (int trial = 0; trial < 40; ++trial) {
    const Pair pair = random_pair(g);
    const std::vector<ConvexPolygon> one{pair.source[0]};
    const ConvexPolygon& r = pair.receiver[0];
    const Vec3 x = sample_points(r, 2)[4];
    const RayEstimate rays = visible_by_rays(x, r.normal, one, {}, 128);
    const Exact e = exact_sum(x, r.normal, one);
    EXPECT_NEAR(rays.value, e.sum, 4 * rays.sigma + 1e-4) << trial;
  }
}

// Occluders between the boxes: random polygons around the segment between their centres.
std::vector<ConvexPolygon> occluders_between(RandomGeometry& g, const Box& a, const Box& b,
                                             int count) {
  const Vec3 ca = (a.lo + a.hi) * 0.5, cb = (b.lo + b.hi) * 0.5;
  const double size = 0.25 * norm(cb - ca);
  std::vector<ConvexPolygon> out;
  while (static_cast<int>(out.size()) < count) {
    const Vec3 c = ca + (cb - ca) * g.uniform(0.35, 0.65) + g.point_in_box(size * 0.5);
    auto p = make_convex_polygon(
        g.convex_polygon(c, g.unit_vector(), g.integer(3, 4), g.uniform(0.2, 1) * size, 1));
    if (p.ok()) out.push_back(*p);
  }
  return out;
}

// Parallel plates stacked along `axis`, all facing -axis: a receiver on that side sees the
// front one through the others' solid angle, so their unoccluded sum counts it many times.
std::vector<ConvexPolygon> plate_stack(const Vec3& centre, int plates, double size) {
  std::vector<ConvexPolygon> out;
  for (int i = 0; i < plates; ++i) {
    const double z = centre.z + 0.05 * size * i, h = size / 2;
    out.push_back(*make_convex_polygon(std::vector<Vec3>{{centre.x - h, centre.y - h, z},
                                                         {centre.x - h, centre.y + h, z},
                                                         {centre.x + h, centre.y + h, z},
                                                         {centre.x + h, centre.y - h, z}}));
  }
  return out;
}

TEST(ClusterTransferBound, VisibleBoundsHoldWithOccludersBetween) {
  RandomGeometry g(33);
  int checked = 0, limited = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Pair pair = random_pair(g);
    if (trial % 2) {  // stacked members: the unoccluded sum is far above the visible one
      const ClusterTree t(pointers(pair.receiver));
      const Vec3 c = (t.root().box.lo + t.root().box.hi) * 0.5;
      const double dist = g.uniform(0.5, 3);
      pair.source =
          plate_stack(c + Vec3{g.uniform(-1, 1), g.uniform(-1, 1), dist + 1}, 6, g.uniform(0.5, 3));
    }
    const SourceCluster source = source_of(pair.source);
    const ClusterTree receiver_tree(pointers(pair.receiver));
    const auto occluders = occluders_between(g, receiver_tree.root().box, source.box, 6);
    const ClusterTransferBound cluster =
        cluster_transfer_bound(ClusterReceiver::cluster(receiver_tree.root()), source);
    if (!cluster.separated) continue;
    for (const ConvexPolygon& r : pair.receiver) {
      const Vec3 x = sample_points(r, 2)[g.integer(0, 5)];
      const ClusterTransferBound point = point_cluster_transfer_bound(x, r.normal, source);
      const RayEstimate rays = visible_by_rays(x, r.normal, pair.source, occluders, 128);
      const double slack = 4 * rays.sigma + 1e-4;
      EXPECT_LE(rays.value, point.visible + slack) << trial;
      EXPECT_LE(rays.value, cluster.visible + slack) << trial;
      ++checked;
      limited += point.visible < point.unoccluded;
    }
  }
  std::printf("points %d, of which the solid-angle bound was the narrower at %d\n", checked,
              limited);
  EXPECT_GE(checked, 40);
  EXPECT_GE(limited, 5);  // the solid-angle bound was exercised, not only the area bound
}

TEST(ClusterTransferBound, TheSolidAngleBoundHoldsOnlyWithOcclusion) {
  // Six plates stacked 5 cm apart, 1 m above a floor point, facing it: their unoccluded form
  // factors add up to about six times what the point can see of them, and the solid-angle
  // bound lies between the two: above the visible sum, below the unoccluded one.
  const auto plates = plate_stack({0, 0, 1}, 6, 1);
  const SourceCluster source = source_of(plates);
  const Vec3 x{0.1, -0.2, 0}, n{0, 0, 1};
  const ClusterTransferBound b = point_cluster_transfer_bound(x, n, source);
  const Exact unoccluded = exact_sum(x, n, plates);
  const RayEstimate visible = visible_by_rays(x, n, plates, {}, 256);
  EXPECT_GT(unoccluded.sum, 3 * b.visible);
  EXPECT_GE(b.unoccluded, unoccluded.sum);
  EXPECT_LE(visible.value, b.visible + 4 * visible.sigma);
  // The box's solid angle is the front plate's plus the thin sides': tight to a few percent.
  EXPECT_LT(b.visible, 1.1 * visible.value);
  std::printf("stack: unoccluded %.4f, visible (rays) %.4f, bound: area %.4f solid angle %.4f\n",
              unoccluded.sum, visible.value, b.unoccluded, b.visible);
}

TEST(ClusterTransferBound, TouchingOrOverlappingBoxesClaimNothing) {
  const auto a = plate_stack({0, 0, 0}, 2, 1);
  const auto touching = plate_stack({1, 0, 0}, 2, 1);  // shares the edge x = 0.5
  const auto overlapping = plate_stack({0.3, 0.2, 0.02}, 2, 1);
  const ClusterTree ta(pointers(a));
  for (const auto* other : {&touching, &overlapping}) {
    const ClusterTransferBound b =
        cluster_transfer_bound(ClusterReceiver::cluster(ta.root()), source_of(*other));
    EXPECT_FALSE(b.separated);
    EXPECT_EQ(b.unoccluded, 1e300);
    EXPECT_EQ(b.visible, 1e300);
  }
  // A point on the source's box, and inside it.
  EXPECT_FALSE(point_cluster_transfer_bound({0.5, 0, 0}, {1, 0, 0}, source_of(a)).separated);
  EXPECT_FALSE(point_cluster_transfer_bound({0, 0, 0.01}, {0, 0, 1}, source_of(a)).separated);
}

TEST(ClusterTransferBound, ClustersFacingAwayTransferNothing) {
  RandomGeometry g(8);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 dir = g.unit_vector();
    // Normals within ~25 degrees of facing away, 10 box sizes apart: both cosines vanish.
    const auto r = random_cluster(g, {0, 0, 0}, 1, 5, Normals::kToward, dir);
    const auto s = random_cluster(g, dir * 10, 1, 5, Normals::kToward, dir);
    const ClusterTree tr(pointers(r));
    const ClusterTransferBound b =
        cluster_transfer_bound(ClusterReceiver::cluster(tr.root()), source_of(s));
    ASSERT_TRUE(b.separated);
    EXPECT_EQ(b.unoccluded, 0) << trial;
    for (const ConvexPolygon& p : r)
      for (const Vec3& x : sample_points(p, 3)) EXPECT_EQ(exact_sum(x, p.normal, s).sum, 0);
  }
}

// bound / exact at increasing distance, for the three receiver kinds; exact is the largest
// sum over dense samples of the receiver (a point: the first receiver's centre).
TEST(ClusterTransferBound, FarAwayTheBoundsStayWithinAModestFactor) {
  for (Normals normals : {Normals::kToward, Normals::kRandom}) {
    RandomGeometry g(normals == Normals::kToward ? 3 : 4);
    const Vec3 dir{0, 0.6, 0.8};
    const auto r = random_cluster(g, {0, 0, 0}, 0.5, 10, Normals::kToward, dir);
    const auto s0 = random_cluster(g, {0, 0, 0}, 0.5, 10, normals, -dir);
    const ClusterTree tr(pointers(r));
    std::printf("%s source normals: distance, bound/exact for point, element, cluster\n",
                normals == Normals::kToward ? "facing" : "random");
    std::vector<double> last;
    for (double d : {2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0}) {
      std::vector<ConvexPolygon> s = s0;
      for (ConvexPolygon& p : s)
        for (Vec3& v : p.vertices) v += dir * d;
      const SourceCluster source = source_of(s);
      const Vec3 x = sample_points(r[0], 2)[4];
      const double point_ratio = point_cluster_transfer_bound(x, r[0].normal, source).unoccluded /
                                 exact_sum(x, r[0].normal, s).sum;
      double element_exact = 0, cluster_exact = 0;
      for (size_t i = 0; i < r.size(); ++i)
        for (const Vec3& y : sample_points(r[i], 4)) {
          const double e = exact_sum(y, r[i].normal, s).sum;
          cluster_exact = std::max(cluster_exact, e);
          if (i == 0) element_exact = std::max(element_exact, e);
        }
      const double element_ratio =
          cluster_transfer_bound(ClusterReceiver::polygon(r[0]), source).unoccluded / element_exact;
      const double cluster_ratio =
          cluster_transfer_bound(ClusterReceiver::cluster(tr.root()), source).unoccluded /
          cluster_exact;
      std::printf("  %6.0f  %8.3f %8.3f %8.3f\n", d, point_ratio, element_ratio, cluster_ratio);
      for (double ratio : {point_ratio, element_ratio, cluster_ratio}) EXPECT_GE(ratio, 1);
      last = {point_ratio, element_ratio, cluster_ratio};
    }
    // The far limit: the ratio of the largest cosines to the actual ones, a modest constant.
    for (double ratio : last) EXPECT_LT(ratio, normals == Normals::kToward ? 3 : 30);
  }
}

}  // namespace
}  // namespace luxbound

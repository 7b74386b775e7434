#include "src/visibility/element_occlusion.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "support/random_geometry.h"
#include "support/segment_blocked.h"

namespace luxbound {
namespace {

// Every claim of element_shadow checked by brute force: segments from a grid of receiver
// points to a grid of source points, against the occluder.
// The minimal emitter left after cutting off a partial occluder's penumbra is visible from
// every receiver point: no sampled segment to it is blocked.
TEST(ElementOcclusion, MinimalEmitterIsFullyVisible) {
  testing::RandomGeometry rg(78);
  int checked = 0;
  for (int trial = 0; trial < 3000 && checked < 300; ++trial) {
    const auto r = make_convex_polygon(
        rg.convex_polygon({0, 0, 0}, {0, 0, 1}, rg.integer(3, 4), rg.log_uniform(0.02, 0.5), 1));
    const auto s = make_convex_polygon(rg.convex_polygon(
        {rg.uniform(-0.5, 0.5), rg.uniform(-0.5, 0.5), 2}, {0, 0, -1}, 4, rg.uniform(0.1, 0.8), 1));
    const auto o = make_convex_polygon(rg.convex_polygon(
        {rg.uniform(-0.6, 0.6), rg.uniform(-0.6, 0.6), rg.uniform(0.3, 1.7)}, rg.unit_vector(),
        rg.integer(3, 5), rg.log_uniform(0.05, 0.5), rg.uniform(0.2, 1)));
    if (!r.ok() || !s.ok() || !o.ok()) continue;
    std::vector<Vec3> pen;
    if (element_shadow(*r, *s, *o, &pen) != ElementShadow::kPartial) continue;
    const auto inner = minimal_emitter(*s, {pen});
    if (!inner) continue;
    ++checked;
    EXPECT_LE(inner->area, s->area * (1 + 1e-12));
    for (const Vec3& x : r->vertices) {
      for (int i = 0; i <= 8; ++i) {
        for (int j = 0; j <= 8; ++j) {
          // Points of the inner polygon: fan combinations of its vertices.
          const auto& v = inner->vertices;
          const Vec3 y =
              v[0] * (1 - i / 8.0) + (v[1] * (1 - j / 8.0) + v[2] * (j / 8.0)) * (i / 8.0);
          ASSERT_FALSE(testing::segment_blocked(x, y, *o)) << "trial " << trial;
          const Vec3 x_mid = (r->vertices[0] + r->vertices[1] + r->vertices[2]) / 3.0;
          ASSERT_FALSE(testing::segment_blocked(x_mid, y, *o)) << "trial " << trial;
        }
      }
    }
  }
  EXPECT_GE(checked, 100);
}

// Points spread over a convex polygon: a 7x7 pattern in every fan triangle from vertex 0.
std::vector<Vec3> spread_over(const ConvexPolygon& p) {
  std::vector<Vec3> pts;
  const auto& v = p.vertices;
  for (size_t k = 1; k + 1 < v.size(); ++k) {
    for (int i = 0; i <= 6; ++i) {
      for (int j = 0; j <= 6; ++j) {
        pts.push_back(v[0] * (1 - i / 6.0) +
                      (v[k] * (1 - j / 6.0) + v[k + 1] * (j / 6.0)) * (i / 6.0));
      }
    }
  }
  return pts;
}

bool inside(const ConvexPolygon& p, const Vec3& y, double tolerance) {
  for (size_t i = 0; i < p.vertices.size(); ++i) {
    const Vec3& a = p.vertices[i];
    const Vec3& b = p.vertices[(i + 1) % p.vertices.size()];
    if (dot(cross(b - a, y - a), p.normal) < -tolerance * norm(b - a)) return false;
  }
  return true;
}

// The maximal emitter keeps every source point that some receiver point sees past all the
// occluders (one to three of them), and is often much smaller than the source.
TEST(ElementOcclusion, MaximalEmitterKeepsEverythingSomeReceiverPointSees) {
  testing::RandomGeometry rg(79);
  int checked = 0, smaller = 0;
  for (int trial = 0; trial < 6000 && checked < 300; ++trial) {
    const auto r = make_convex_polygon(
        rg.convex_polygon({0, 0, 0}, {0, 0, 1}, rg.integer(3, 4), rg.log_uniform(0.02, 0.3), 1));
    const auto s = make_convex_polygon(rg.convex_polygon(
        {rg.uniform(-0.5, 0.5), rg.uniform(-0.5, 0.5), 2}, {0, 0, -1}, 4, rg.uniform(0.1, 0.8), 1));
    if (!r.ok() || !s.ok()) continue;
    std::vector<ConvexPolygon> occluders;
    std::vector<std::vector<Vec3>> umbras;
    bool full = false;
    for (int k = rg.integer(1, 3); k > 0; --k) {
      const auto o = make_convex_polygon(rg.convex_polygon(
          {rg.uniform(-0.6, 0.6), rg.uniform(-0.6, 0.6), rg.uniform(1.0, 1.9)}, rg.unit_vector(),
          rg.integer(3, 5), rg.log_uniform(0.1, 0.8), rg.uniform(0.2, 1)));
      if (!o.ok()) continue;
      std::vector<Vec3> pen, umbra;
      const ElementShadow shadow = element_shadow(*r, *s, *o, &pen, &umbra);
      full |= shadow == ElementShadow::kFull;
      occluders.push_back(*o);
      if (shadow == ElementShadow::kPartial && !umbra.empty()) umbras.push_back(umbra);
    }
    if (full || umbras.empty()) continue;
    const auto outer = maximal_emitter(*s, umbras);
    if (!outer) continue;
    ++checked;
    ASSERT_LT(outer->area, s->area);
    smaller += outer->area < 0.9 * s->area;
    for (const Vec3& x : spread_over(*r)) {
      for (const Vec3& y : spread_over(*s)) {
        bool blocked = false;
        for (const ConvexPolygon& o : occluders)
          blocked = blocked || testing::segment_blocked(x, y, o);
        if (!blocked) {
          ASSERT_TRUE(inside(*outer, y, 1e-9)) << "trial " << trial;
        }
      }
    }
  }
  std::printf("maximal emitters checked: %d, %d of them under 90%% of the source\n", checked,
              smaller);
  EXPECT_GE(checked, 100);
  EXPECT_GE(smaller, checked / 4) << "the maximal emitter should cut off a good share often";
}

TEST(ElementOcclusion, ClaimsHoldUnderBruteForceSampling) {
  testing::RandomGeometry rg(77);
  int full = 0, none = 0, partial = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const auto r = make_convex_polygon(
        rg.convex_polygon({0, 0, 0}, {0, 0, 1}, rg.integer(3, 4), rg.log_uniform(0.02, 0.5), 1));
    const auto s =
        make_convex_polygon(rg.convex_polygon({rg.uniform(-0.5, 0.5), rg.uniform(-0.5, 0.5), 2},
                                              {0, 0, -1}, 4, rg.uniform(0.05, 0.5), 1));
    const auto o = make_convex_polygon(rg.convex_polygon(
        {rg.uniform(-0.6, 0.6), rg.uniform(-0.6, 0.6), rg.uniform(0.3, 1.7)}, rg.unit_vector(),
        rg.integer(3, 5), rg.log_uniform(0.05, 1), rg.uniform(0.2, 1)));
    if (!r.ok() || !s.ok() || !o.ok()) continue;
    const ElementShadow shadow = element_shadow(*r, *s, *o);
    if (shadow == ElementShadow::kPartial || shadow == ElementShadow::kUnknown) {
      ++partial;
      continue;
    }
    (shadow == ElementShadow::kFull ? full : none)++;
    auto at = [](const ConvexPolygon& p, double a, double b) {
      const auto& v = p.vertices;
      const Vec3 q = v.size() == 4 ? v[0] * ((1 - a) * (1 - b)) + v[1] * (a * (1 - b)) +
                                         v[2] * (a * b) + v[3] * ((1 - a) * b)
                                   : v[0] * (1 - a) + (v[1] * (1 - b) + v[2] * b) * a;
      return q;
    };
    for (int i = 0; i <= 6; ++i) {
      for (int j = 0; j <= 6; ++j) {
        const Vec3 x = at(*r, i / 6.0, j / 6.0);
        for (int k = 0; k <= 6; ++k) {
          for (int l = 0; l <= 6; ++l) {
            const Vec3 y = at(*s, k / 6.0, l / 6.0);
            ASSERT_EQ(testing::segment_blocked(x, y, *o), shadow == ElementShadow::kFull)
                << "trial " << trial;
          }
        }
      }
    }
  }
  EXPECT_GT(full, 20);
  EXPECT_GT(none, 200);
  EXPECT_GT(partial, 200);
}

}  // namespace
}  // namespace luxbound

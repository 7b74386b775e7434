#include "src/visibility/point_occlusion.h"

#include <gtest/gtest.h>

#include <numbers>

#include "luxbound/form_factor.h"
#include "support/random_geometry.h"
#include "support/segment_blocked.h"

namespace luxbound {
namespace {

// Visible form factor by brute force: the kernel times visibility on a fine grid of the
// (square) source.
double visible_by_sampling(const Vec3& p, const Vec3& n, const ConvexPolygon& s,
                           const std::vector<ConvexPolygon>& occ) {
  constexpr int kN = 160;
  const Vec3 o = s.vertices[0], a = s.vertices[1] - o, b = s.vertices[3] - o;
  const double cell = s.area / (kN * kN);
  double sum = 0;
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; j < kN; ++j) {
      const Vec3 y = o + a * ((i + 0.5) / kN) + b * ((j + 0.5) / kN);
      bool hidden = false;
      for (const auto& t : occ) hidden |= testing::segment_blocked(p, y, t);
      if (hidden) continue;
      const Vec3 d = y - p;
      const double r2 = dot(d, d);
      sum += std::max(0.0, dot(n, d)) * std::max(0.0, -dot(s.normal, d)) /
             (std::numbers::pi * r2 * r2) * cell;
    }
  }
  return sum;
}

TEST(PointOcclusion, BoundsContainSampledVisibleFormFactor) {
  testing::RandomGeometry rg(13);
  const ConvexPolygon s = *make_convex_polygon(
      std::vector<Vec3>{{-0.5, -0.5, 2}, {-0.5, 0.5, 2}, {0.5, 0.5, 2}, {0.5, -0.5, 2}});
  int partial = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 p{rg.uniform(-1, 1), rg.uniform(-1, 1), 0};
    const Vec3 n{0, 0, 1};
    std::vector<ConvexPolygon> occ;
    std::vector<std::pair<int, const ConvexPolygon*>> candidates;
    for (int k = 0; k < 1 + trial % 3; ++k) {
      auto o = make_convex_polygon(rg.convex_polygon(
          {rg.uniform(-0.5, 0.5), rg.uniform(-0.5, 0.5), rg.uniform(0.3, 1.7)}, rg.unit_vector(),
          rg.integer(3, 5), rg.uniform(0.1, 0.5), rg.uniform(0.3, 1)));
      if (o.ok()) occ.push_back(*o);
    }
    for (size_t k = 0; k < occ.size(); ++k) candidates.push_back({static_cast<int>(k), &occ[k]});
    const PointFormFactor f = point_form_factor(p, n, s, Derivatives::kNone);
    const PointVisibility v = point_visibility(p, n, s, f.F, f.abs_error, candidates);
    const double sampled = visible_by_sampling(p, n, s, occ);
    // The sampling errs by ~1e-3 of F (cell size against distance).
    EXPECT_LE(v.f_min, sampled + 2e-3 * f.F) << trial;
    EXPECT_GE(v.f_max, sampled - 2e-3 * f.F) << trial;
    partial += !v.blocking.empty();
    if (occ.size() == 1) {
      EXPECT_NEAR(v.f_min, v.f_max, 1e-12) << "one occluder: exact";
    }
  }
  EXPECT_GT(partial, 10);
}

}  // namespace
}  // namespace luxbound

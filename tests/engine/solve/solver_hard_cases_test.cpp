// The solver's hard cases (issue: wall luminaire meeting the floor, thin strip at grazing
// distances, tiny bright far source, a scene far from the origin): valid ranges, no NaN,
// termination within the budget. All have a black floor, so the exact answer at each point
// is M F(point, luminaire), F from the contour formula checked elsewhere against cubature.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "luxbound/form_factor.h"
#include "luxbound/solve.h"
#include "support/polygons.h"
#include "support/scheme_names.h"
#include "support/segment_blocked.h"

namespace luxbound {
namespace {

using testing::polygon;
using testing::surface;

// Both schemes of interreflection bounds (MATH.md 4 and 6).
class SolverHardCases : public ::testing::TestWithParam<Scheme> {};

struct Case {
  Scene scene;
  std::vector<double> exact;  // per point, lux
};

void add_points(Case& c, const std::vector<Vec3>& at, const Vec3& normal) {
  const ConvexPolygon& lum = c.scene.surfaces[0].polygons[0];
  for (size_t i = 0; i < at.size(); ++i) {
    c.scene.points.push_back({"p" + std::to_string(i), at[i], normal});
    c.exact.push_back(c.scene.surfaces[0].exitance_lm_per_m2 *
                      point_form_factor(at[i], normal, lum, Derivatives::kNone).F);
  }
}

void expect_valid(const Case& c, double max_seconds, Scheme scheme) {
  Targets t;
  t.scheme = scheme;
  t.max_relative_width = 1e-3;
  t.budget.max_seconds = max_seconds;
  t.budget.max_elements = 20000;
  const auto start = std::chrono::steady_clock::now();
  auto r = solve(c.scene, t);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_LT(took, max_seconds + 10) << "the budget bounds the run";
  ASSERT_EQ(r->points.size(), c.exact.size());
  for (size_t i = 0; i < c.exact.size(); ++i) {
    const Range& e = r->points[i].illuminance_lux;
    ASSERT_TRUE(std::isfinite(e.lower) && std::isfinite(e.upper) && std::isfinite(e.estimate));
    EXPECT_LE(e.lower, e.estimate);
    EXPECT_LE(e.estimate, e.upper);
    EXPECT_LE(e.lower, c.exact[i] * (1 + 1e-9) + 1e-12) << r->points[i].id;
    EXPECT_GE(e.upper, c.exact[i] * (1 - 1e-9) - 1e-12) << r->points[i].id;
  }
}

TEST_P(SolverHardCases, WallLuminaireMeetingTheFloor) {
  Case c;
  c.scene.surfaces.push_back(
      surface("wall_light", {{0, 0, 0}, {0, 1, 0}, {0, 1, 0.5}, {0, 0, 0.5}}, 0, 1000));
  c.scene.surfaces.push_back(
      surface("floor", {{0, -1, 0}, {2, -1, 0}, {2, 2, 0}, {0, 2, 0}}, 0, 0));
  add_points(c, {{1e-3, 0.5, 0}, {1e-2, 0.5, 0}, {0.1, 0.5, 0}, {0.5, 0.5, 0}, {0, 0.5, 0}},
             {0, 0, 1});
  expect_valid(c, 10, GetParam());
}

TEST_P(SolverHardCases, ThinStripAtGrazingDistances) {
  Case c;
  // A 2 m x 2 mm strip luminaire 1 mm above the floor, facing down.
  c.scene.surfaces.push_back(
      surface("strip", {{0, 0, 1e-3}, {0, 2e-3, 1e-3}, {2, 2e-3, 1e-3}, {2, 0, 1e-3}}, 0, 5000));
  c.scene.surfaces.push_back(
      surface("floor", {{-1, -1, 0}, {3, -1, 0}, {3, 1, 0}, {-1, 1, 0}}, 0.3, 0));
  add_points(c, {{1, 1e-3, 1e-4}, {1, 0.01, 1e-4}, {1, 0.5, 1e-4}, {2.5, 1e-3, 1e-4}}, {0, 0, 1});
  // The floor reflects, but the strip is a pure emitter facing down: nothing reflected from
  // the floor reaches a floor point, so the exact answer is still the direct one.
  expect_valid(c, 10, GetParam());
}

TEST_P(SolverHardCases, TinyBrightSourceFarAway) {
  Case c;
  const double s = 1e-3;  // a 1 mm panel 100 m up, 1e9 lm/m^2
  c.scene.surfaces.push_back(
      surface("spot", {{-s, -s, 100}, {-s, s, 100}, {s, s, 100}, {s, -s, 100}}, 0, 1e9));
  c.scene.surfaces.push_back(
      surface("floor", {{-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}}, 0, 0));
  add_points(c, {{0, 0, 0}, {30, 10, 0}, {-49, 49, 0}}, {0, 0, 1});
  expect_valid(c, 10, GetParam());
}

TEST_P(SolverHardCases, SceneFarFromTheOrigin) {
  Case c;
  const Vec3 o{1e5, -1e5, 1e5};
  auto at = [&](double x, double y, double z) { return o + Vec3{x, y, z}; };
  c.scene.surfaces.push_back(surface(
      "panel", {at(-0.5, -0.5, 2), at(-0.5, 0.5, 2), at(0.5, 0.5, 2), at(0.5, -0.5, 2)}, 0, 1000));
  const std::vector<Vec3> block{at(-0.2, -0.2, 1), at(0.3, -0.2, 1), at(0.3, 0.3, 1),
                                at(-0.2, 0.3, 1)};
  c.scene.surfaces.push_back(
      surface("floor", {at(-3, -3, 0), at(3, -3, 0), at(3, 3, 0), at(-3, 3, 0)}, 0, 0));
  const std::vector<Vec3> pts{at(1.5, 0, 0), at(-2, 1, 0), at(1.5, 1.5, 0)};
  add_points(c, pts, {0, 0, 1});
  // An occluder beside the points' lines of sight: their exact values are unoccluded, which a
  // sampled check confirms.
  c.scene.surfaces.push_back(surface("block", block, 0, 0));
  const ConvexPolygon& lum = c.scene.surfaces[0].polygons[0];
  const ConvexPolygon& occ = c.scene.surfaces.back().polygons[0];
  for (const Vec3& p : pts)
    for (int i = 0; i <= 10; ++i)
      for (int j = 0; j <= 10; ++j) {
        const Vec3 y = lum.vertices[0] + (lum.vertices[1] - lum.vertices[0]) * (i / 10.0) +
                       (lum.vertices[3] - lum.vertices[0]) * (j / 10.0);
        ASSERT_FALSE(testing::segment_blocked(p, y, occ));
      }
  expect_valid(c, 10, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Schemes, SolverHardCases,
                         ::testing::Values(Scheme::kConstant, Scheme::kResidual),
                         testing::scheme_name);

}  // namespace
}  // namespace luxbound

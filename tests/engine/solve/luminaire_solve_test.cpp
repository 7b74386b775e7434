// Luminaires through the whole solve, under both schemes, against flux balances that hold
// whatever the distribution: in a closed room every emitted lumen lands on the walls, and
// with uniform reflectance rho the walls receive Phi / (1 - rho) in all.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "luxbound/solve.h"
#include "support/polygons.h"
#include "support/reference_intensity.h"
#include "support/scheme_names.h"

namespace luxbound {
namespace {

using testing::ReferenceTable;

// Axis-aligned box faces, inward-facing, of [0,a]x[0,b]x[0,c].
std::vector<std::vector<Vec3>> box_faces(double a, double b, double c) {
  return {
      {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}}, {{0, b, c}, {a, b, c}, {a, 0, c}, {0, 0, c}},
      {{0, 0, 0}, {0, b, 0}, {0, b, c}, {0, 0, c}}, {{a, 0, c}, {a, b, c}, {a, b, 0}, {a, 0, 0}},
      {{0, 0, c}, {a, 0, c}, {a, 0, 0}, {0, 0, 0}}, {{0, b, 0}, {a, b, 0}, {a, b, c}, {0, b, c}}};
}

// A batwing on the lower hemisphere, 0 above: its flux by a midpoint quadrature of the
// bilinear model written in the test (the model is only piecewise smooth: 1e-4 of it).
const ReferenceTable kBatwing{photometry::PhotometricType::kC,
                              {0, 90, 180, 270, 360},
                              {0, 20, 40, 60, 75, 90},
                              {{500, 700, 1500, 1800, 400, 0},
                               {500, 650, 1100, 1300, 700, 50},
                               {500, 700, 1500, 1800, 400, 0},
                               {500, 650, 1100, 1300, 700, 50},
                               {500, 700, 1500, 1800, 400, 0}}};

double quadrature_flux(const ReferenceTable& t) {
  constexpr int nc = 720, ng = 3600;
  const double dc = 360.0 / nc, dg = 180.0 / ng, rad = std::numbers::pi / 180;
  double sum = 0;
  for (int i = 0; i < nc; ++i)
    for (int j = 0; j < ng; ++j) {
      const double g = (j + 0.5) * dg;
      sum +=
          testing::reference_lookup(t, (i + 0.5) * dc, g) * std::sin(g * rad) * dc * dg * rad * rad;
    }
  return sum;
}

class LuminaireSolve : public ::testing::TestWithParam<Scheme> {};

// Element budgets, not time, so that the widths checked do not depend on the machine; the
// residual scheme's passes cost more per element (a few seconds at most either way).
void budget(Targets& t) {
  t.budget.max_elements = t.scheme == Scheme::kConstant ? 20000 : 1500;
  t.budget.max_seconds = 60;
}

Scene closed_room(double rho) {
  Scene s;
  int k = 0;
  for (const auto& f : box_faces(4, 5, 3)) {
    Surface w;
    w.id = "face" + std::to_string(k++);
    w.polygons.push_back(testing::polygon(f));
    w.reflectance = rho;
    s.surfaces.push_back(w);
  }
  Luminaire bat;
  bat.id = "batwing";
  bat.distribution = std::make_shared<photometry::IntensityDistribution>(kBatwing.type, kBatwing.az,
                                                                         kBatwing.pol, kBatwing.cd);
  bat.position = {1.3, 2.1, 2.6};
  bat.c0 = {1, 1, 0};
  Luminaire iso;
  iso.id = "isotropic";
  iso.distribution = std::make_shared<photometry::IntensityDistribution>(
      photometry::PhotometricType::kC, std::vector<double>{0}, std::vector<double>{0, 180},
      std::vector<std::vector<double>>{{300, 300}});
  iso.position = {3.1, 1.2, 1.4};
  iso.aim = {0.2, 0.1, -1};
  iso.multiplier = 2;
  s.luminaires = {bat, iso};
  s.maintenance_factor = 0.9;
  return s;
}

double flux_of_room() { return 0.9 * (quadrature_flux(kBatwing) + 2 * 4 * std::numbers::pi * 300); }

Range total_flux(const SolveResult& r) {
  Range total;
  for (const SurfaceResult& s : r.surfaces) {
    total.lower += s.area_m2 * s.e_avg_lux.lower;
    total.upper += s.area_m2 * s.e_avg_lux.upper;
  }
  return total;
}

TEST_P(LuminaireSolve, AbsorbingRoomReceivesTheLuminairesFlux) {
  Targets t;
  t.scheme = GetParam();
  budget(t);
  const auto r = solve(closed_room(0), t);
  ASSERT_TRUE(r.ok()) << r.status();
  const Range total = total_flux(*r);
  const double phi = flux_of_room();
  EXPECT_LE(total.lower, phi * (1 + 1e-4));
  EXPECT_GE(total.upper, phi * (1 - 1e-4));
  // And the ranges say something: 2.8% (constant, 20000 elements), 10% (residual, 1500).
  EXPECT_LT(total.width(), (GetParam() == Scheme::kConstant ? 0.05 : 0.15) * phi);
}

TEST_P(LuminaireSolve, ReflectingRoomReceivesFluxOverOneMinusRho) {
  Targets t;
  t.scheme = GetParam();
  budget(t);
  const double rho = 0.3;
  const auto r = solve(closed_room(rho), t);
  ASSERT_TRUE(r.ok()) << r.status();
  const Range total = total_flux(*r);
  const double received = flux_of_room() / (1 - rho);
  EXPECT_LE(total.lower, received * (1 + 1e-4));
  EXPECT_GE(total.upper, received * (1 - 1e-4));
  // Interreflection on these budgets: 37% (constant), 63% (residual) measured.
  EXPECT_LT(total.width(), (GetParam() == Scheme::kConstant ? 0.5 : 1.0) * received);
}

TEST_P(LuminaireSolve, PointsInAnAbsorbingRoomGetTheDirectClosedForm) {
  Scene s = closed_room(0);
  s.luminaires.erase(s.luminaires.begin());  // the isotropic one alone
  for (int i = 0; i < 5; ++i)
    s.points.push_back({"p" + std::to_string(i), {0.5 + 0.7 * i, 2, 0.8}, {0, 0, 1}});
  Targets t;
  t.scheme = GetParam();
  const auto r = solve(s, t);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->points.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const Vec3 p{0.5 + 0.7 * i, 2, 0.8}, l{3.1, 1.2, 1.4};
    const double d = norm(l - p);
    const double e = 0.9 * 2 * 300 * (l.z - p.z) / (d * d * d);
    const Range& got = r->points[i].illuminance_lux;
    EXPECT_LE(got.lower, e * (1 + 1e-9));
    EXPECT_GE(got.upper, e * (1 - 1e-9));
    EXPECT_LT(got.width(), 1e-6 * e);
  }
}

TEST(LuminaireSolveValidation, BadPlacementsAreRefusedWithTheirField) {
  Scene s = closed_room(0);
  s.luminaires[1].c0 = s.luminaires[1].aim * 2.0;
  auto r = solve(s, Targets{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "luminaires[1].c0: parallel to aim");
  s = closed_room(0);
  s.maintenance_factor = 1.2;
  EXPECT_EQ(solve(s, Targets{}).status().message(), "maintenance_factor: 1.2 is outside (0, 1]");
  s = closed_room(0);
  s.luminaires[0].model = LuminaireModel::kArea;
  EXPECT_EQ(solve(s, Targets{}).status().message(),
            "luminaires[0].model: AREA needs a luminous opening of non-zero area (length 0 m, "
            "width 0 m)");
  // An opening touching a wall in front of it: E has no finite bound near the contact.
  s.luminaires[0].opening = {0.6, 0.3, false};
  s.luminaires[0].position = {0.3, 2.1, 2.6};
  s.luminaires[0].c0 = {1, 0, 0};
  EXPECT_EQ(solve(s, Targets{}).status().message(),
            "luminaires[0].position: the AREA opening comes within 1e-06 m of surfaces[2]."
            "polygons[0] in front of it; move the luminaire off that surface");
}

// AREA: the batwing's opening (a 0.6 m x 0.3 m rectangle, then a 0.4 m disk) emits what
// the point did, all of it downwards; every lumen still lands on the walls.
TEST_P(LuminaireSolve, AbsorbingRoomReceivesTheAreaLuminairesFlux) {
  for (const LuminousArea opening : {LuminousArea{0.6, 0.3, false}, LuminousArea{0.4, 0.4, true}}) {
    Targets t;
    t.scheme = GetParam();
    budget(t);
    // AREA's element ranges cost many times POINT's (5 s for both openings here), and the
    // residual scheme takes them over every sub-triangle of its grid: smaller budgets.
    t.budget.max_elements = t.scheme == Scheme::kConstant ? 5000 : 600;
    Scene s = closed_room(0);
    s.luminaires[0].model = LuminaireModel::kArea;
    s.luminaires[0].opening = opening;
    const auto r = solve(s, t);
    ASSERT_TRUE(r.ok()) << r.status();
    const Range total = total_flux(*r);
    const double phi = flux_of_room();
    EXPECT_LE(total.lower, phi * (1 + 1e-4)) << opening.disk;
    EXPECT_GE(total.upper, phi * (1 - 1e-4)) << opening.disk;
    std::printf("AREA %s: flux range %.1f-%.1f lm, width %.2f%% of %.1f lm\n",
                opening.disk ? "disk" : "rectangle", total.lower, total.upper,
                100 * total.width() / phi, phi);
    // Measured: 18.7% / 17.9% (constant, 5000 elements), 27.9% / 26.3% (residual, 600; 18.7% /
    // 17.7% at 1500, where it was 30.3% / 27.6% with the element ranges instead of the grid).
    EXPECT_LT(total.width(), (GetParam() == Scheme::kConstant ? 0.25 : 0.35) * phi);
  }
}

INSTANTIATE_TEST_SUITE_P(Schemes, LuminaireSolve,
                         ::testing::Values(Scheme::kConstant, Scheme::kResidual),
                         testing::scheme_name);

}  // namespace
}  // namespace luxbound

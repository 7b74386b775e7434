// AREA luminaires against the model's integral E(x) = (1/A) * integral over the opening of
// I(w_yx) cos(theta_x) / r^2 dA_y (lit side only, visible points only), by a dense midpoint
// quadrature over the opening written here with the reference intensity and brute-force
// segment visibility; and against POINT far away.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include "src/luminaire/direct_light.h"
#include "support/polygons.h"
#include "support/random_geometry.h"
#include "support/reference_intensity.h"
#include "support/segment_blocked.h"

namespace luxbound {
namespace {

using testing::polygon;
using testing::ReferenceTable;

constexpr double kPi = std::numbers::pi;

struct Placement {
  ReferenceTable table;
  Scene scene;  // one AREA luminaire
  double diameter = 0;
};

Placement random_placement(testing::RandomGeometry& g) {
  Placement p;
  p.table = testing::random_table(g);
  Luminaire l;
  l.id = "area";
  l.distribution = std::make_shared<photometry::IntensityDistribution>(p.table.type, p.table.az,
                                                                       p.table.pol, p.table.cd);
  l.position = g.point_in_box(2);
  l.aim = g.unit_vector();
  l.c0 = g.unit_vector();
  if (norm(cross(l.aim, l.c0)) < 0.1) l.c0 = cross(l.aim, Vec3{0.3, 0.5, 0.8});
  l.multiplier = g.uniform(0.5, 2);
  l.model = LuminaireModel::kArea;
  const double length = g.log_uniform(0.05, 1.5);
  l.opening = g.chance(0.5) ? LuminousArea{length, length, true}
                            : LuminousArea{length, length * g.uniform(0.1, 1), false};
  p.diameter = l.opening.disk ? length : std::hypot(length, l.opening.width);
  p.scene.luminaires.push_back(l);
  return p;
}

// The opening's plane, from the placement (written here).
struct Plane {
  Vec3 centre, normal, along, across;
};
Plane plane_of(const Luminaire& l) {
  Plane p{l.position, l.aim / norm(l.aim), {}, {}};
  const Vec3 x = l.c0 - p.normal * dot(l.c0, p.normal);
  p.along = x / norm(x);
  p.across = cross(p.normal, p.along);
  return p;
}

// The midpoint quadrature of E(x) with n x n cells (a disk: n rings x 4n sectors, each cell
// sampled at its area-median radius with its exact area).
double quadrature(const ReferenceTable& t, const Luminaire& l, const Vec3& x, const Vec3& n,
                  const std::vector<ConvexPolygon>& occluders, int cells) {
  const Plane p = plane_of(l);
  double sum = 0, area = 0;
  auto add = [&](const Vec3& y, double da) {
    area += da;
    const Vec3 w = x - y;
    const double h = -dot(n, w);
    if (!(dot(p.normal, w) > 0) || !(h > 0)) return;
    for (const ConvexPolygon& o : occluders)
      if (testing::segment_blocked(x, y, o)) return;
    const double r = norm(w);
    sum += testing::reference_intensity(t, l.aim, l.c0, w / r) * h / (r * r * r) * da;
  };
  if (!l.opening.disk) {
    const double a = l.opening.length, b = l.opening.width;
    for (int i = 0; i < cells; ++i)
      for (int j = 0; j < cells; ++j)
        add(p.centre + p.along * (a * ((i + 0.5) / cells - 0.5)) +
                p.across * (b * ((j + 0.5) / cells - 0.5)),
            a * b / (cells * cells));
  } else {
    const double radius = l.opening.length / 2;
    for (int i = 0; i < cells; ++i) {
      const double r0 = radius * i / cells, r1 = radius * (i + 1) / cells;
      const double rm = std::sqrt((r0 * r0 + r1 * r1) / 2);
      for (int j = 0; j < 4 * cells; ++j) {
        const double phi = 2 * kPi * (j + 0.5) / (4 * cells);
        add(p.centre + p.along * (rm * std::cos(phi)) + p.across * (rm * std::sin(phi)),
            (r1 * r1 - r0 * r0) / 2 * 2 * kPi / (4 * cells));
      }
    }
  }
  return l.multiplier * sum / area;
}

std::vector<std::pair<int, ConvexPolygon>> as_occluders(const std::vector<ConvexPolygon>& p) {
  std::vector<std::pair<int, ConvexPolygon>> out;
  for (size_t i = 0; i < p.size(); ++i) out.push_back({static_cast<int>(i), p[i]});
  return out;
}

// A point in front of the opening, `lo` to `hi` diameters from its centre.
Vec3 point_in_front(testing::RandomGeometry& g, const Placement& p, double lo, double hi) {
  const Luminaire& l = p.scene.luminaires[0];
  const Vec3 aim = l.aim / norm(l.aim);
  Vec3 dir = g.unit_vector();
  if (dot(dir, aim) < 0) dir = -dir;
  if (dot(dir, aim) < 0.3) dir = (dir + aim * 0.5) / norm(dir + aim * 0.5);
  return l.position + dir * (p.diameter * g.uniform(lo, hi));
}

Vec3 normal_towards(testing::RandomGeometry& g, const Vec3& x, const Vec3& at) {
  Vec3 n = g.unit_vector();
  if (dot(n, at - x) < 0 && g.chance(0.85)) n = -n;
  return n;
}

// A quad across part of the way from the opening to `x`, for partial shadows.
std::vector<ConvexPolygon> maybe_occluder(testing::RandomGeometry& g, const Placement& p,
                                          const Vec3& x) {
  if (!g.chance(0.5)) return {};
  const Vec3 at = p.scene.luminaires[0].position;
  const Vec3 mid = at + (x - at) * g.uniform(0.3, 0.8) + g.point_in_box(p.diameter * 0.3);
  return {polygon(g.convex_polygon(mid, g.unit_vector(), 4, p.diameter * g.uniform(0.2, 1), 1))};
}

TEST(AreaDirectLightTest, PointRangesContainADenseQuadratureNearTheOpening) {
  testing::RandomGeometry g(1515);
  int lit = 0, partial = 0;
  std::vector<double> widths;
  for (int trial = 0; trial < 300; ++trial) {
    const Placement p = random_placement(g);
    const Luminaire& l = p.scene.luminaires[0];
    const Vec3 x = point_in_front(g, p, 0.4, 3);
    const Vec3 n = normal_towards(g, x, l.position);
    const std::vector<ConvexPolygon> occ = maybe_occluder(g, p, x);
    const DirectLight d(p.scene, as_occluders(occ));
    const Range got = d.at_point(x, n);
    const double q = quadrature(p.table, l, x, n, occ, 200);
    const double unblocked = occ.empty() ? q : quadrature(p.table, l, x, n, {}, 200);
    // The quadrature's own error: 0.3% unoccluded; where a shadow edge crosses cells, 2% of
    // the unshadowed value (a lit sliver thinner than a cell may be missed altogether).
    const double slack =
        q < unblocked * 0.999 ? 2e-2 * std::max(got.upper, unblocked) : 3e-3 * got.upper + 1e-12;
    ASSERT_GE(q, got.lower - slack) << "trial " << trial;
    ASSERT_LE(q, got.upper + slack) << "trial " << trial;
    if (q > 0) {
      ++lit;
      widths.push_back(got.width() / got.upper);
    }
    partial += q > 0.01 * unblocked && q < 0.99 * unblocked;
  }
  std::sort(widths.begin(), widths.end());
  std::printf("AREA points: %d lit, %d partly shadowed, relative width median %.4f, 90%% %.4f\n",
              lit, partial, widths[widths.size() / 2], widths[widths.size() * 9 / 10]);
  EXPECT_GT(lit, 150);
  EXPECT_GT(partial, 20);
}

// A smooth distribution (cos^m gamma, wider along C0-C180 away from the nadir, where it is
// one value for every C), as real luminaires' are
// beside the random tables above, whose 15-degree cells change a lot within the opening's
// angular size at five diameters (0.2 rad): there the two models differ by the averaging.
ReferenceTable smooth_table(testing::RandomGeometry& g) {
  ReferenceTable t{photometry::PhotometricType::kC, {}, {}, {}};
  const double m = g.uniform(0.5, 3), e = g.uniform(0, 0.5), peak = g.uniform(500, 5000);
  for (double c = 0; c <= 360; c += 15) t.az.push_back(c);
  for (double gamma = 0; gamma <= 90; gamma += 2.5) t.pol.push_back(gamma);
  for (double c : t.az) {
    t.cd.emplace_back();
    for (double gamma : t.pol) {
      t.cd.back().push_back(
          peak * std::pow(std::cos(gamma * kPi / 180), m) *
          (1 + e * std::pow(std::sin(gamma * kPi / 180), 2) * std::cos(2 * c * kPi / 180)));
    }
  }
  return t;
}

TEST(AreaDirectLightTest, AgreesWithPointBeyondFiveDiameters) {
  testing::RandomGeometry g(5);
  double worst = 0, worst_gap = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Placement p = random_placement(g);
    p.table = smooth_table(g);
    p.scene.luminaires[0].distribution = std::make_shared<photometry::IntensityDistribution>(
        p.table.type, p.table.az, p.table.pol, p.table.cd);
    const Vec3 x = point_in_front(g, p, 5, 20);
    // Facing the luminaire at 70 degrees or less: at grazing incidence cos(theta_x) itself
    // changes by its whole size across the opening, and the point model is not meant there.
    const Vec3 to = (p.scene.luminaires[0].position - x) / norm(p.scene.luminaires[0].position - x);
    Vec3 n = g.unit_vector();
    if (dot(n, to) < 0) n = -n;
    if (dot(n, to) < 0.35) n = (n + to) / norm(n + to);
    const DirectLight area(p.scene, {});
    const Range a = area.at_point(x, n);
    p.scene.luminaires[0].model = LuminaireModel::kPoint;
    const DirectLight point(p.scene, {});
    const Range e = point.at_point(x, n);
    // The point's exact value lies within the area's range, or within 1% of it (the
    // models' own difference at five diameters, measured below 0.6% here).
    const double outside = std::max({0.0, a.lower - e.upper, e.lower - a.upper});
    ASSERT_LE(outside, 1e-2 * e.upper)
        << "trial " << trial << " area " << a.lower << "-" << a.upper << " point " << e.upper
        << " dist " << norm(x - p.scene.luminaires[0].position) / p.diameter << " cos "
        << dot(n, to) << " aimcos "
        << -dot(to, p.scene.luminaires[0].aim) / norm(p.scene.luminaires[0].aim) << " disk "
        << p.scene.luminaires[0].opening.disk;
    if (a.upper > 0) {
      worst = std::max(worst, a.width() / a.upper);
      worst_gap = std::max(worst_gap, outside / e.upper);
    }
  }
  std::printf(
      "AREA vs POINT beyond 5 diameters: widest AREA range %.4f of its upper bound, "
      "POINT at most %.4f outside it\n",
      worst, worst_gap);
  EXPECT_LT(worst, 0.1);  // 7.6% measured (steep cos^3 tables off axis)
}

TEST(AreaDirectLightTest, ElementRangesContainDenseSamplesOverRandomPlacements) {
  testing::RandomGeometry g(2027);
  int partial = 0, samples = 0, lit = 0;
  double mean_width = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Placement p = random_placement(g);
    const Luminaire& l = p.scene.luminaires[0];
    const double size = p.diameter * g.log_uniform(0.02, 0.5);
    const Vec3 centre = point_in_front(g, p, 0.6 + size / p.diameter, 4);
    const Vec3 normal = normal_towards(g, centre, l.position);
    const ConvexPolygon element =
        polygon(g.convex_polygon(centre, normal, g.integer(3, 4), size, g.uniform(0.3, 1)));
    const std::vector<ConvexPolygon> occ = maybe_occluder(g, p, centre);
    const DirectLight d(p.scene, as_occluders(occ));
    const DirectLight::ElementRanges r = d.over_element(element, -1);
    bool some_lit = false, some_shadowed = false;
    for (int k = 0; k < 10; ++k) {
      Vec3 x = element.vertices[k % element.vertices.size()];
      if (k >= 4) {
        double u = g.uniform(0, 1), v = g.uniform(0, 1);
        if (u + v > 1) u = 1 - u, v = 1 - v;
        x = element.vertices[0] + (element.vertices[1] - element.vertices[0]) * u +
            (element.vertices[2] - element.vertices[0]) * v;
      }
      const double q = quadrature(p.table, l, x, element.normal, occ, 80);
      const double unblocked = occ.empty() ? q : quadrature(p.table, l, x, element.normal, {}, 80);
      const double slack = q < unblocked * 0.999 ? 3e-2 * std::max(r.at_points.upper, unblocked)
                                                 : 5e-3 * r.at_points.upper + 1e-12;
      ++samples;
      ASSERT_GE(q, r.at_points.lower - slack) << "trial " << trial << " sample " << k;
      ASSERT_LE(q, r.at_points.upper + slack) << "trial " << trial << " sample " << k;
      (q < unblocked * 0.999 ? some_shadowed : some_lit) = true;
    }
    partial += some_lit && some_shadowed;
    if (r.at_points.upper > 0) {
      ++lit;
      mean_width += r.at_points.width() / r.at_points.upper;
    }
  }
  std::printf("AREA elements: %d samples, %d partly shadowed, mean relative width %.3f\n", samples,
              partial, mean_width / std::max(lit, 1));
  EXPECT_GT(partial, 5);
  EXPECT_EQ(samples, 2000);
}

// Near the opening (a tenth of its diameter in front of it) the point budget's 256 pieces
// still bound a Lambertian panel to about 30%: first order in the pieces' size, where the
// luminance's bound takes I's and 1/cos's extremes separately.
TEST(AreaDirectLightTest, NearFieldPointsRefineTheOpening) {
  ReferenceTable lambert{photometry::PhotometricType::kC, {0}, {}, {{}}};
  for (double gamma = 0; gamma <= 90; gamma += 5) {
    lambert.pol.push_back(gamma);
    lambert.cd[0].push_back(1000 * std::cos(gamma * kPi / 180));
  }
  Scene s;
  Luminaire l;
  l.id = "panel";
  l.distribution = std::make_shared<photometry::IntensityDistribution>(lambert.type, lambert.az,
                                                                       lambert.pol, lambert.cd);
  l.position = {0, 0, 3};
  l.model = LuminaireModel::kArea;
  for (const LuminousArea o : {LuminousArea{0.6, 0.6, false}, LuminousArea{0.6, 0.6, true}}) {
    l.opening = o;
    s.luminaires = {l};
    const DirectLight d(s, {});
    const Vec3 x{0.05, 0.02, 3 - 0.06};
    const Range got = d.at_point(x, {0, 0, 1});
    const double q = quadrature(lambert, l, x, {0, 0, 1}, {}, 600);
    EXPECT_GE(q, got.lower * (1 - 1e-3));
    EXPECT_LE(q, got.upper * (1 + 1e-3));
    std::printf("near field %s: %.2f-%.2f lx (quadrature %.2f), width %.3f%%\n",
                o.disk ? "disk" : "rectangle", got.lower, got.upper, q,
                100 * got.width() / got.upper);
    EXPECT_LT(got.width(), 0.35 * got.upper);  // 27.6% (rectangle), 31.9% (disk) measured
  }
}

}  // namespace
}  // namespace luxbound

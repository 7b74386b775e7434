#include "src/luminaire/direct_light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "luxbound/photometry/photometry.h"
#include "support/polygons.h"
#include "support/random_geometry.h"
#include "support/reference_intensity.h"
#include "support/segment_blocked.h"

namespace luxbound {
namespace {

using testing::polygon;
using testing::ReferenceTable;

std::shared_ptr<const photometry::IntensityDistribution> distribution(const ReferenceTable& t) {
  return std::make_shared<photometry::IntensityDistribution>(t.type, t.az, t.pol, t.cd);
}

Scene one_luminaire(const ReferenceTable& t, const Vec3& at, Vec3 aim = {0, 0, -1},
                    Vec3 c0 = {1, 0, 0}) {
  Scene s;
  Luminaire l;
  l.id = "l";
  l.distribution = distribution(t);
  l.position = at;
  l.aim = aim;
  l.c0 = c0;
  s.luminaires.push_back(l);
  return s;
}

const ReferenceTable kIsotropic{
    photometry::PhotometricType::kC, {0}, {0, 90, 180}, {{1000, 1000, 1000}}};

// The six faces of an axis-aligned box, outward.
std::vector<ConvexPolygon> box(const Vec3& lo, const Vec3& hi) {
  const double a = lo.x, b = hi.x, c = lo.y, d = hi.y, e = lo.z, f = hi.z;
  return {polygon({{a, c, e}, {a, d, e}, {b, d, e}, {b, c, e}}),
          polygon({{a, c, f}, {b, c, f}, {b, d, f}, {a, d, f}}),
          polygon({{a, c, e}, {a, c, f}, {a, d, f}, {a, d, e}}),
          polygon({{b, c, e}, {b, d, e}, {b, d, f}, {b, c, f}}),
          polygon({{a, c, e}, {b, c, e}, {b, c, f}, {a, c, f}}),
          polygon({{a, d, e}, {a, d, f}, {b, d, f}, {b, d, e}})};
}

std::vector<std::pair<int, ConvexPolygon>> as_occluders(const std::vector<ConvexPolygon>& p) {
  std::vector<std::pair<int, ConvexPolygon>> out;
  for (size_t i = 0; i < p.size(); ++i) out.push_back({static_cast<int>(i), p[i]});
  return out;
}

TEST(DirectLightTest, IsotropicSourceMatchesTheClosedFormAtPoints) {
  const Scene s = one_luminaire(kIsotropic, {0.3, -0.2, 3});
  const DirectLight d(s, {});
  for (double x = -4; x <= 4; x += 0.37) {
    for (double y = -4; y <= 4; y += 0.41) {
      const Vec3 p{x, y, 0};
      const double r = norm(s.luminaires[0].position - p);
      const double e = 1000 * 3 / (r * r * r);  // I cos / r^2
      const Range got = d.at_point(p, {0, 0, 1});
      ASSERT_LE(got.lower, e);
      ASSERT_GE(got.upper, e);
      ASSERT_LE(got.width(), 1e-9 * e);
    }
  }
  EXPECT_EQ(d.at_point({0, 0, 4}, {0, 0, 1}).upper, 0);  // above the source, facing away
}

TEST(DirectLightTest, CosineDistributionMatchesTheClosedForm) {
  ReferenceTable cosine{photometry::PhotometricType::kC, {0}, {}, {{}}};
  constexpr double step = 0.5;
  for (double g = 0; g <= 90; g += step) {
    cosine.pol.push_back(g);
    cosine.cd[0].push_back(2000 * std::cos(g * std::numbers::pi / 180));
  }
  const Vec3 at{0, 0, 2.5};
  const Scene s = one_luminaire(cosine, at);
  const DirectLight d(s, {});
  // Linear interpolation of cos errs by at most (step in radians)^2 / 8 of I0.
  const double interpolation = 2000 * std::pow(step * std::numbers::pi / 180, 2) / 8;
  for (double x = 0; x <= 6; x += 0.13) {
    const Vec3 p{x, 0.4 * x, 0};
    const Vec3 to = at - p;
    const double r = norm(to), cos_receiver = 2.5 / r, cos_gamma = 2.5 / r;
    const double closed = 2000 * cos_gamma * cos_receiver / (r * r);
    const double model = testing::reference_intensity(cosine, {0, 0, -1}, {1, 0, 0}, (p - at) / r) *
                         cos_receiver / (r * r);
    const Range got = d.at_point(p, {0, 0, 1});
    ASSERT_LE(got.lower, model * (1 + 1e-12));
    ASSERT_GE(got.upper, model * (1 - 1e-12));
    ASSERT_LE(got.width(), 1e-9 * model + 1e-300);
    ASSERT_NEAR(got.estimate, closed, interpolation * cos_receiver / (r * r) + 1e-12);
  }
}

TEST(DirectLightTest, AnOccludingBoxCastsAnExactShadowAndItsEdgesAreUndecided) {
  const Vec3 at{0, 0, 3};
  const Scene s = one_luminaire(kIsotropic, at);
  const std::vector<ConvexPolygon> faces = box({-0.5, -0.5, 1}, {0.5, 0.5, 1.5});
  const DirectLight d(s, as_occluders(faces));
  int hidden = 0, lit = 0;
  for (double x = -2; x <= 2; x += 0.0625) {
    for (double y = -2; y <= 2; y += 0.1) {
      const Vec3 p{x, y, 0};
      bool blocked = false;
      for (const ConvexPolygon& f : faces) blocked |= testing::segment_blocked(p, at, f);
      const double r = norm(at - p);
      const double e = blocked ? 0 : 1000 * 3 / (r * r * r);
      const Range got = d.at_point(p, {0, 0, 1});
      ASSERT_LE(got.lower, e * (1 + 1e-12)) << x << " " << y;
      ASSERT_GE(got.upper, e * (1 - 1e-12)) << x << " " << y;
      // Away from the shadows of the box's edges (|x| or |y| = 0.75 for the bottom face, 1 for
      // the top one, on the floor) the answer is decided.
      auto off_edge = [](double u) {
        return std::fabs(std::fabs(u) - 0.75) > 1e-3 && std::fabs(std::fabs(u) - 1) > 1e-3;
      };
      if (off_edge(x) && off_edge(y)) {
        ASSERT_LE(got.width(), 1e-9 * e) << x << " " << y;
      }
      (blocked ? hidden : lit)++;
    }
  }
  EXPECT_GT(hidden, 100);
  EXPECT_GT(lit, 1000);
  // Exactly through the top face's edge, and nothing else of the box: [0, full].
  const Vec3 edge{1.0, 0.2, 0};
  const double r = norm(at - edge);
  const Range got = d.at_point(edge, {0, 0, 1});
  EXPECT_EQ(got.lower, 0);
  EXPECT_GE(got.upper, 1000 * 3 / (r * r * r));
}

TEST(DirectLightTest, BatwingFileBetweenMeasuredAnglesAndOnFolds) {
  // A quadrant-symmetric batwing: peak near 55 degrees, sharper in C0 than in C90.
  const std::string ies =
      "IESNA:LM-63-2002\n[TEST] batwing\nTILT=NONE\n1 3000 1 7 3 1 2 0.6 0.6 0\n1 1 30\n"
      "0 15 30 45 55 65 90\n0 45 90\n"
      "800 900 1200 2400 3100 900 0\n"
      "800 880 1100 1900 2300 1200 10\n"
      "800 850 950 1300 1500 1400 40\n";
  const auto file = photometry::parse_ies(ies);
  ASSERT_TRUE(file.ok()) << file.status();
  // The file's planes folded into the first quadrant, written here.
  const ReferenceTable quadrant{photometry::PhotometricType::kC,
                                {0, 45, 90},
                                {0, 15, 30, 45, 55, 65, 90},
                                {{800, 900, 1200, 2400, 3100, 900, 0},
                                 {800, 880, 1100, 1900, 2300, 1200, 10},
                                 {800, 850, 950, 1300, 1500, 1400, 40}}};
  const Vec3 at{1, 2, 2.8}, c0{std::cos(0.5), std::sin(0.5), 0};
  Scene s;
  Luminaire l;
  l.distribution = file->distribution;
  l.position = at;
  l.c0 = c0;
  l.multiplier = 1.5;
  s.luminaires.push_back(l);
  s.maintenance_factor = 0.8;
  const DirectLight d(s, {});
  const Vec3 side = cross(Vec3{0, 0, 1}, c0);
  int checked = 0;
  for (double c = 0; c < 360; c += 11.25) {  // lands on 0, 90, 180, 270 and between
    for (double g : {0.0, 7.5, 15.0, 50.0, 55.0, 60.0, 77.0}) {
      const double cr = c * std::numbers::pi / 180, gr = g * std::numbers::pi / 180;
      const Vec3 w = c0 * (std::sin(gr) * std::cos(cr)) + side * (std::sin(gr) * std::sin(cr)) +
                     Vec3{0, 0, -std::cos(gr)};
      const Vec3 p = at + w * (2.8 / std::cos(gr));  // on the floor z = 0
      double folded = std::fmod(c, 180.0);
      if (folded > 90) folded = 180 - folded;
      const double i = testing::reference_lookup(quadrant, folded, g) * 1.5 * 0.8;
      const double r = norm(at - p);
      const double e = i * 2.8 / (r * r * r);
      const Range got = d.at_point(p, {0, 0, 1});
      ASSERT_LE(got.lower, e * (1 + 1e-9)) << c << " " << g;
      ASSERT_GE(got.upper, e * (1 - 1e-9)) << c << " " << g;
      ASSERT_NEAR(got.estimate, e, 1e-9 * e + 1e-12) << c << " " << g;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 32 * 7);
}

TEST(DirectLightTest, ElementRangesContainDenseSamplesOverRandomPlacements) {
  testing::RandomGeometry g(2026);
  int partial = 0, hidden_samples = 0, samples = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const ReferenceTable t = testing::random_table(g);
    const Vec3 at = g.point_in_box(2);
    const Vec3 aim = g.unit_vector();
    Vec3 c0 = g.unit_vector();
    if (norm(cross(aim, c0)) < 0.1) c0 = cross(aim, Vec3{0.3, 0.5, 0.8});
    const Scene s = one_luminaire(t, at, aim, c0);
    const Vec3 centre = at + g.unit_vector() * g.log_uniform(0.05, 3);
    Vec3 normal = g.unit_vector();
    if (dot(normal, at - centre) < 0 && g.chance(0.9)) normal = -normal;
    const double size = g.log_uniform(0.01, 1);
    const ConvexPolygon element =
        polygon(g.convex_polygon(centre, normal, g.integer(3, 4), size, g.uniform(0.3, 1)));
    std::vector<ConvexPolygon> occluders;
    if (g.chance(0.5)) {  // a quad across the shaft, about the element's size, for penumbrae
      const Vec3 mid = at + (centre - at) * g.uniform(0.2, 0.8) + g.point_in_box(size * 0.5);
      occluders.push_back(
          polygon(g.convex_polygon(mid, g.unit_vector(), 4, size * g.uniform(0.2, 1.5), 1)));
    }
    const DirectLight d(s, as_occluders(occluders));
    const DirectLight::ElementRanges ranges = d.over_element(element, -1);
    const Range& range = ranges.at_points;
    bool some_hidden = false, some_lit = false;
    for (int k = 0; k < 24; ++k) {
      // Points of the element: vertices, then random points of its triangle fan.
      Vec3 p = element.vertices[k % element.vertices.size()];
      if (k >= 4) {
        const size_t i = 1 + static_cast<size_t>(g.integer(0, element.vertices.size() - 3));
        double u = g.uniform(0, 1), v = g.uniform(0, 1);
        if (u + v > 1) u = 1 - u, v = 1 - v;
        p = element.vertices[0] + (element.vertices[i] - element.vertices[0]) * u +
            (element.vertices[i + 1] - element.vertices[0]) * v;
      }
      const Vec3 to = at - p;
      const double h = dot(element.normal, to), r = norm(to);
      bool blocked = false;
      for (const ConvexPolygon& o : occluders) blocked |= testing::segment_blocked(p, at, o);
      const double e = h > 0 && !blocked ? testing::reference_intensity(t, aim, c0, (p - at) / r) *
                                               h / (r * r * r)
                                         : 0;
      ++samples;
      hidden_samples += blocked;
      (blocked ? some_hidden : some_lit) = true;
      ASSERT_GE(e, range.lower * (1 - 1e-9) - 1e-12) << "trial " << trial << " sample " << k;
      ASSERT_LE(e, range.upper * (1 + 1e-9) + 1e-12) << "trial " << trial << " sample " << k;
    }
    partial += some_hidden && some_lit;
  }
  // The sweep did meet partial occlusion, often.
  EXPECT_GT(partial, 300);
  EXPECT_GT(hidden_samples, 10000);
  EXPECT_EQ(samples, 240000);
}

TEST(DirectLightTest, ElementMeanRangesContainAQuadratureOfTheMean) {
  testing::RandomGeometry g(15);
  for (int trial = 0; trial < 200; ++trial) {
    const ReferenceTable t = testing::random_table(g);
    const Vec3 at = g.point_in_box(1), aim = g.unit_vector();
    const Vec3 c0 = cross(aim, g.unit_vector());
    const Scene s = one_luminaire(t, at, aim, c0);
    const DirectLight d(s, {});
    const double size = g.log_uniform(0.05, 1);
    const Vec3 centre = at + g.unit_vector() * size * g.uniform(2, 6);
    Vec3 normal = g.unit_vector();
    if (dot(normal, at - centre) < 0) normal = -normal;
    const ConvexPolygon e = polygon(g.convex_polygon(centre, normal, 4, size, 1));
    const Range mean = d.over_element(e, -1).mean;
    // Midpoint rule over the quad's two triangles, in barycentric cells.
    constexpr int n = 120;
    double sum = 0, area = 0;
    for (int tri = 0; tri < 2; ++tri) {
      const Vec3 a = e.vertices[0], b = e.vertices[1 + tri], c = e.vertices[2 + tri];
      const double cell = norm(cross(b - a, c - a)) / 2 / (n * n);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n - i; ++j) {
          for (int up = 0; up < (j < n - i - 1 ? 2 : 1); ++up) {
            const double u = (i + (up ? 2.0 : 1.0) / 3) / n, v = (j + (up ? 2.0 : 1.0) / 3) / n;
            const Vec3 p = a + (b - a) * u + (c - a) * v;
            const Vec3 to = at - p;
            const double r = norm(to), h = dot(e.normal, to);
            if (h > 0)
              sum +=
                  testing::reference_intensity(t, aim, c0, (p - at) / r) * h / (r * r * r) * cell;
            area += cell;
          }
        }
      }
    }
    const double q = sum / area;
    ASSERT_GE(q, mean.lower - 2e-3 * mean.upper - 1e-9) << trial;
    ASSERT_LE(q, mean.upper * (1 + 2e-3) + 1e-9) << trial;
  }
}

TEST(DirectLightTest, ElementRangeNarrowsAsTheElementShrinks) {
  const Scene s = one_luminaire(kIsotropic, {0, 0, 3});
  const DirectLight d(s, {});
  double last = 1e300;
  for (double half = 1; half > 1e-3; half /= 4) {
    const ConvexPolygon e = polygon(
        {{1 - half, -half, 0}, {1 + half, -half, 0}, {1 + half, half, 0}, {1 - half, half, 0}});
    const Range r = d.over_element(e, -1).at_points;
    const double centre = 1000 * 3 / std::pow(10.0, 1.5);
    EXPECT_LE(r.lower, centre);
    EXPECT_GE(r.upper, centre);
    EXPECT_LT(r.width(), last);
    last = r.width();
  }
  EXPECT_LT(last, 1e-2 * 1000 * 3 / std::pow(10.0, 1.5));
}

}  // namespace
}  // namespace luxbound

// The residual scheme (MATH.md 6) through the solver: its ranges hold against exact values,
// they are narrower than the constant scheme's at the same mesh, and its estimate converges.
#include "src/solve/residual_scheme.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "luxbound/form_factor.h"
#include "luxbound/solve.h"
#include "support/polygons.h"

namespace luxbound {
namespace {

using testing::polygon;
using testing::surface;

// Two 3 x 3 m plates 2 m apart facing each other, a luminous ceiling that also reflects and
// a reflecting floor: no contact, no occlusion, only far links, where the residual scheme is
// second order.
// A count_u x count_v work-plane grid facing up.
CalculationGrid work_plane(const Vec3& origin, double size_u, double size_v, int count_u,
                           int count_v) {
  CalculationGrid g;
  g.id = "work_plane";
  g.origin = origin;
  g.edge_u = {size_u, 0, 0};
  g.edge_v = {0, size_v, 0};
  g.count_u = count_u;
  g.count_v = count_v;
  g.normal = {0, 0, 1};
  return g;
}

Scene facing_plates() {
  Scene s;
  s.surfaces.push_back(surface("floor", {{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {0, 3, 0}}, 0.7, 0));
  s.surfaces.push_back(surface("ceiling", {{0, 3, 2}, {3, 3, 2}, {3, 0, 2}, {0, 0, 2}}, 0.7, 500));
  s.grids.push_back(work_plane({0.25, 0.25, 0.8}, 2.5, 2.5, 5, 5));
  return s;
}

// An empty 4 x 3 x 2.8 m room, inward-facing, with a 1 x 1 m ceiling panel (the prototype
// room of ../shared/research/second-order), and a 0.5 m grid at 0.8 m.
Scene panel_room(double panel_exitance = 3000) {
  const double a = 4, b = 3, c = 2.8;
  Scene s;
  s.surfaces.push_back(surface("floor", {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}}, 0.2, 0));
  s.surfaces.push_back(surface("ceiling", {{0, b, c}, {a, b, c}, {a, 0, c}, {0, 0, c}}, 0.8, 0));
  s.surfaces.push_back(surface("x0", {{0, 0, 0}, {0, b, 0}, {0, b, c}, {0, 0, c}}, 0.5, 0));
  s.surfaces.push_back(surface("x1", {{a, 0, c}, {a, b, c}, {a, b, 0}, {a, 0, 0}}, 0.5, 0));
  s.surfaces.push_back(surface("y0", {{0, 0, c}, {a, 0, c}, {a, 0, 0}, {0, 0, 0}}, 0.5, 0));
  s.surfaces.push_back(surface("y1", {{0, b, 0}, {a, b, 0}, {a, b, c}, {0, b, c}}, 0.5, 0));
  const double h = c - 0.01;
  s.surfaces.push_back(
      surface("panel", {{1.5, 1, h}, {1.5, 2, h}, {2.5, 2, h}, {2.5, 1, h}}, 0, panel_exitance));
  s.grids.push_back(work_plane({0.5, 0.5, 0.8}, 3, 2, 6, 4));
  return s;
}

double worst_relative_width(const SolveResult& r) {
  double worst = 0;
  for (const GridResult& g : r.grids)
    for (const Range& c : g.cells) worst = std::max(worst, c.width() / c.upper);
  return worst;
}

SolveResult solved(const Scene& scene, Scheme scheme, int64_t max_elements) {
  Targets t;
  t.scheme = scheme;
  t.max_relative_width = 1e-4;  // out of reach: the element budget stops both
  t.budget.max_elements = max_elements;
  auto r = solve(scene, t);
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *r : SolveResult{};
}

// Both schemes' ranges of the same value overlap; where only far links carry the
// interreflections, the residual scheme's are much narrower for the same number of elements.
TEST(ResidualScheme, NarrowerThanTheConstantSchemeWhereAllLinksAreFar) {
  const Scene plates = facing_plates();
  double previous = 0;
  for (int64_t budget : {300, 1200}) {
    const SolveResult constant = solved(plates, Scheme::kConstant, budget);
    const SolveResult residual = solved(plates, Scheme::kResidual, budget);
    const double wc = worst_relative_width(constant), wr = worst_relative_width(residual);
    std::printf(
        "facing plates, %lld / %lld elements: worst relative width constant %.4f, "
        "residual %.4f\n",
        static_cast<long long>(constant.stats.elements),
        static_cast<long long>(residual.stats.elements), wc, wr);
    EXPECT_LE(residual.stats.elements, constant.stats.elements + 4);
    for (size_t i = 0; i < constant.grids[0].cells.size(); ++i) {
      const Range& c = constant.grids[0].cells[i];
      const Range& q = residual.grids[0].cells[i];
      EXPECT_LE(q.lower, c.upper) << "cell " << i;
      EXPECT_GE(q.upper, c.lower) << "cell " << i;
    }
    // Measured 0.20x at 300 elements and 0.072x at 1200: the residual width falls like h^2.3
    // here (the slope's transfer exact, 6c), the constant one like h^0.8. Asserted with room:
    // 2.5x narrower than the constant scheme at 300, 6.7x at 1200, and 2.8x narrower from 300
    // to 1200 (h^1.5).
    EXPECT_LT(wr, (budget == 300 ? 0.4 : 0.15) * wc);
    if (budget == 1200) {
      EXPECT_LT(wr, previous / 2.8);
    }
    previous = wr;
  }
}

// The same in a closed room, where touching links along every edge keep the residual
// enclosure first order there (MATH.md 6d): measured, not asserted narrower.
TEST(ResidualScheme, RangesOverlapTheConstantSchemesInAClosedRoom) {
  const Scene room = panel_room();
  for (int64_t budget : {1000}) {
    const SolveResult constant = solved(room, Scheme::kConstant, budget);
    const SolveResult residual = solved(room, Scheme::kResidual, budget);
    // The meshes differ a little (the residual ranges steer refinement too), not their size.
    EXPECT_LE(residual.stats.elements, constant.stats.elements + 4);
    const double wc = worst_relative_width(constant), wr = worst_relative_width(residual);
    std::printf("%lld elements: worst relative width constant %.4f, residual %.4f\n",
                static_cast<long long>(constant.stats.elements), wc, wr);
    for (size_t i = 0; i < constant.grids[0].cells.size(); ++i) {
      const Range& c = constant.grids[0].cells[i];
      const Range& q = residual.grids[0].cells[i];
      // Two valid ranges of one value overlap.
      EXPECT_LE(q.lower, c.upper) << "cell " << i;
      EXPECT_GE(q.upper, c.lower) << "cell " << i;
    }
  }
}

// The closed box below with every face cut into k x k tiles (6 k^2 polygons, their edges
// matched exactly across the room's edges): the initial linking has about (6 k^2)^2 links.
Scene tiled_uniform_box(int k, double e, double rho) {
  const double a = 1, b = 1.5, c = 2;
  // Each face: a corner and two edge vectors whose cross product points into the room.
  struct Face {
    const char* id;
    Vec3 origin, u, v;
  };
  const Face faces[] = {
      {"floor", {0, 0, 0}, {a, 0, 0}, {0, b, 0}}, {"ceiling", {0, 0, c}, {0, b, 0}, {a, 0, 0}},
      {"x0", {0, 0, 0}, {0, b, 0}, {0, 0, c}},    {"x1", {a, 0, 0}, {0, 0, c}, {0, b, 0}},
      {"y0", {0, 0, 0}, {0, 0, c}, {a, 0, 0}},    {"y1", {0, b, 0}, {a, 0, 0}, {0, 0, c}}};
  Scene box;
  for (const Face& f : faces) {
    Surface s = surface(f.id, {f.origin, f.origin + f.u, f.origin + f.u + f.v}, rho, e);
    s.polygons.clear();
    auto at = [&](int i, int j) {
      return f.origin + f.u * (double(i) / k) + f.v * (double(j) / k);
    };
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        s.polygons.push_back(polygon({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}));
      }
    }
    box.surfaces.push_back(std::move(s));
  }
  return box;
}

// A link budget that runs out during the initial linking leaves receivers with only some of
// their sources: their ranges must still hold (the residual scheme must not take the links it
// has for all there are).
TEST(ResidualScheme, RangesHoldWhenTheLinkBudgetRunsOutWhileLinking) {
  const double e = 100, rho = 0.5, exact = e / (1 - rho);
  Scene box = tiled_uniform_box(5, e, rho);
  box.points = {{"mid", {0.5, 0.75, 0.3}, {0, 0, 1}}, {"corner", {0.05, 0.05, 1.9}, {1, 0, 0}}};
  for (Scheme scheme : {Scheme::kConstant, Scheme::kResidual}) {
    Targets t;
    t.scheme = scheme;
    t.max_relative_width = 1e-4;
    t.budget.max_links = 6000;  // of about 22 500 initial links
    SolveOptions o;
    o.keep_elements = true;
    auto r = solve(box, t, o);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->stats.stop_reason, StopReason::kMaxLinks);
    for (const PointResult& p : r->points) {
      EXPECT_LE(p.illuminance_lux.lower, exact * (1 + 1e-9)) << p.id;
      EXPECT_GE(p.illuminance_lux.upper, exact * (1 - 1e-9)) << p.id;
    }
    int holding = 0;
    for (const ElementSolution& x : r->elements) {
      holding += x.irradiance_lux.lower <= exact * (1 + 1e-9) &&
                 x.irradiance_lux.upper >= exact * (1 - 1e-9);
    }
    EXPECT_EQ(holding, static_cast<int>(r->elements.size()));
  }
}

// A closed box whose every face emits e and reflects rho: B = e / (1 - rho) everywhere, and
// the irradiance at every inner point and on every element is that too.
TEST(ResidualScheme, UniformClosedBoxRangesContainTheExactValueOnEveryElement) {
  const double e = 100, rho = 0.5, exact = e / (1 - rho);
  const double a = 1, b = 1.5, c = 2;
  Scene box;
  box.surfaces = {surface("floor", {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}}, rho, e),
                  surface("ceiling", {{0, b, c}, {a, b, c}, {a, 0, c}, {0, 0, c}}, rho, e),
                  surface("x0", {{0, 0, 0}, {0, b, 0}, {0, b, c}, {0, 0, c}}, rho, e),
                  surface("x1", {{a, 0, c}, {a, b, c}, {a, b, 0}, {a, 0, 0}}, rho, e),
                  surface("y0", {{0, 0, c}, {a, 0, c}, {a, 0, 0}, {0, 0, 0}}, rho, e),
                  surface("y1", {{0, b, 0}, {a, b, 0}, {a, b, c}, {0, b, c}}, rho, e)};
  box.points = {{"mid", {0.5, 0.75, 0.3}, {0, 0, 1}}, {"corner", {0.05, 0.05, 1.9}, {1, 0, 0}}};
  Targets t;
  t.scheme = Scheme::kResidual;
  t.max_relative_width = 1e-4;
  t.budget.max_elements = 3000;
  SolveOptions o;
  o.keep_elements = true;
  auto r = solve(box, t, o);
  ASSERT_TRUE(r.ok()) << r.status();
  for (const PointResult& p : r->points) {
    EXPECT_LE(p.illuminance_lux.lower, exact * (1 + 1e-9)) << p.id;
    EXPECT_GE(p.illuminance_lux.upper, exact * (1 - 1e-9)) << p.id;
  }
  ASSERT_FALSE(r->elements.empty());
  for (const ElementSolution& x : r->elements) {
    EXPECT_LE(x.irradiance_lux.lower, exact * (1 + 1e-9));
    EXPECT_GE(x.irradiance_lux.upper, exact * (1 - 1e-9));
  }
  for (const SurfaceResult& s : r->surfaces) {
    EXPECT_LE(s.e_avg_lux.lower, exact * (1 + 1e-9)) << s.id;
    EXPECT_GE(s.e_avg_lux.upper, exact * (1 - 1e-9)) << s.id;
  }
}

// In a closed room (proven so: scene_closure.h) the sources are centred, and a room of one
// radiosity has no residual at all: the ranges collapse to rounding, where the constant
// scheme stays percents wide at a budget of thousands (and, measured, the residual scheme
// without centring 17%).
TEST(ResidualScheme, CentringCollapsesTheRangesOfAUniformClosedRoom) {
  const double e = 100, rho = 0.5, exact = e / (1 - rho);
  for (int tiles : {1, 3}) {
    Scene box = tiled_uniform_box(tiles, e, rho);
    box.points = {{"mid", {0.5, 0.75, 0.3}, {0, 0, 1}}, {"corner", {0.05, 0.05, 1.9}, {1, 0, 0}}};
    std::array<double, 2> widest{};
    for (Scheme scheme : {Scheme::kConstant, Scheme::kResidual}) {
      Targets t;
      t.scheme = scheme;
      t.max_relative_width = 1e-4;
      t.budget.max_elements = 3000;
      auto r = solve(box, t);
      ASSERT_TRUE(r.ok()) << r.status();
      for (const PointResult& p : r->points) {
        EXPECT_LE(p.illuminance_lux.lower, exact * (1 + 1e-9)) << p.id;
        EXPECT_GE(p.illuminance_lux.upper, exact * (1 - 1e-9)) << p.id;
        widest[scheme == Scheme::kResidual] =
            std::max(widest[scheme == Scheme::kResidual], p.illuminance_lux.width() / exact);
      }
    }
    std::printf("%d x %d tiles: widest point range constant %.3g, residual %.3g of the value\n",
                tiles, tiles, widest[0], widest[1]);
    EXPECT_GT(widest[0], 0.01);
    EXPECT_LT(widest[1], 1e-3);
  }
}

}  // namespace
}  // namespace luxbound

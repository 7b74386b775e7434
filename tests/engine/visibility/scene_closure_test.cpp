// SceneClosure against an independent count: cosine-weighted rays from points of each
// receiver, each followed to the first polygon it meets by brute force; the share of rays
// that meet a back face, a polygon that is not a source, or nothing, must be 0 where the
// bound says 0 and within sampling error of at most the bound elsewhere.
#include "src/visibility/scene_closure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "luxbound/form_factor.h"
#include "support/polygons.h"

namespace luxbound {
namespace {

using testing::polygon;

struct Corner {
  double x0, y0, z0, x1, y1, z1;
};

// The six faces of an axis-aligned box, facing in (a room) or out (a solid).
std::vector<ConvexPolygon> box_faces(const Corner& c, bool facing_in) {
  const auto [x0, y0, z0, x1, y1, z1] = c;
  std::vector<std::vector<Vec3>> faces = {{{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}},
                                          {{x0, y1, z1}, {x1, y1, z1}, {x1, y0, z1}, {x0, y0, z1}},
                                          {{x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}},
                                          {{x1, y0, z1}, {x1, y1, z1}, {x1, y1, z0}, {x1, y0, z0}},
                                          {{x0, y0, z1}, {x1, y0, z1}, {x1, y0, z0}, {x0, y0, z0}},
                                          {{x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1}}};
  std::vector<ConvexPolygon> out;
  for (auto& f : faces) {
    if (!facing_in) std::reverse(f.begin(), f.end());
    out.push_back(polygon(f));
  }
  return out;
}

Surface surface_of(std::string id, std::vector<ConvexPolygon> polygons, double rho = 0.5) {
  Surface s;
  s.id = std::move(id);
  s.polygons = std::move(polygons);
  s.reflectance = rho;
  return s;
}

const Corner kRoom{0, 0, 0, 4, 3, 2.8};

Scene room(bool facing_in = true) {
  Scene s;
  s.surfaces.push_back(surface_of("room", box_faces(kRoom, facing_in)));
  return s;
}

// The input polygon's index in ElementTree's numbering.
int index_of(const Scene& s, int surface, int polygon) {
  int n = 0;
  for (int i = 0; i < surface; ++i) n += static_cast<int>(s.surfaces[i].polygons.size());
  return n + polygon;
}

// The first polygon the ray x + t d (t > 0) meets: whether it is a source's front face.
bool meets_a_source_front(const Scene& s, const Vec3& x, const Vec3& d) {
  double best = std::numeric_limits<double>::infinity();
  std::optional<bool> front_of_source;
  for (const Surface& surf : s.surfaces) {
    if (surf.role != SurfaceRole::kNormal) continue;
    const bool source = surf.reflectance > 0 || surf.exitance_lm_per_m2 > 0;
    for (const ConvexPolygon& p : surf.polygons) {
      const double dn = dot(d, p.normal);
      if (dn == 0) continue;
      const double t = dot(p.vertices[0] - x, p.normal) / dn;
      if (!(t > 1e-9) || t > best) continue;
      const Vec3 hit = x + d * t;
      bool inside = true;
      for (size_t k = 0; k < p.vertices.size() && inside; ++k) {
        const Vec3& a = p.vertices[k];
        const Vec3& b = p.vertices[(k + 1) % p.vertices.size()];
        inside = dot(cross(b - a, hit - a), p.normal) >= 0;
      }
      if (!inside) continue;
      // Coincident polygons (a slab of no thickness): the one facing the ray is seen.
      const bool seen = source && dn < 0;
      if (t == best && !seen) continue;
      best = t;
      front_of_source = seen;
    }
  }
  return front_of_source.value_or(false);
}

// The share of cosine-weighted rays from points of r that miss every source's front face.
double sampled_missing_share(const Scene& s, const ConvexPolygon& r, int rays_per_point) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const Vec3 n = r.normal;
  const Vec3 t1 = std::fabs(n.x) < 0.9 ? cross(n, Vec3{1, 0, 0}) : cross(n, Vec3{0, 1, 0});
  const Vec3 e1 = t1 / norm(t1), e2 = cross(n, e1);
  Vec3 centre;
  for (const Vec3& v : r.vertices) centre += v / static_cast<double>(r.vertices.size());
  // The centre, and points 70% of the way to each vertex and to each edge's midpoint.
  std::vector<Vec3> points = {centre};
  const size_t nv = r.vertices.size();
  for (size_t k = 0; k < nv; ++k) {
    const Vec3 mid = (r.vertices[k] + r.vertices[(k + 1) % nv]) / 2.0;
    points.push_back(centre + (r.vertices[k] - centre) * 0.7);
    points.push_back(centre + (mid - centre) * 0.7);
  }
  int missing = 0, total = 0;
  for (const Vec3& p : points) {
    const Vec3 x = p + n * 1e-7;
    for (int k = 0; k < rays_per_point; ++k) {
      const double a = 2 * std::numbers::pi * u(rng), rr = std::sqrt(u(rng));
      const Vec3 d = e1 * (rr * std::cos(a)) + e2 * (rr * std::sin(a)) +
                     n * std::sqrt(std::max(0.0, 1 - rr * rr));
      missing += !meets_a_source_front(s, x, d);
      ++total;
    }
  }
  return double(missing) / total;
}

ConvexPolygon quarter(const ConvexPolygon& p) {
  const Vec3 &a = p.vertices[0], &b = p.vertices[1], &d = p.vertices[3];
  return polygon({a, (a + b) / 2.0, (a + b) / 2.0 + (d - a) / 2.0, (a + d) / 2.0});
}

TEST(SceneClosure, AClosedRoomFacingInIsClosedEverywhere) {
  const Scene s = room();
  const SceneClosure c(s, BoundMethod::kExhaustive);
  for (int f = 0; f < 6; ++f) {
    EXPECT_EQ(c.shell_of()[f], 0);
    const ConvexPolygon& p = s.surfaces[0].polygons[f];
    EXPECT_EQ(c.missing_share_bound(p, f), 0) << "face " << f;
    EXPECT_EQ(c.missing_share_bound(quarter(p), f), 0) << "face " << f;
    EXPECT_EQ(sampled_missing_share(s, quarter(p), 200), 0) << "face " << f;
  }
}

TEST(SceneClosure, ATiledRoomIsOneShell) {
  Scene s;
  for (const ConvexPolygon& face : box_faces(kRoom, true)) {
    // Each face in 3 x 3 tiles, corners from the same formula on both sides of every edge.
    const Vec3 o = face.vertices[0], u = face.vertices[1] - o, v = face.vertices[3] - o;
    std::vector<ConvexPolygon> tiles;
    // Snapped to the thirds of each side of the room, so that neighbours match bit for bit.
    auto snap = [](double x, double side) { return std::round(3 * x / side) * side / 3; };
    auto at = [&](int i, int j) {
      const Vec3 p = o + u * (i / 3.0) + v * (j / 3.0);
      return Vec3{snap(p.x, kRoom.x1), snap(p.y, kRoom.y1), snap(p.z, kRoom.z1)};
    };
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        tiles.push_back(polygon({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}));
      }
    }
    s.surfaces.push_back(surface_of("face", tiles));
  }
  const SceneClosure c(s, BoundMethod::kExhaustive);
  for (int i = 0; i < 54; ++i) EXPECT_EQ(c.shell_of()[i], 0) << i;
  EXPECT_EQ(c.missing_share_bound(s.surfaces[0].polygons[4], index_of(s, 0, 4)), 0);
  EXPECT_EQ(c.missing_share_bound(s.surfaces[3].polygons[0], index_of(s, 3, 0)), 0);
}

TEST(SceneClosure, AnOpenOrInsideOutRoomIsNotProven) {
  Scene open = room();
  open.surfaces[0].polygons.erase(open.surfaces[0].polygons.begin() + 1);  // no ceiling
  const SceneClosure c(open, BoundMethod::kExhaustive);
  EXPECT_EQ(c.missing_share_bound(open.surfaces[0].polygons[0], 0), 1);
  EXPECT_GT(sampled_missing_share(open, open.surfaces[0].polygons[0], 200), 0.1);

  const Scene inside_out = room(/*facing_in=*/false);
  const SceneClosure d(inside_out, BoundMethod::kExhaustive);
  EXPECT_EQ(d.missing_share_bound(inside_out.surfaces[0].polygons[0], 0), 1);
}

// A panel hanging 1 cm under the ceiling, facing down (a sheet): only points behind its
// plane, the ceiling's, can see its back.
TEST(SceneClosure, AHangingPanelShowsItsBackOnlyToTheCeiling) {
  Scene s = room();
  s.surfaces.push_back(surface_of(
      "panel", {polygon({{1.5, 1, 2.79}, {1.5, 2, 2.79}, {2.5, 2, 2.79}, {2.5, 1, 2.79}})}, 0));
  s.surfaces.back().exitance_lm_per_m2 = 1000;
  const ConvexPolygon panel = s.surfaces.back().polygons[0];
  const SceneClosure c(s, BoundMethod::kExhaustive);
  EXPECT_EQ(c.shell_of()[6], -1);
  const ConvexPolygon& floor = s.surfaces[0].polygons[0];
  EXPECT_EQ(c.missing_share_bound(quarter(floor), 0), 0);
  EXPECT_EQ(sampled_missing_share(s, quarter(floor), 300), 0);
  // Above the panel the back fills most of the view; far from it, a sliver.
  const ConvexPolygon above =
      polygon({{1.6, 1.1, 2.8}, {1.6, 1.9, 2.8}, {2.4, 1.9, 2.8}, {2.4, 1.1, 2.8}});
  const ConvexPolygon far = polygon({{3, 2, 2.8}, {3, 3, 2.8}, {4, 3, 2.8}, {4, 2, 2.8}});
  for (const ConvexPolygon* r : {&above, &far}) {
    const double bound = c.missing_share_bound(*r, 1), sampled = sampled_missing_share(s, *r, 400);
    EXPECT_GT(bound, 0);
    // Nothing else hides the back from the ceiling: the missing share is the exact form
    // factor to it (the panel's vertices in reverse order), here at the vertices and centre.
    const std::vector<Vec3> back_vertices(panel.vertices.rbegin(), panel.vertices.rend());
    const ConvexPolygon back = polygon(back_vertices);
    Vec3 centre;
    for (const Vec3& v : r->vertices) centre += v / 4.0;
    for (const Vec3& y : {centre, r->vertices[0], r->vertices[1], r->vertices[2], r->vertices[3]}) {
      EXPECT_LE(point_form_factor(y, r->normal, back, Derivatives::kNone).F, bound);
    }
    // 3600 rays: a standard error of at most 0.0083.
    EXPECT_LE(sampled, bound + 0.03);
    std::printf("ceiling piece: bound %.3g, sampled %.3g\n", bound, sampled);
  }
  EXPECT_GT(c.missing_share_bound(above, 1), 0.5);
  EXPECT_LT(c.missing_share_bound(far, 1), 0.05);
}

// A desk top of no thickness (two coincident polygons facing up and down) and a cabinet (a
// box facing out) standing on the floor: closed everywhere except where the cabinet meets
// the floor, where a floor element might have parts on either side of it.
TEST(SceneClosure, SlabsAndSolidsInsideARoom) {
  Scene s = room();
  const std::vector<Vec3> top = {{1, 1, 0.75}, {2, 1, 0.75}, {2, 1.8, 0.75}, {1, 1.8, 0.75}};
  std::vector<Vec3> under = top;
  std::reverse(under.begin(), under.end());
  s.surfaces.push_back(surface_of("desk", {polygon(top), polygon(under)}));
  s.surfaces.push_back(surface_of("cabinet", box_faces({3, 0.5, 0, 3.5, 1.5, 1.2}, false)));
  const SceneClosure c(s, BoundMethod::kExhaustive);
  EXPECT_EQ(c.shell_of()[6], c.shell_of()[7]);
  EXPECT_GE(c.shell_of()[6], 0);
  EXPECT_GE(c.shell_of()[8], 0);
  const ConvexPolygon under_desk =
      polygon({{1.1, 1.1, 0}, {1.9, 1.1, 0}, {1.9, 1.7, 0}, {1.1, 1.7, 0}});
  EXPECT_EQ(c.missing_share_bound(under_desk, 0), 0);
  EXPECT_EQ(sampled_missing_share(s, under_desk, 300), 0);
  EXPECT_EQ(c.missing_share_bound(s.surfaces[1].polygons[0], 6), 0);  // the desk top
  EXPECT_EQ(sampled_missing_share(s, s.surfaces[1].polygons[0], 300), 0);
  const ConvexPolygon& cabinet_side = s.surfaces[2].polygons[2];
  EXPECT_EQ(c.missing_share_bound(cabinet_side, index_of(s, 2, 2)), 0);
  EXPECT_EQ(sampled_missing_share(s, cabinet_side, 300), 0);
  // A floor element the cabinet stands on is not proven; one it only touches at an edge is.
  const ConvexPolygon around_cabinet = polygon({{2.5, 0, 0}, {4, 0, 0}, {4, 2, 0}, {2.5, 2, 0}});
  EXPECT_EQ(c.missing_share_bound(around_cabinet, 0), 1);
  const ConvexPolygon beside_cabinet =
      polygon({{2.5, 0.5, 0}, {3, 0.5, 0}, {3, 1.5, 0}, {2.5, 1.5, 0}});
  EXPECT_EQ(c.missing_share_bound(beside_cabinet, 0), 0);
  EXPECT_EQ(sampled_missing_share(s, beside_cabinet, 300), 0);
}

// A polygon that neither emits nor reflects is not a source: its front counts as missing.
TEST(SceneClosure, APolygonThatIsNotASourceCounts) {
  Scene s = room();
  s.surfaces.push_back(surface_of(
      "black", {polygon({{0.5, 0.5, 1}, {1.5, 0.5, 1}, {1.5, 1.5, 1}, {0.5, 1.5, 1}})}, 0));
  const SceneClosure c(s, BoundMethod::kExhaustive);
  const ConvexPolygon below = polygon({{0.6, 0.6, 0}, {1.4, 0.6, 0}, {1.4, 1.4, 0}, {0.6, 1.4, 0}});
  // The sheet faces up: the floor below sees its back, a sheet's back, and it is black.
  const double bound = c.missing_share_bound(below, 0),
               sampled = sampled_missing_share(s, below, 400);
  EXPECT_LE(sampled, bound + 0.03);
  EXPECT_GT(sampled, 0.1);
  const ConvexPolygon& ceiling = s.surfaces[0].polygons[1];
  const double b2 = c.missing_share_bound(ceiling, 1), s2 = sampled_missing_share(s, ceiling, 400);
  EXPECT_LE(s2, b2 + 0.03);
  EXPECT_GT(b2, 0);
}

// A solid poking through a wall of the room: the wall element it meets is not proven.
TEST(SceneClosure, ASolidThroughAWallIsNotProvenWhereItMeetsTheWall) {
  Scene s = room();
  s.surfaces.push_back(surface_of("beam", box_faces({-0.5, 1, 2, 1, 1.5, 2.5}, false)));
  const SceneClosure c(s, BoundMethod::kExhaustive);
  const ConvexPolygon& wall_x0 = s.surfaces[0].polygons[2];
  EXPECT_EQ(c.missing_share_bound(wall_x0, 2), 1);
  const ConvexPolygon& wall_x1 = s.surfaces[0].polygons[3];
  EXPECT_EQ(c.missing_share_bound(wall_x1, 3), 0);
  EXPECT_EQ(sampled_missing_share(s, wall_x1, 300), 0);
}

}  // namespace
}  // namespace luxbound

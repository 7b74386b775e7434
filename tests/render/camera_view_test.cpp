#include "render/src/camera_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "render/render_test_scenes.h"
#include "render/src/plane_frame.h"
#include "render/src/polygon_index.h"

namespace luxbound::render {
namespace {

using testing::horizontal;
using testing::panel_over_floor;
using testing::panel_solution;
using testing::quad_surface;
using testing::small_office;
using testing::solve_for_maps;

ViewSpec looking_down() {
  ViewSpec v;
  v.kind = ViewKind::kCamera;
  v.position = {0, 0, 4};
  v.look_at = {0, 0, 0};
  v.up = {0, 1, 0};
  v.vertical_fov_deg = 70;
  v.width_px = 160;
  v.height_px = 120;
  return v;
}

TEST(CameraRig, CentreRayLooksAtTheTargetAndCornersSpanTheFov) {
  const CameraRig rig = camera_rig(looking_down());
  const Vec3 c = rig.direction(80, 60);
  EXPECT_NEAR(c.z, -1, 1e-12);
  const Vec3 top = rig.direction(80, 0);
  EXPECT_NEAR(std::acos(-top.z) * 180 / M_PI, 35, 1e-9);
  EXPECT_GT(top.y, 0);                     // up is +y
  EXPECT_GT(rig.direction(160, 60).x, 0);  // right is +x seen from above
}

TEST(SampleCamera, HitsTakeTheElementAtTheHitPoint) {
  const Scene scene = panel_over_floor();
  const SolveResult& sol = panel_solution();
  const ViewSpec v = looking_down();
  auto view = sample_camera(scene, sol, v);
  ASSERT_TRUE(view.ok()) << view.status();
  const CameraRig rig = camera_rig(v);
  int floor = 0, panel = 0;
  for (int y = 0; y < v.height_px; y += 4) {
    for (int x = 0; x < v.width_px; x += 4) {
      const size_t p = view->pixel(x, y);
      const Vec3 d = rig.direction(x + 0.5, y + 0.5);
      const Vec3 hit = v.position + d * (-v.position.z / d.z);  // on the floor plane z = 0
      // The luminaire faces down: from above the camera sees its back, so through it.
      const bool over_panel = std::fabs(v.position.x + d.x * (3.0 / -d.z) - 0.7) < 0.5 &&
                              std::fabs(v.position.y + d.y * (3.0 / -d.z) + 0.4) < 0.5;
      if (std::fabs(hit.x) > 3 || std::fabs(hit.y) > 2) {
        EXPECT_EQ(view->kind[p], PixelKind::kBackground) << x << " " << y;
        continue;
      }
      ASSERT_EQ(view->kind[p], PixelKind::kValue) << x << " " << y;
      const ElementSolution& e = sol.elements[view->source[p]];
      EXPECT_EQ(e.surface, 1);
      const PlaneFrame f = frame_facing({0, 0, 0}, {0, 0, 1});
      EXPECT_TRUE(convex_contains(to_plane(f, e.vertices), f.to_plane(hit), 1e-4));
      ++floor;
      panel += over_panel;
    }
  }
  EXPECT_GT(floor, 500);
  EXPECT_GT(panel, 10);  // seen through the luminaire's back
}

TEST(SampleCamera, EmittersAndSurfacesWithoutResults) {
  const Scene scene = panel_over_floor();
  SolveResult sol = panel_solution();
  // Keep only the panel's elements: the floor has no result and is drawn grey.
  std::erase_if(sol.elements, [](const ElementSolution& e) { return e.surface != 0; });
  ViewSpec v = looking_down();
  v.position = {0.7, -0.4, 0.5};  // below the panel, looking up at its face
  v.look_at = {0.7, -0.4, 1};
  auto view = sample_camera(scene, sol, v);
  ASSERT_TRUE(view.ok());
  EXPECT_EQ(view->kind[view->pixel(80, 60)], PixelKind::kEmitter);
  EXPECT_GE(view->source[view->pixel(80, 60)], 0);
  v.look_at = {0.7, -0.4, 0};  // down at the floor
  view = sample_camera(scene, sol, v);
  ASSERT_TRUE(view.ok());
  const size_t p = view->pixel(80, 60);
  EXPECT_EQ(view->kind[p], PixelKind::kUnlit);
  EXPECT_NEAR(view->shade[p], 255 * 0.9, 1);  // grey by the cosine: head-on
  EXPECT_TRUE(view->scale_sources.empty());
}

// A photometric luminaire is no surface, but a camera shows its opening (a 0.6 m x 0.3 m
// rectangle, length along c0) as an emitter, seen from the side it faces only.
TEST(SampleCamera, PhotometricLuminairesShowTheirOpeningFromTheFront) {
  Scene scene = panel_over_floor();
  Luminaire l;
  l.id = "opening";
  l.position = {-1.5, 1, 2.5};
  l.aim = {0, 0, -1};
  l.c0 = {1, 0.2, 0.3};  // only its part perpendicular to aim counts: +x nearly
  l.opening = {0.6, 0.3, false};
  scene.luminaires.push_back(l);
  ViewSpec v = looking_down();
  v.position = {-1.5, 1, 1};  // below it, looking up
  v.look_at = {-1.5, 1, 2};
  v.vertical_fov_deg = 90;  // 120 px span 3 m at the opening's height: 40 px per metre
  auto view = sample_camera(scene, panel_solution(), v);
  ASSERT_TRUE(view.ok()) << view.status();
  const CameraRig rig = camera_rig(v);
  int inside = 0;
  for (int y = 0; y < v.height_px; ++y) {
    for (int x = 0; x < v.width_px; ++x) {
      const Vec3 d = rig.direction(x + 0.5, y + 0.5);
      const Vec3 hit = v.position + d * (1.5 / d.z);  // on the opening's plane z = 2.5
      // Near the luminaire only: the scene's own emitting panel is in view further out.
      if (std::hypot(hit.x - l.position.x, hit.y - l.position.y) > 1) continue;
      const Vec3 c0 = Vec3{1, 0.2, 0} / norm(Vec3{1, 0.2, 0});
      const double along = dot(hit - l.position, c0);
      const double across = dot(hit - l.position, cross(Vec3{0, 0, -1}, c0));
      const bool in = std::fabs(along) < 0.3 && std::fabs(across) < 0.15;
      const bool clear = std::fabs(along) > 0.31 || std::fabs(across) > 0.16;
      const size_t p = view->pixel(x, y);
      if (in) {
        EXPECT_EQ(view->kind[p], PixelKind::kEmitter) << x << " " << y;
        ++inside;
      } else if (clear) {
        EXPECT_NE(view->kind[p], PixelKind::kEmitter) << x << " " << y;
      }
    }
  }
  EXPECT_GT(inside, 200);  // 24 x 12 px
  // From above the camera sees its back: nothing drawn there.
  v.position = {-1.5, 1, 2.9};
  v.look_at = {-1.5, 1, 0};
  view = sample_camera(scene, panel_solution(), v);
  ASSERT_TRUE(view.ok()) << view.status();
  EXPECT_NE(view->kind[view->pixel(80, 60)], PixelKind::kEmitter);
}

// A sheet of two back-to-back polygons in one surface (a partition, a desk leg), lit from
// above only: each side shows its own elements, so that from below the camera sees the dark
// side, not a side without elements.
TEST(SampleCamera, EachSideOfABackToBackSheetShowsItsOwnElements) {
  Scene scene = panel_over_floor();
  Surface sheet = quad_surface("sheet", horizontal(-1.5, -0.5, -1, 1, 0.5, true), 0.5, 0);
  sheet.polygons.push_back(*make_convex_polygon(horizontal(-1.5, -0.5, -1, 1, 0.5, false)));
  scene.surfaces.push_back(sheet);
  const SolveResult sol = solve_for_maps(scene);
  ViewSpec v = looking_down();
  for (const double z : {0.1, 0.9}) {  // below the sheet looking up, then above looking down
    v.position = {-1, 0, z};
    v.look_at = {-1, 0, z < 0.5 ? 1.0 : 0.0};
    auto view = sample_camera(scene, sol, v);
    ASSERT_TRUE(view.ok()) << view.status();
    const size_t p = view->pixel(80, 60);
    ASSERT_EQ(view->kind[p], PixelKind::kValue) << "camera at z = " << z;
    const ElementSolution& e = sol.elements[view->source[p]];
    EXPECT_EQ(e.surface, 2);
    const Vec3 n = cross(e.vertices[1] - e.vertices[0], e.vertices[2] - e.vertices[0]);
    EXPECT_GT(n.z * (z - 0.5), 0) << "the element faces the camera";
  }
}

// The solver lists elements in the order it made them, which the lookup of their polygons
// uses as a hint; any other order finds the same polygons (through the ray and the search).
TEST(SampleCamera, ElementOrderDoesNotChangeTheView) {
  const Scene scene = small_office();
  const SolveResult sol = solve_for_maps(scene);
  SolveResult shuffled = sol;
  std::vector<int> order(sol.elements.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  for (size_t i = 0; i < order.size(); ++i) shuffled.elements[i] = sol.elements[order[i]];
  ViewSpec v = looking_down();
  v.position = {0.5, 0.3, 2.6};
  v.look_at = {4, 3, 0.5};
  v.up = {0, 0, 1};
  const auto a = sample_camera(scene, sol, v), b = sample_camera(scene, shuffled, v);
  ASSERT_TRUE(a.ok() && b.ok());
  int values = 0;
  for (size_t p = 0; p < a->kind.size(); ++p) {
    ASSERT_EQ(a->kind[p], b->kind[p]) << p;
    if (a->kind[p] != PixelKind::kValue) continue;
    ++values;
    EXPECT_EQ(a->source[p], order[static_cast<size_t>(b->source[p])]) << p;
  }
  EXPECT_GT(values, 1000);
}

}  // namespace
}  // namespace luxbound::render

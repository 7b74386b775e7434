// The pictures agree with the numbers: where the light is, circular isolux lines under a
// single luminaire, the legend's range. With LUXBOUND_MAP_PICTURES=DIR it also writes the
// demo-like office pictures into DIR for a person to look at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include "luxbound/form_factor.h"
#include "luxbound/render/render_map.h"
#include "render/decode_image.h"
#include "render/render_test_scenes.h"
#include "render/src/colour_scale.h"
#include "render/src/isolux.h"
#include "render/src/plan_view.h"
#include "render/src/quantity.h"

namespace luxbound::render {
namespace {

using testing::decode_image;
using testing::DecodedImage;
using testing::panel_over_floor;
using testing::panel_solution;

constexpr double kPanelX = 0.7, kPanelY = -0.4;  // the luminaire's centre over the floor

MapRequest floor_plan(int width_px) {
  MapRequest r;
  r.view.kind = ViewKind::kSurfacePlan;
  r.view.surface = 1;
  r.view.width_px = width_px;
  return r;
}

Vec3 centroid(const std::vector<Vec3>& v) {
  Vec3 c;
  for (const Vec3& p : v) c += p / static_cast<double>(v.size());
  return c;
}

const ElementSolution& extreme_floor_element(const SolveResult& sol, Quantity q, bool largest) {
  const ElementSolution* best = nullptr;
  for (const ElementSolution& e : sol.elements) {
    if (e.surface != 1) continue;
    const double v = quantity_value(e.irradiance_lux, q);
    if (!best || (largest ? v > quantity_value(best->irradiance_lux, q)
                          : v < quantity_value(best->irradiance_lux, q))) {
      best = &e;
    }
  }
  return *best;
}

TEST(Pictures, TheBrightestRegionIsWhereTheMaximumIs) {
  const Scene scene = panel_over_floor(kPanelX, kPanelY);
  const SolveResult& sol = panel_solution();
  const MapRequest r = floor_plan(300);
  auto img = render_map(scene, sol, r);
  ASSERT_TRUE(img.ok()) << img.status();
  const DecodedImage d = decode_image(img->bytes, "x.png");
  // Viridis gets lighter all the way up, so the lightest map pixels show the largest value.
  double best = -1;
  std::vector<std::pair<int, int>> lightest;
  for (int y = 0; y < img->map_height; ++y) {
    for (int x = 0; x < img->map_width; ++x) {
      const int px = img->map_x + x, py = img->map_y + y;
      const double l = luma({d.at(px, py, 0), d.at(px, py, 1), d.at(px, py, 2)});
      if (l > best + 1e-6) {
        best = l;
        lightest.clear();
      }
      if (std::fabs(l - best) <= 1e-6) lightest.push_back({x, y});
    }
  }
  ASSERT_FALSE(lightest.empty());
  double cx = 0, cy = 0;
  for (auto [x, y] : lightest) {
    cx += (x + 0.5) / lightest.size();
    cy += (y + 0.5) / lightest.size();
  }
  auto raster = surface_plan_raster(scene.surfaces[1], r.view);
  ASSERT_TRUE(raster.ok());
  const ElementSolution& top = extreme_floor_element(sol, Quantity::kEstimate, true);
  // 8-bit colours tie neighbouring elements near the top, so the lightest pixels cover a few
  // elements: the top element's centre is one of them.
  const Vec2 expected = raster->pixel_coords(raster->frame.to_plane(centroid(top.vertices)));
  double nearest = 1e300;
  for (auto [x, y] : lightest)
    nearest = std::min(nearest, std::hypot(x + 0.5 - expected.x, y + 0.5 - expected.y));
  EXPECT_LE(nearest, 1.5) << lightest.size() << " lightest pixels";
  // ... which is under the luminaire.
  const Vec2 under = raster->pixel_coords(raster->frame.to_plane({kPanelX, kPanelY, 0}));
  EXPECT_NEAR(cx, under.x, 0.1 / raster->pixel_m);
  EXPECT_NEAR(cy, under.y, 0.1 / raster->pixel_m);
}

TEST(Pictures, IsoluxLinesAreCirclesCentredUnderTheLuminaire) {
  const Scene scene = panel_over_floor(kPanelX, kPanelY);
  const SolveResult& sol = panel_solution();
  const MapRequest r = floor_plan(400);
  auto raster = surface_plan_raster(scene.surfaces[1], r.view);
  ASSERT_TRUE(raster.ok());
  const SampledView view = sample_surface_plan(sol, 1, *raster, Quantity::kEstimate);
  const ConvexPolygon& panel = scene.surfaces[0].polygons[0];
  for (double level : {60.0, 100.0, 140.0}) {
    const std::vector<double> levels = {level};
    const std::vector<IsoluxLine> lines =
        trace_isolux(view.smooth, view.width, view.height, levels);
    ASSERT_EQ(lines.size(), 1u);
    // The line's pixels: every pixel a point of the polyline (sampled each 0.25 px) is in.
    std::set<std::pair<int, int>> pixels;
    for (const auto& line : lines[0].polylines) {
      for (size_t i = 1; i < line.size(); ++i) {
        const Vec2 a = line[i - 1], b = line[i];
        const int steps = 1 + static_cast<int>(4 * std::hypot(b.x - a.x, b.y - a.y));
        for (int k = 0; k <= steps; ++k) {
          const Vec2 p = a + (b - a) * (static_cast<double>(k) / steps);
          pixels.insert({static_cast<int>(p.x), static_cast<int>(p.y)});
        }
      }
      // The exact direct irradiance on the line is the level, within the solve's accuracy.
      for (size_t i = 0; i < line.size(); i += 7) {
        const Vec3 w = raster->frame.to_world({raster->u_left + line[i].x * raster->pixel_m,
                                               raster->v_top - line[i].y * raster->pixel_m});
        const double exact = 1000 * point_form_factor(w, {0, 0, 1}, panel, Derivatives::kNone).F;
        EXPECT_NEAR(exact, level, 0.12 * level) << "level " << level;
      }
    }
    ASSERT_GT(pixels.size(), 100u) << level;
    double cx = 0, cy = 0;
    for (auto [x, y] : pixels) {
      cx += (x + 0.5) / pixels.size();
      cy += (y + 0.5) / pixels.size();
    }
    const Vec2 under = raster->pixel_coords(raster->frame.to_plane({kPanelX, kPanelY, 0}));
    EXPECT_NEAR(cx, under.x, 3) << "level " << level;
    EXPECT_NEAR(cy, under.y, 3) << "level " << level;
    double sum = 0, sum2 = 0;
    for (auto [x, y] : pixels) {
      const double dist = std::hypot(x + 0.5 - under.x, y + 0.5 - under.y);
      sum += dist;
      sum2 += dist * dist;
    }
    const double mean = sum / pixels.size();
    const double spread = std::sqrt(std::max(0.0, sum2 / pixels.size() - mean * mean));
    EXPECT_LT(spread, 0.05 * mean) << "level " << level << ": radius " << mean << " px";
    EXPECT_GT(mean, 10) << level;
  }
}

TEST(Pictures, TheDrawnLinesAreOnTheCircle) {
  // In the PNG itself: the isolux ink lies on the traced circle (labels aside).
  const Scene scene = panel_over_floor(kPanelX, kPanelY);
  MapRequest r = floor_plan(400);
  r.isolux.mode = IsoluxMode::kLevels;
  r.isolux.levels = {100};
  auto img = render_map(scene, panel_solution(), r);
  ASSERT_TRUE(img.ok()) << img.status();
  ASSERT_EQ(img->isolux_levels, std::vector<double>{100});
  const DecodedImage d = decode_image(img->bytes, "x.png");
  auto raster = surface_plan_raster(scene.surfaces[1], r.view);
  const Vec2 under = raster->pixel_coords(raster->frame.to_plane({kPanelX, kPanelY, 0}));
  std::vector<std::pair<double, double>> ink;  // (radius, angle) about the point under
  for (int y = 0; y < img->map_height; ++y) {
    for (int x = 0; x < img->map_width; ++x) {
      const int px = img->map_x + x, py = img->map_y + y;
      // Ink: darker than any viridis colour (its darkest has red 0.27).
      if (d.at(px, py, 0) < 0.15f && d.at(px, py, 1) < 0.15f && d.at(px, py, 2) < 0.15f) {
        const double dx = x + 0.5 - under.x, dy = y + 0.5 - under.y;
        ink.push_back({std::hypot(dx, dy), std::atan2(dy, dx)});
      }
    }
  }
  ASSERT_GT(ink.size(), 100u);
  std::vector<double> radii;
  for (auto [r_px, a] : ink) radii.push_back(r_px);
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  const double median = radii[radii.size() / 2];
  // Most ink is on one circle (the rest is its labels), and it goes all the way round.
  int on_circle = 0;
  std::vector<bool> bins(36, false);
  for (auto [r_px, a] : ink) {
    if (std::fabs(r_px - median) > 2.5) continue;
    ++on_circle;
    bins[std::min(35, static_cast<int>((a + M_PI) / (2 * M_PI) * 36))] = true;
  }
  EXPECT_GT(static_cast<double>(on_circle) / ink.size(), 0.5);
  EXPECT_EQ(std::count(bins.begin(), bins.end(), true), 36);
}

TEST(Pictures, TheLegendSpansTheDataRange) {
  const Scene scene = panel_over_floor(kPanelX, kPanelY);
  const SolveResult& sol = panel_solution();
  for (Quantity q : {Quantity::kEstimate, Quantity::kWidthAbs, Quantity::kUpper}) {
    MapRequest r = floor_plan(300);
    r.quantity = q;
    auto img = render_map(scene, sol, r);
    ASSERT_TRUE(img.ok()) << img.status();
    const ElementSolution& hi = extreme_floor_element(sol, q, true);
    const ElementSolution& lo = extreme_floor_element(sol, q, false);
    EXPECT_EQ(img->scale_max, quantity_value(hi.irradiance_lux, q));
    EXPECT_EQ(img->scale_min, quantity_value(lo.irradiance_lux, q));
    ASSERT_FALSE(img->ticks.empty());
    EXPECT_GE(img->ticks.front(), img->scale_min);
    EXPECT_LE(img->ticks.back(), img->scale_max);
    // The extreme elements wear the scale's end colours.
    const DecodedImage d = decode_image(img->bytes, "x.png");
    auto raster = surface_plan_raster(scene.surfaces[1], r.view);
    for (auto [e, t] : {std::pair{&hi, 1.0}, std::pair{&lo, 0.0}}) {
      const Vec2 p = raster->pixel_coords(raster->frame.to_plane(centroid(e->vertices)));
      const int px = img->map_x + static_cast<int>(p.x), py = img->map_y + static_cast<int>(p.y);
      const Rgb want = colour_map_colour(ColourMap::kViridis, t);
      EXPECT_NEAR(d.at(px, py, 0), want.r, 1.0 / 255) << quantity_value(e->irradiance_lux, q);
      EXPECT_NEAR(d.at(px, py, 1), want.g, 1.0 / 255);
      EXPECT_NEAR(d.at(px, py, 2), want.b, 1.0 / 255);
    }
  }
  MapRequest fixed = floor_plan(200);
  fixed.scale.min = 0;
  fixed.scale.max = 500;
  auto img = render_map(scene, sol, fixed);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img->scale_min, 0);
  EXPECT_EQ(img->scale_max, 500);
  EXPECT_EQ(img->ticks, (std::vector<double>{0, 100, 200, 300, 400, 500}));
}

void write(const std::string& dir, const std::string& name, const RenderedImage& img) {
  std::ofstream(dir + "/" + name, std::ios::binary) << img.bytes;
}

TEST(Pictures, WritesPicturesWhenAsked) {
  const char* dir = std::getenv("LUXBOUND_MAP_PICTURES");
  if (!dir) GTEST_SKIP() << "set LUXBOUND_MAP_PICTURES=DIR to write the pictures";
  {
    MapRequest r = floor_plan(600);
    r.isolux.mode = IsoluxMode::kAutomatic;
    auto panel = render_map(panel_over_floor(kPanelX, kPanelY), panel_solution(), r);
    ASSERT_TRUE(panel.ok()) << panel.status();
    write(dir, "panel-floor-estimate.png", *panel);
  }
  const Scene scene = testing::small_office();
  const SolveResult sol = testing::solve_for_maps(scene, 6000);
  MapRequest plan;
  plan.view.kind = ViewKind::kGridPlan;
  plan.view.grid = 0;
  plan.view.width_px = 800;
  plan.isolux.mode = IsoluxMode::kAutomatic;
  plan.label = "office";
  auto img = render_map(scene, sol, plan);
  ASSERT_TRUE(img.ok()) << img.status();
  write(dir, "office-workplane-estimate.png", *img);
  plan.quantity = Quantity::kWidthAbs;
  plan.isolux = {};
  plan.scale.colour_map = ColourMap::kTurbo;
  img = render_map(scene, sol, plan);
  ASSERT_TRUE(img.ok()) << img.status();
  write(dir, "office-workplane-width.png", *img);
  MapRequest floor;
  floor.view.kind = ViewKind::kSurfacePlan;
  floor.view.surface = 0;
  floor.view.width_px = 900;
  floor.isolux.mode = IsoluxMode::kAutomatic;
  img = render_map(scene, sol, floor);
  ASSERT_TRUE(img.ok()) << img.status();
  write(dir, "office-floor-estimate.png", *img);
  MapRequest camera;
  camera.view.kind = ViewKind::kCamera;
  camera.view.position = {5.6, 0.4, 2.2};
  camera.view.look_at = {1.5, 3.2, 0.6};
  camera.view.width_px = 960;
  camera.view.height_px = 640;
  camera.view.vertical_fov_deg = 75;
  img = render_map(scene, sol, camera);
  ASSERT_TRUE(img.ok()) << img.status();
  write(dir, "office-camera.png", *img);
  camera.view.position = {3, -6, 7};  // outside: the walls facing away are not drawn
  camera.view.look_at = {3, 2, 0};
  camera.scale.logarithmic = true;
  img = render_map(scene, sol, camera);
  ASSERT_TRUE(img.ok()) << img.status();
  write(dir, "office-camera-outside.png", *img);
}

}  // namespace
}  // namespace luxbound::render

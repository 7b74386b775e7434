#include "server/api/demo_scene.h"

#include <array>
#include <string>

namespace luxbound::api {
namespace {

constexpr double kLength = 6, kWidth = 4, kHeight = 3;  // x, y, z extents, m
// Luminous exitance of each ceiling panel, lm/m^2: 4 x 0.36 m^2 x 12500 = 18000 lm in all,
// for about 410 lx of direct light and 510 lx in all (estimate) on average on the work plane.
constexpr double kPanelExitance = 12500;

struct Point {
  double x, y, z;
};

void set_vec3(const Point& p, v1::Vec3* out) {
  out->set_x(p.x);
  out->set_y(p.y);
  out->set_z(p.z);
}

// A surface of one quad, its vertices counter-clockwise seen from its front.
v1::Surface* add_quad(const std::string& id, const std::array<Point, 4>& quad, double reflectance,
                      v1::Scene& scene) {
  v1::Surface* surface = scene.add_surfaces();
  surface->set_id(id);
  v1::Polygon* polygon = surface->add_polygons();
  for (const Point& p : quad) set_vec3(p, polygon->add_vertices());
  surface->set_reflectance(reflectance);
  surface->set_role(v1::Surface::ROLE_NORMAL);
  return surface;
}

// A horizontal rectangle [x0, x1] x [y0, y1] at height z, facing up or down.
std::array<Point, 4> horizontal(double x0, double x1, double y0, double y1, double z,
                                bool facing_up) {
  if (facing_up) return {{{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}}};
  return {{{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}}};
}

}  // namespace

v1::Scene demo_office_scene() {
  v1::Scene scene;
  scene.set_name("demo-office");
  constexpr double L = kLength, W = kWidth, H = kHeight;
  add_quad("floor", horizontal(0, L, 0, W, 0, /*facing_up=*/true), 0.2, scene);
  add_quad("ceiling", horizontal(0, L, 0, W, H, /*facing_up=*/false), 0.7, scene);
  add_quad("wall_south", {{{0, 0, 0}, {0, 0, H}, {L, 0, H}, {L, 0, 0}}}, 0.5, scene);  // y = 0
  add_quad("wall_north", {{{0, W, 0}, {L, W, 0}, {L, W, H}, {0, W, H}}}, 0.5, scene);  // y = W
  add_quad("wall_west", {{{0, 0, 0}, {0, W, 0}, {0, W, H}, {0, 0, H}}}, 0.5, scene);   // x = 0
  add_quad("wall_east", {{{L, 0, 0}, {L, 0, H}, {L, W, H}, {L, W, 0}}}, 0.5, scene);   // x = L

  // Panels centred at x = 1.5, 4.5 and y = 1, 3: a 2 x 2 array spaced evenly in the room.
  constexpr double kPanelZ = H - 1e-3;
  struct Span {
    double lo, hi;
  };
  constexpr std::array<Span, 2> kPanelX = {{{1.2, 1.8}, {4.2, 4.8}}};
  constexpr std::array<Span, 2> kPanelY = {{{0.7, 1.3}, {2.7, 3.3}}};
  int panel = 0;
  for (const Span& y : kPanelY) {
    for (const Span& x : kPanelX) {
      v1::Surface* light =
          add_quad("luminaire_" + std::to_string(++panel),
                   horizontal(x.lo, x.hi, y.lo, y.hi, kPanelZ, /*facing_up=*/false), 0, scene);
      light->set_exitance_lm_per_m2(kPanelExitance);
    }
  }

  // The desk top, 1.6 m x 0.8 m at 0.75 m, centred at (3, 2).
  add_quad("desk_top", horizontal(2.2, 3.8, 1.6, 2.4, 0.75, /*facing_up=*/true), 0.4, scene);
  add_quad("desk_underside", horizontal(2.2, 3.8, 1.6, 2.4, 0.75, /*facing_up=*/false), 0.4, scene);

  v1::CalculationGrid* grid = scene.add_grids();
  grid->set_id(std::string(kDemoWorkplaneId));
  set_vec3({0.5, 0.5, 0.8}, grid->mutable_origin());
  set_vec3({L - 1, 0, 0}, grid->mutable_edge_u());
  set_vec3({0, W - 1, 0}, grid->mutable_edge_v());
  grid->set_count_u(12);
  grid->set_count_v(7);
  set_vec3({0, 0, 1}, grid->mutable_normal());
  return scene;
}

}  // namespace luxbound::api

#include "server/api/demo_scene.h"

#include <array>
#include <cmath>
#include <string>

#include "server/api/demo_photometry.h"

namespace luxbound::api {
namespace {

constexpr double kLength = 6, kWidth = 4, kHeight = 3;  // x, y, z extents, m
// The recessed panel's lumen package, lm, and the maintenance factor (EN 12464-1 maintained
// values): 6 x 4000 x 0.8 = 19200 lm for about 550 lx maintained on the task area.
constexpr double kPanelFluxLm = 4000;
constexpr double kMaintenanceFactor = 0.8;
constexpr double kBandWidth = 0.5;     // the task area's margin to the walls, m
constexpr double kBandSpacing = 0.25;  // between the band's points, m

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

// A grid of nu x nv points over the horizontal rectangle origin + [0, du] x [0, dv], facing up.
void add_grid(const std::string& id, const Point& origin, double du, double dv, int nu, int nv,
              v1::Scene& scene) {
  v1::CalculationGrid* grid = scene.add_grids();
  grid->set_id(id);
  set_vec3(origin, grid->mutable_origin());
  set_vec3({du, 0, 0}, grid->mutable_edge_u());
  set_vec3({0, dv, 0}, grid->mutable_edge_v());
  grid->set_count_u(nu);
  grid->set_count_v(nv);
  set_vec3({0, 0, 1}, grid->mutable_normal());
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

  // Panels at x = 1, 3, 5 and y = 1, 3: a 3 x 2 array, 1 cm below the ceiling, aimed down
  // (the default aim), C0 along x.
  int panel = 0;
  for (double y : {1.0, 3.0}) {
    for (double x : {1.0, 3.0, 5.0}) {
      v1::Luminaire* l = scene.add_luminaires();
      l->set_id("panel_" + std::to_string(++panel));
      l->set_ies(std::string(kRecessedPanelIes));
      set_vec3({x, y, H - 0.01}, l->mutable_position());
      l->set_flux_lm(kPanelFluxLm);
    }
  }
  scene.set_maintenance_factor(kMaintenanceFactor);

  // The desk top, 1.6 m x 0.8 m at 0.75 m, centred at (3, 2).
  add_quad("desk_top", horizontal(2.2, 3.8, 1.6, 2.4, 0.75, /*facing_up=*/true), 0.4, scene);
  add_quad("desk_underside", horizontal(2.2, 3.8, 1.6, 2.4, 0.75, /*facing_up=*/false), 0.4, scene);

  constexpr double B = kBandWidth, z = 0.8;
  add_grid(std::string(kDemoWorkplaneId), {B, B, z}, L - 2 * B, W - 2 * B, 12, 7, scene);
  const int along_x = static_cast<int>(std::lround(L / kBandSpacing));
  const int along_y = static_cast<int>(std::lround((W - 2 * B) / kBandSpacing));
  const int across = static_cast<int>(std::lround(B / kBandSpacing));
  add_grid("band_south", {0, 0, z}, L, B, along_x, across, scene);
  add_grid("band_north", {0, W - B, z}, L, B, along_x, across, scene);
  add_grid("band_west", {0, B, z}, B, W - 2 * B, across, along_y, scene);
  add_grid("band_east", {L - B, B, z}, B, W - 2 * B, across, along_y, scene);

  v1::LightingRequirements* req = scene.mutable_requirements();
  req->add_task_grid_ids(std::string(kDemoWorkplaneId));
  for (const char* id : {"band_south", "band_north", "band_west", "band_east"}) {
    req->add_surrounding_grid_ids(id);
  }
  for (const char* id : {"wall_south", "wall_north", "wall_west", "wall_east"}) {
    req->add_wall_surface_ids(id);
  }
  req->add_ceiling_surface_ids("ceiling");
  return scene;
}

}  // namespace luxbound::api

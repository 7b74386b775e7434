#include "bench/furnished_office.h"

#include <array>
#include <cmath>
#include <string>

namespace luxbound::bench {
namespace {

constexpr double kCell = 3, kHeight = 3;
constexpr double kPanelExitance = 9000;  // lm/m^2, 0.6 m x 0.6 m: about 500 lx on the desks

struct P {
  double x, y, z;
};

void add_polygon(v1::Surface* s, const std::array<P, 4>& q) {
  v1::Polygon* poly = s->add_polygons();
  for (const P& p : q) {
    v1::Vec3* v = poly->add_vertices();
    v->set_x(p.x);
    v->set_y(p.y);
    v->set_z(p.z);
  }
}

v1::Surface* add_surface(v1::Scene& scene, const std::string& id, double reflectance) {
  v1::Surface* s = scene.add_surfaces();
  s->set_id(id);
  s->set_reflectance(reflectance);
  s->set_role(v1::Surface::ROLE_NORMAL);
  return s;
}

// The six outward faces of the box [x0, x1] x [y0, y1] x [z0, z1].
void add_box(v1::Surface* s, P lo, P hi) {
  add_polygon(s,
              {{{lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}}});
  add_polygon(s,
              {{{lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}}});
  add_polygon(s,
              {{{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}}});
  add_polygon(s,
              {{{lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}}});
  add_polygon(s,
              {{{lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}}});
  add_polygon(s,
              {{{hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}}});
}

// A thin panel in the plane x = x0 (both sides), spanning y and z.
void add_panel_x(v1::Surface* s, double x0, double y0, double y1, double z0, double z1) {
  add_polygon(s, {{{x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}}});  // faces +x
  add_polygon(s, {{{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}}});  // faces -x
}

// The same in the plane y = y0, spanning x and z.
void add_panel_y(v1::Surface* s, double y0, double x0, double x1, double z0, double z1) {
  add_polygon(s, {{{x0, y0, z0}, {x0, y0, z1}, {x1, y0, z1}, {x1, y0, z0}}});  // faces +y
  add_polygon(s, {{{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}}});  // faces -y
}

void add_triangle(v1::Surface* s, const P& a, const P& b, const P& c) {
  v1::Polygon* poly = s->add_polygons();
  for (const P& p : {a, b, c}) {
    v1::Vec3* v = poly->add_vertices();
    v->set_x(p.x);
    v->set_y(p.y);
    v->set_z(p.z);
  }
}

// A UV sphere of radius r about c, `around` (even) segments around and around / 2 from pole to
// pole, as triangles wound counter-clockwise seen from outside.
void add_sphere(v1::Surface* s, P c, double r, int around) {
  const double pi = 3.14159265358979323846;
  const int rings = around / 2;
  auto at = [&](int ring, int seg) {
    const double theta = pi * ring / rings, phi = 2 * pi * seg / around;
    return P{c.x + r * std::sin(theta) * std::cos(phi), c.y + r * std::sin(theta) * std::sin(phi),
             c.z + r * std::cos(theta)};
  };
  for (int ring = 0; ring < rings; ++ring) {
    for (int seg = 0; seg < around; ++seg) {
      const P a = at(ring, seg), b = at(ring + 1, seg), d = at(ring + 1, seg + 1),
              e = at(ring, seg + 1);
      if (ring > 0) add_triangle(s, a, b, e);
      if (ring < rings - 1) add_triangle(s, e, b, d);
    }
  }
}

}  // namespace

v1::Scene furnished_office(int k, int mesh_segments) {
  v1::Scene scene;
  scene.set_name("furnished-office-" + std::to_string(k) + "x" + std::to_string(k));
  const double L = k * kCell, H = kHeight;
  add_polygon(add_surface(scene, "floor", 0.2), {{{0, 0, 0}, {L, 0, 0}, {L, L, 0}, {0, L, 0}}});
  add_polygon(add_surface(scene, "ceiling", 0.7), {{{0, 0, H}, {0, L, H}, {L, L, H}, {L, 0, H}}});
  v1::Surface* walls = add_surface(scene, "walls", 0.5);
  add_polygon(walls, {{{0, 0, 0}, {0, 0, H}, {L, 0, H}, {L, 0, 0}}});
  add_polygon(walls, {{{0, L, 0}, {L, L, 0}, {L, L, H}, {0, L, H}}});
  add_polygon(walls, {{{0, 0, 0}, {0, L, 0}, {0, L, H}, {0, 0, H}}});
  add_polygon(walls, {{{L, 0, 0}, {L, 0, H}, {L, L, H}, {L, L, 0}}});
  v1::Surface* desks = add_surface(scene, "desks", 0.4);
  v1::Surface* chairs = add_surface(scene, "chairs", 0.15);
  v1::Surface* partitions = add_surface(scene, "partitions", 0.3);
  v1::Surface* plants = mesh_segments >= 3 ? add_surface(scene, "plants", 0.25) : nullptr;
  v1::Surface* panels = add_surface(scene, "panels", 0);
  panels->set_exitance_lm_per_m2(kPanelExitance);
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      const double x = i * kCell, y = j * kCell;
      // Desk 1.6 m x 0.8 m, top 0.72-0.75 m, on two leg panels.
      add_box(desks, {x + 0.7, y + 1.1, 0.72}, {x + 2.3, y + 1.9, 0.75});
      add_panel_x(desks, x + 0.75, y + 1.15, y + 1.85, 0, 0.72);
      add_panel_x(desks, x + 2.25, y + 1.15, y + 1.85, 0, 0.72);
      // Chair: a 0.45 m seat at 0.42-0.47 m and a back.
      add_box(chairs, {x + 1.3, y + 0.4, 0.42}, {x + 1.75, y + 0.85, 0.47});
      add_panel_y(chairs, y + 0.4, x + 1.3, x + 1.75, 0.47, 0.95);
      // A 1.2 m partition along the cell's far side.
      add_panel_y(partitions, y + 2.6, x + 0.6, x + 2.4, 0, 1.2);
      // A plant's crown between the chair and the partition, clear of the desk.
      if (plants) add_sphere(plants, {x + 0.35, y + 2.2, 0.35}, 0.3, mesh_segments + mesh_segments % 2);
      // The ceiling panel above the desk, 1 mm below the ceiling, facing down.
      add_polygon(panels, {{{x + 1.2, y + 1.2, H - 1e-3},
                            {x + 1.2, y + 1.8, H - 1e-3},
                            {x + 1.8, y + 1.8, H - 1e-3},
                            {x + 1.8, y + 1.2, H - 1e-3}}});
    }
  }
  v1::CalculationGrid* grid = scene.add_grids();
  grid->set_id("workplane");
  const int n = 2 * static_cast<int>(L);  // 0.5 m cells
  grid->mutable_origin()->set_z(0.8);
  grid->mutable_edge_u()->set_x(L);
  grid->mutable_edge_v()->set_y(L);
  grid->set_count_u(n);
  grid->set_count_v(n);
  grid->mutable_normal()->set_z(1);
  return scene;
}

}  // namespace luxbound::bench

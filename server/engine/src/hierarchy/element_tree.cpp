#include "src/hierarchy/element_tree.h"

namespace luxbound {

ElementTree::ElementTree(const Scene& scene) {
  for (int s = 0; s < static_cast<int>(scene.surfaces.size()); ++s) {
    for (const ConvexPolygon& p : scene.surfaces[s].polygons) {
      const int poly = polygon_count_++;
      if (p.vertices.size() <= 4) {
        roots_.push_back(add(p, s, -1, poly, scene));
        continue;
      }
      for (size_t i = 1; i + 1 < p.vertices.size(); ++i) {
        auto tri =
            make_convex_polygon(std::vector<Vec3>{p.vertices[0], p.vertices[i], p.vertices[i + 1]});
        if (tri.ok()) roots_.push_back(add(*tri, s, -1, poly, scene));
      }
    }
  }
}

int ElementTree::add(const ConvexPolygon& p, int surface, int parent, int root_polygon,
                     const Scene& scene) {
  Element e;
  e.poly = p;
  for (const Vec3& v : p.vertices) e.centre += v / static_cast<double>(p.vertices.size());
  e.surface = surface;
  e.parent = parent;
  e.root_polygon = root_polygon;
  const Surface& s = scene.surfaces[surface];
  e.is_occluder = s.role == SurfaceRole::kNormal;
  e.is_source = e.is_occluder && (s.exitance_lm_per_m2 > 0 || s.reflectance > 0);
  elements_.push_back(std::move(e));
  return static_cast<int>(elements_.size()) - 1;
}

bool ElementTree::subdivide(int index) {
  if (!elements_[index].leaf()) return false;  // its children would be orphaned
  const Element parent = elements_[index];     // copy: add() may reallocate
  const auto& v = parent.poly.vertices;
  std::vector<std::vector<Vec3>> parts;
  if (v.size() == 4) {
    const Vec3 m01 = (v[0] + v[1]) * 0.5, m12 = (v[1] + v[2]) * 0.5, m23 = (v[2] + v[3]) * 0.5,
               m30 = (v[3] + v[0]) * 0.5, c = parent.centre;
    parts = {{v[0], m01, c, m30}, {m01, v[1], m12, c}, {c, m12, v[2], m23}, {m30, c, m23, v[3]}};
  } else {
    const Vec3 m01 = (v[0] + v[1]) * 0.5, m12 = (v[1] + v[2]) * 0.5, m20 = (v[2] + v[0]) * 0.5;
    parts = {{v[0], m01, m20}, {m01, v[1], m12}, {m20, m12, v[2]}, {m01, m12, m20}};
  }
  std::vector<ConvexPolygon> children;
  for (const auto& part : parts) {
    auto c = make_convex_polygon(part);
    if (!c.ok()) return false;
    children.push_back(std::move(*c));
  }
  // Scene-level attributes are copied from the parent rather than looked up again.
  const int first = static_cast<int>(elements_.size());
  for (ConvexPolygon& c : children) {
    Element e;
    e.poly = std::move(c);
    for (const Vec3& p : e.poly.vertices)
      e.centre += p / static_cast<double>(e.poly.vertices.size());
    e.surface = parent.surface;
    e.parent = index;
    e.root_polygon = parent.root_polygon;
    e.is_source = parent.is_source;
    e.is_occluder = parent.is_occluder;
    e.b_min = parent.b_min;
    e.b_max = parent.b_max;
    e.b_est = parent.b_est;
    elements_.push_back(std::move(e));
  }
  elements_[index].first_child = first;
  return true;
}

}  // namespace luxbound

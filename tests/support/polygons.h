// A convex polygon from literal vertices, failing the test (not crashing) if they are invalid.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "luxbound/polygon.h"
#include "luxbound/scene.h"

namespace luxbound::testing {

inline ConvexPolygon polygon(const std::vector<Vec3>& v) {
  auto p = make_convex_polygon(v);
  EXPECT_TRUE(p.ok()) << p.status();
  return p.ok() ? *p : ConvexPolygon{};
}

// A one-polygon surface with reflectance rho and exitance m (lm/m^2).
inline Surface surface(std::string id, const std::vector<Vec3>& v, double rho, double m) {
  Surface s;
  s.id = std::move(id);
  s.polygons.push_back(polygon(v));
  s.reflectance = rho;
  s.exitance_lm_per_m2 = m;
  return s;
}

// An element's vertices and then its centre (the vertices' mean): where tests check its range.
inline std::vector<Vec3> vertices_and_centre(const std::vector<Vec3>& vertices) {
  std::vector<Vec3> at = vertices;
  Vec3 centre;
  for (const Vec3& v : vertices) centre += v / vertices.size();
  at.push_back(centre);
  return at;
}

}  // namespace luxbound::testing

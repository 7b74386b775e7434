#include "src/solve/element_grid.h"

#include <algorithm>
#include <cmath>

namespace luxbound {

ElementGrid element_grid(const ConvexPolygon& element, int m) {
  ElementGrid g;
  const auto& v = element.vertices;
  if (v.size() == 4) {
    for (int j = 0; j <= m; ++j) {
      for (int i = 0; i <= m; ++i) {
        const double s = static_cast<double>(i) / m, t = static_cast<double>(j) / m;
        g.points.push_back(v[0] * ((1 - s) * (1 - t)) + v[1] * (s * (1 - t)) + v[2] * (s * t) +
                           v[3] * ((1 - s) * t));
      }
    }
    auto at = [m](int i, int j) { return j * (m + 1) + i; };
    for (int j = 0; j < m; ++j) {
      for (int i = 0; i < m; ++i) {
        g.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        g.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
    return g;
  }
  // Triangle: rows j = 0..m from edge v0-v1 towards v2, m - j + 1 points each.
  std::vector<int> row_start;
  for (int j = 0; j <= m; ++j) {
    row_start.push_back(static_cast<int>(g.points.size()));
    for (int i = 0; i <= m - j; ++i) {
      const double a = static_cast<double>(i) / m, b = static_cast<double>(j) / m;
      g.points.push_back(v[0] * (1 - a - b) + v[1] * a + v[2] * b);
    }
  }
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m - j; ++i) {
      const int p = row_start[j] + i, up = row_start[j + 1] + i;
      g.triangles.push_back({p, p + 1, up});
      if (i + 1 < m - j) g.triangles.push_back({p + 1, up + 1, up});
    }
  }
  return g;
}

ConvexPolygon grid_triangle(const ElementGrid& grid, int t, const Vec3& normal) {
  ConvexPolygon p;
  for (int k : grid.triangles[t]) p.vertices.push_back(grid.points[k]);
  p.normal = normal;
  const auto& v = p.vertices;
  p.area = 0.5 * norm(cross(v[1] - v[0], v[2] - v[0]));
  p.diameter = std::max({norm(v[1] - v[0]), norm(v[2] - v[1]), norm(v[0] - v[2])});
  return p;
}

}  // namespace luxbound

// The points and sub-triangles of an element at which the second-order scheme evaluates its
// residual (MATH.md 6d, split form): an (m + 1) x (m + 1) grid of a quad through its bilinear
// map, each cell cut into two triangles, or the m^2 triangles of a triangle's barycentric
// grid. The triangles cover the element exactly (the iso-lines of a planar quad's bilinear map
// are straight), so a bound that holds on every triangle holds on the element.
#pragma once

#include <array>
#include <vector>

#include "luxbound/polygon.h"

namespace luxbound {

struct ElementGrid {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;  // indices into points
};

// m >= 1 subdivisions per side.
ElementGrid element_grid(const ConvexPolygon& element, int m);

// The sub-triangle as a polygon in the element's plane (normal, area and diameter set).
ConvexPolygon grid_triangle(const ElementGrid& grid, int t, const Vec3& normal);

}  // namespace luxbound

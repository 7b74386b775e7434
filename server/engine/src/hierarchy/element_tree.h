// The element hierarchy (MATH.md 4): every input polygon is the root of a quadtree of
// triangles and quads; each element carries radiosity bounds valid at all of its points.
#pragma once

#include <array>
#include <vector>

#include "luxbound/polygon.h"
#include "luxbound/scene.h"

namespace luxbound {

struct Element {
  ConvexPolygon poly;  // 3 or 4 vertices
  Vec3 centre;
  int surface = -1;
  int parent = -1;
  int first_child = -1;      // children are first_child .. first_child + 3
  int root_polygon = -1;     // index of the input polygon it refines (never links to itself)
  bool is_source = false;    // emits or reflects
  bool is_occluder = false;  // blocks light (normal surfaces)
  // Radiosity (lm/m^2) bounds valid at every point, and an estimate.
  double b_min = 0, b_max = 0, b_est = 0;
  // Area average of b_max - b_min over the leaves below (its own width for a leaf): what
  // gathering from the leaves instead of this element would leave of its range.
  double b_leaf_width = 0;
  // Irradiance (lux) at every point of a leaf, all links of it and its ancestors included.
  double h_min = 0, h_max = 0, h_est = 0;
  // The range of the irradiance's mean over a leaf: [h_min, h_max], or narrower where the
  // residual scheme bounds it (surface averages are built from it).
  double h_mean_min = 0, h_mean_max = 0;
  bool leaf() const { return first_child < 0; }
};

class ElementTree {
 public:
  // Roots for every polygon of every surface; polygons with more than 4 vertices are fanned
  // into triangles first.
  explicit ElementTree(const Scene& scene);

  std::vector<Element>& elements() { return elements_; }
  const std::vector<Element>& elements() const { return elements_; }
  const std::vector<int>& roots() const { return roots_; }
  int polygon_count() const { return polygon_count_; }

  // Splits a leaf in four (midpoint subdivision); false when it is not a leaf or a child would
  // be degenerate.
  bool subdivide(int e);

 private:
  int add(const ConvexPolygon& p, int surface, int parent, int root_polygon, const Scene& scene);

  std::vector<Element> elements_;
  std::vector<int> roots_;
  int polygon_count_ = 0;
};

}  // namespace luxbound

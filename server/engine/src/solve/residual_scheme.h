// The second-order scheme of MATH.md 6 on the solver's hierarchy and links: a linear estimate
// of the irradiance on every leaf (collocation at its vertices, 6b), the residual of that
// estimate enclosed in split form on a grid of each leaf (6d), the source moments (6c), and
// error bounds from monotone sweeps that start at the constant scheme's valid bounds (6d).
// Its ranges hold on their own; the solver intersects them with the constant scheme's.
#pragma once

#include <array>
#include <functional>
#include <span>
#include <vector>

#include "luxbound/form_factor_bounds.h"
#include "luxbound/scene.h"
#include "luxbound/solve.h"
#include "oneapi/tbb/task_arena.h"
#include "src/hierarchy/element_tree.h"
#include "src/solve/link.h"
#include "src/visibility/scene_closure.h"

namespace luxbound {

struct ResidualPoint {
  Vec3 position, normal;
};

// Direct light from luminaires, which no link carries: per element, a range valid at every
// point and estimates at its vertices (in its polygon's order).
struct ElementDirect {
  Range range;
  std::array<double, 4> at_vertex{};
};

class DirectLight;

// Direct light on one leaf's residual grid (element_grid.h), kept between passes since it
// depends on the geometry alone: its estimates at the grid points and, per sub-triangle, a
// range valid at every point of it.
struct DirectGrid {
  int grid = 0;  // m, or 0: not computed
  std::vector<double> at_points;
  std::vector<Range> over_triangles;
};

struct ResidualInputs {
  const Scene& scene;
  const std::vector<Element>& elements;  // with the constant scheme's bounds, all valid
  const std::vector<Link>& links;
  const std::vector<std::vector<int>>& links_into;
  const std::vector<Link>& point_links;
  const std::vector<std::vector<int>>& links_of_point;
  std::span<const ResidualPoint> points;
  // Where the scene is proven closed around a leaf, its sources are centred (MATH.md 6d);
  // none: never. Per element, the closure's missing share, kept between passes (NaN: not
  // known yet); sized to `elements` when `closure` is given.
  const SceneClosure* closure = nullptr;
  std::vector<double>* missing_share = nullptr;
  std::span<const ElementDirect> direct = {};  // per element, or empty: no luminaires
  // The luminaires, for the grids (with `direct`), and a cache of the grids per element.
  const DirectLight* direct_light = nullptr;
  std::vector<DirectGrid>* direct_grids = nullptr;
};

struct ResidualOptions {
  int grid = 6;  // m: the residual is evaluated at an (m + 1) x (m + 1) grid of each leaf
  int max_estimate_passes = 8;
  BoundMethod method = BoundMethod::kExhaustive;  // for the sub-triangles at contact
  tbb::task_arena* arena = nullptr;
  std::function<bool()> stop;  // cancel or out of time: the result is then incomplete
};

struct ResidualRanges {
  bool complete = false;  // false when stopped: use none of it
  // Per element (leaves only for irradiance): ranges valid at every point (almost
  // everywhere, as the constant scheme's), lux and lm/m^2.
  std::vector<Range> irradiance, mean_irradiance, radiosity;
  std::vector<Range> points;  // per ResidualInputs::points
  // What refinement needs (6f), per element: the slope |g| of its radiosity estimate, the
  // width of its radiosity error bounds (B - l_B), and for leaves the width of their residual
  // enclosure (what splitting the leaf narrows).
  std::vector<double> slope, error_width, residual_width;
  int64_t form_factor_evaluations = 0;
  int64_t peak_bytes = 0;  // the most the pass held at once (its per-element and per-term tables)
};

ResidualRanges residual_ranges(const ResidualInputs& in, const ResidualOptions& options);

}  // namespace luxbound

// Where a scene is closed around a receiver (MATH.md 6d, "Closed rooms: centre the sources"):
// an upper bound, valid at every point y of a receiver, of the share of y's cosine-weighted
// hemisphere that meets no front face of a source: the back of a polygon, a polygon that
// neither emits nor reflects, or nothing at all. Where it is 0 the form factors from y to all
// sources sum to 1, so the residual scheme may centre its interpolation terms.
//
// The proof, from the scene's geometry (occluding polygons):
// - Shells: polygons whose every edge is matched by exactly one reversed edge of another
//   polygon (same end points, bit for bit; no T-junctions) form closed oriented surfaces.
//   A shell is kept only if its faces meet nowhere but along their matched edges and shared
//   corners (checked pair by pair); otherwise its polygons count as sheets. Two coincident
//   polygons of opposite orientation (a slab of no thickness) are a shell too.
// - For a receiver, every shell it is not part of must stay clear of it, and its winding
//   number at a point just in front of the receiver must say "outside a shell facing out"
//   or "inside a shell facing in"; at least one shell facing in must contain the receiver
//   (or be its own): then every ray from it meets a front face first, or a sheet.
// - A sheet (any other polygon) can show its back only to points behind its plane: those
//   receivers add the sheet's largest form factor seen from behind; polygons that are not
//   sources add theirs.
// Anything not proven gives 1 (the scheme then does not centre).
#pragma once

#include <vector>

#include "luxbound/form_factor_bounds.h"
#include "luxbound/polygon.h"
#include "luxbound/scene.h"

namespace luxbound {

class SceneClosure {
 public:
  // Scenes with more occluding polygons than this are not analysed (every bound is 1): the
  // pairwise checks grow like the square of the count.
  static constexpr int kMaxPolygons = 1024;

  SceneClosure(const Scene& scene, BoundMethod method);

  // For `r` (a triangle or quad inside input polygon `root_polygon`, numbered surface by
  // surface as ElementTree numbers them), in [0, 1].
  double missing_share_bound(const ConvexPolygon& r, int root_polygon) const;

  // The shell of each input polygon, or -1 (a sheet, or not occluding): for tests.
  const std::vector<int>& shell_of() const { return shell_of_; }

 private:
  struct Shell {
    std::vector<int> faces;
    double volume = 0;  // signed: > 0 faces out, < 0 faces in, 0 a slab of no thickness
  };
  void find_shells();
  bool embedded(const Shell& s) const;

  BoundMethod method_;
  bool usable_ = false;
  double tolerance_ = 0;                   // lengths, m: 1e-9 of the scene's diagonal
  std::vector<ConvexPolygon> polygons_;    // every input polygon
  std::vector<char> occluder_, source_;    // per input polygon
  std::vector<std::vector<int>> partner_;  // per input polygon and edge: the matched polygon
  std::vector<int> shell_of_;
  std::vector<Shell> shells_;
};

}  // namespace luxbound

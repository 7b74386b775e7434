// Direct illuminance from the scene's luminaires (issue 15). POINT: At a point it is exact up
// to rounding: the interpolated intensity, the cosine, r^2, and the visibility of the segment
// to the photometric centre, decided conservatively (within rounding of an occluder's edge or
// plane: [0, full]). Over an element it is a range valid at every point: the intensity's
// extremes over the element's cone of directions, cos/r^2 = h/r^3 between the nearest and
// farthest points, and the visibility class from the shaft between the centre and the
// element (fully hidden by one occluder: 0; possibly partly: [0, max]). AREA
// (area_direct_light.cpp): the same per piece of the subdivided opening, which points and
// elements refine adaptively; points get a range, no longer an exact value.
#pragma once

#include <array>
#include <span>
#include <utility>
#include <vector>

#include "luxbound/polygon.h"
#include "luxbound/scene.h"
#include "luxbound/solve.h"
#include "src/luminaire/luminaire_geometry.h"
#include "src/luminaire/opening_pieces.h"
#include "src/visibility/occluder_bvh.h"

namespace luxbound {

class DirectLight {
 public:
  // `occluders`: (root polygon id, polygon) of every occluding input polygon.
  DirectLight(const Scene& scene, std::vector<std::pair<int, ConvexPolygon>> occluders);
  DirectLight(const DirectLight&) = delete;
  DirectLight& operator=(const DirectLight&) = delete;

  bool empty() const { return luminaires_.empty(); }
  // At point x facing unit n, lux; occluders of root polygon `own` (a receiving element's
  // own polygon) are left out.
  Range at_point(const Vec3& x, const Vec3& n, int own = -1) const;
  // An estimate of at_point(x, n, own).estimate for less work (AREA: the midpoint rule over
  // 16 pieces, visibility from the opening's centre).
  double estimate_at_point(const Vec3& x, const Vec3& n, int own = -1) const;
  // Over an element (its polygon and root polygon id), lux: a range valid at every point,
  // and a range of the mean over the element, from the solid angle it subtends (the
  // integral of E over the element is that of I over its cone of directions).
  struct ElementRanges {
    Range at_points, mean;
  };
  ElementRanges over_element(const ConvexPolygon& poly, int own) const;

 private:
  struct Placed {
    const Luminaire* luminaire;
    PolarFrame frame;
    double scale;          // multiplier x maintenance factor
    OpeningFrame opening;  // AREA only
  };
  // How far AREA subdivides its opening for one receiver: at most `pieces` pieces, none
  // smaller than `smallest` (m), stopping once the range's width is below `relative` of its
  // upper bound.
  struct Subdivision {
    int pieces;
    double relative, smallest;
  };
  static Subdivision point_subdivision();  // for at_point
  enum class Visibility { kVisible, kHidden, kUnknown };
  Visibility point_visibility(const Vec3& x, const Vec3& light, int own) const;
  Visibility element_visibility(const ConvexPolygon& poly, const Vec3& light, int own) const;
  Range point_from(const Placed& p, const Vec3& x, const Vec3& n, int own) const;
  ElementRanges element_from(const Placed& p, const ConvexPolygon& poly, int own) const;
  // AREA (area_direct_light.cpp): the opening's pieces, bounded and subdivided adaptively.
  Visibility pair_visibility(std::span<const Vec3> receiver, std::span<const Vec3> source,
                             int own) const;
  Range area_piece_at_point(const Placed& p, const OpeningPiece& piece, const Vec3& x,
                            const Vec3& n, int own) const;
  ElementRanges area_piece_over_element(const Placed& p, const OpeningPiece& piece,
                                        const ConvexPolygon& poly, int own) const;
  Range area_at_point(const Placed& p, const Vec3& x, const Vec3& n, int own,
                      const Subdivision& s) const;
  double area_estimate(const Placed& p, const Vec3& x, const Vec3& n, int own) const;
  ElementRanges area_over_element(const Placed& p, const ConvexPolygon& poly, int own) const;

  std::vector<Placed> luminaires_;
  std::vector<ConvexPolygon> polygons_;
  std::vector<int> root_of_;
  std::vector<std::pair<int, const ConvexPolygon*>> items_;
  OccluderBvh bvh_;
};

}  // namespace luxbound

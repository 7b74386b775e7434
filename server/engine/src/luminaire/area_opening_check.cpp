#include "src/luminaire/area_opening_check.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "src/luminaire/opening_pieces.h"
#include "src/math/polygon_distance.h"

namespace luxbound {

absl::Status check_area_opening(const Scene& scene, size_t i) {
  const Luminaire& l = scene.luminaires[i];
  const std::string field = absl::StrCat("luminaires[", i, "]");
  const LuminousArea& o = l.opening;
  const bool sized = std::isfinite(o.length) && o.length > 0 &&
                     (o.disk || (std::isfinite(o.width) && o.width > 0));
  if (!sized) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ".model: AREA needs a luminous opening of non-zero area (length ",
                     o.length, " m, width ", o.width, " m)"));
  }
  const OpeningFrame f = opening_frame(l);
  const OpeningPiece whole = whole_opening(f);
  // Every piece's covering polygon lies within this of the whole opening's (a disk's sector
  // tangent polygons reach 2% of its radius beyond the disk).
  const double clearance = (f.disk ? 0.02 * f.length : 0) + 1e-6 * std::max(1.0, f.length);
  for (size_t s = 0; s < scene.surfaces.size(); ++s) {
    for (size_t k = 0; k < scene.surfaces[s].polygons.size(); ++k) {
      const ConvexPolygon& p = scene.surfaces[s].polygons[k];
      bool in_front = false;
      for (const Vec3& v : p.vertices) in_front = in_front || dot(f.normal, v - f.centre) > 0;
      if (!in_front) continue;  // behind or in the opening's plane: never lit by it
      if (distance_polygon_polygon(whole.cover, f.normal, p.vertices, p.normal) <= clearance) {
        return absl::InvalidArgumentError(absl::StrCat(
            field, ".position: the AREA opening comes within ", clearance, " m of surfaces[", s,
            "].polygons[", k, "] in front of it; move the luminaire off that surface"));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace luxbound

// Exact direct illuminance from a horizontal Lambertian emitter at a point facing up, behind
// horizontal occluders that do not overlap one another: M (F(emitter) - sum F(emitter ∩ shadow
// of each)), a shadow being an occluder's central projection from the point onto the
// emitter's plane. Occluders in one plane have shadows that do not overlap either, so the sum
// is exact.
#pragma once

#include <vector>

#include "luxbound/form_factor.h"
#include "luxbound/polygon.h"

namespace luxbound::testing {

inline double shadowed_irradiance(const Vec3& p, const ConvexPolygon& emitter,
                                  const std::vector<std::vector<Vec3>>& occluders, double m) {
  const double ze = emitter.vertices[0].z;
  double hidden = 0;
  for (const std::vector<Vec3>& occluder : occluders) {
    std::vector<Vec3> proj;
    for (const Vec3& v : occluder) proj.push_back(p + (v - p) * ((ze - p.z) / (v.z - p.z)));
    // Clip the emitter by the projected polygon's edges: inside is to the left of each edge
    // seen from the side around which the projection winds counter-clockwise.
    const Vec3 winding = newell_normal(proj);
    std::vector<Vec3> clip = emitter.vertices;
    for (size_t i = 0; i < proj.size() && !clip.empty(); ++i) {
      const Vec3 a = proj[i], b = proj[(i + 1) % proj.size()];
      const Vec3 inward = cross(winding, b - a);
      std::vector<Vec3> next;
      for (size_t k = 0; k < clip.size(); ++k) {
        const Vec3 u = clip[k], w = clip[(k + 1) % clip.size()];
        const double hu = dot(inward, u - a), hw = dot(inward, w - a);
        if (hu >= 0) next.push_back(u);
        if ((hu >= 0) != (hw >= 0)) next.push_back(u + (w - u) * (hu / (hu - hw)));
      }
      clip = next;
    }
    if (clip.size() >= 3) {
      auto part = make_convex_polygon(clip);
      if (part.ok()) hidden += point_form_factor(p, {0, 0, 1}, *part, Derivatives::kNone).F;
    }
  }
  return m * (point_form_factor(p, {0, 0, 1}, emitter, Derivatives::kNone).F - hidden);
}

}  // namespace luxbound::testing

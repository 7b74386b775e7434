// Closest front-facing hits of camera rays against every surface polygon of a scene, with
// Embree. Owns its Embree device and scene (released in the destructor).
#pragma once

#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "luxbound/embree_polygon_scene.h"
#include "luxbound/scene.h"
#include "luxbound/vec3.h"

namespace luxbound::render {

class PrimaryRays {
 public:
  // A polygon of the scene: facet ids number them surface by surface, polygon by polygon.
  // A polygon of a surface, or a photometric luminaire's outline (render/src/luminaire_outline.h;
  // surface and polygon -1).
  struct Facet {
    int surface = -1;
    int polygon = -1;  // index within the surface
    int luminaire = -1;
  };
  struct Hit {
    int facet = -1;  // -1: the ray hit nothing
    double t = 0;    // distance along the (unit) direction, m
  };

  // Errors: INVALID_ARGUMENT for a coordinate outside float range, FAILED_PRECONDITION if
  // Embree lacks filter functions or culls back faces itself, INTERNAL for Embree errors.
  static absl::StatusOr<PrimaryRays> build(const Scene& scene);

  PrimaryRays(PrimaryRays&&) noexcept;
  PrimaryRays& operator=(PrimaryRays&&) noexcept;
  PrimaryRays(const PrimaryRays&) = delete;
  PrimaryRays& operator=(const PrimaryRays&) = delete;
  ~PrimaryRays();

  // The closest polygon whose front faces the ray (back faces are skipped, so a camera
  // outside a room sees into it, and of two coincident back-to-back polygons the one facing
  // the camera wins). `direction` must be a unit vector.
  Hit closest_front_hit(const Vec3& origin, const Vec3& direction) const;

  const Facet& facet(int id) const { return facets_[id]; }
  int facet_count() const { return static_cast<int>(facets_.size()); }

 private:
  PrimaryRays() = default;

  EmbreePolygonScene embree_;  // polygon ids are facet ids
  std::vector<Facet> facets_;
  std::vector<Vec3> facet_normal_;  // front normals, for the back-face filter
};

}  // namespace luxbound::render

// An Embree device and committed scene of convex polygons: what the engine's occlusion
// queries (src/visibility/ray_scene.h) and the maps' camera rays (render/src/primary_rays.h)
// share. Embree's handles stay opaque, so this header needs no Embree include.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "luxbound/vec3.h"

struct RTCDeviceTy;
struct RTCSceneTy;

namespace luxbound {

// The one place where engine doubles become Embree floats (ARCHITECTURE.md).
float to_embree_float(double v);
// Whether `v` is finite and within float range, so to_embree_float keeps it finite.
bool fits_embree_float(double v);

// The first error Embree recorded on this thread since the last check, as an INTERNAL status
// naming `call`; OK when there is none.
absl::Status embree_status(RTCDeviceTy* device, const char* call);

class EmbreePolygonScene {
 public:
  // One triangle geometry of `polygons`, each fanned from its vertex 0 (so a polygon's
  // triangles meet on common float edges), in a ROBUST scene with context filter functions
  // enabled. The callers check that every polygon has 3 or more vertices within float range,
  // and name their own fields. Errors: INVALID_ARGUMENT when the vertices overflow Embree's
  // 32-bit indices, FAILED_PRECONDITION if the Embree build lacks filter functions or culls
  // back faces, INTERNAL for any Embree error.
  static absl::StatusOr<EmbreePolygonScene> build(std::span<const std::span<const Vec3>> polygons);

  EmbreePolygonScene() = default;  // no scene: scene() is null
  EmbreePolygonScene(EmbreePolygonScene&&) noexcept;
  EmbreePolygonScene& operator=(EmbreePolygonScene&&) noexcept;
  EmbreePolygonScene(const EmbreePolygonScene&) = delete;
  EmbreePolygonScene& operator=(const EmbreePolygonScene&) = delete;
  ~EmbreePolygonScene();

  RTCSceneTy* scene() const { return scene_.get(); }
  // Embree primID -> index into the `polygons` it was built from.
  const std::vector<int>& triangle_polygon() const { return triangle_polygon_; }

 private:
  struct DeviceRelease {
    void operator()(RTCDeviceTy* device) const;
  };
  struct SceneRelease {
    void operator()(RTCSceneTy* scene) const;
  };

  // Declared before scene_ so the scene is released first.
  std::unique_ptr<RTCDeviceTy, DeviceRelease> device_;
  std::unique_ptr<RTCSceneTy, SceneRelease> scene_;
  std::vector<int> triangle_polygon_;
};

}  // namespace luxbound

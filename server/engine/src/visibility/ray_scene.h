// An Embree ray-query scene of occluding convex polygons: segment visibility and sampled
// visible fractions. Estimates for testing and sampling baselines, never bounds: the geometry
// handed to Embree is float, so occlusion within float rounding of a surface is uncertain.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "luxbound/embree_polygon_scene.h"
#include "luxbound/polygon.h"

namespace luxbound {

// Thread safety: after build() the scene is immutable and Embree allows concurrent
// rtcOccluded1 queries on a committed scene, so segment_blocked() and visible_fraction()
// may be called from any number of threads at once; the ray counter is atomic. Moving or
// destroying a RayScene while it is being queried is not allowed.
class RayScene {
 public:
  // Builds the scene of `polygons`; polygon i has the id i (ignore_ids refer to these). Each
  // polygon is fanned into triangles from its vertex 0. Errors: INVALID_ARGUMENT for a polygon
  // with fewer than 3 vertices or a coordinate outside float range, FAILED_PRECONDITION if the
  // Embree build lacks filter functions or culls back faces, INTERNAL for any Embree error
  // (rtcGetDeviceError).
  static absl::StatusOr<RayScene> build(std::span<const ConvexPolygon> polygons);

  RayScene(RayScene&& other) noexcept;
  RayScene& operator=(RayScene&& other) noexcept;
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;
  ~RayScene();

  // True if a polygon whose id is not in `ignore_ids` crosses the segment (a, b) shrunk by
  // end_margin(a, b) at each end, so the surfaces the segment starts or ends on do not count
  // (unless it leaves them at a grazing angle: pass their ids in ignore_ids to be sure).
  // Ignored ids are skipped by a context filter function during one rtcOccluded1 call (not by
  // re-casting with rtcIntersect1); the list is scanned linearly, so keep it short.
  // False for a segment too short to resolve in float (2 * margin >= length) or non-finite.
  bool segment_blocked(const Vec3& a, const Vec3& b, std::span<const int> ignore_ids = {}) const;

  // The fraction of sample segments from `from` to `to` that are not blocked: n x n jittered
  // strata (n = samples_per_side, at least 1) on each polygon, area-uniform, the k-th point
  // of `from` joined to a seeded random permutation of the points of `to`, so n^2 segments.
  // Deterministic given `seed`. A Monte Carlo estimate, not a bound. Pass the ids of `from`
  // and `to` in ignore_ids when they are in the scene.
  double visible_fraction(const ConvexPolygon& from, const ConvexPolygon& to, int samples_per_side,
                          uint64_t seed, std::span<const int> ignore_ids = {}) const;

  // Distance trimmed from each end of a query segment: 16 float ulps of the larger of the
  // segment's length and its endpoints' coordinate magnitude, so that a segment starting on a
  // surface does not hit that surface's float image (and Embree's own rounding near tnear
  // and tfar is covered).
  static double end_margin(const Vec3& a, const Vec3& b);

  int polygon_count() const { return polygon_count_; }
  int64_t rays_cast() const { return rays_cast_.load(std::memory_order_relaxed); }

 private:
  RayScene() = default;

  EmbreePolygonScene embree_;
  int polygon_count_ = 0;
  mutable std::atomic<int64_t> rays_cast_{0};
};

}  // namespace luxbound

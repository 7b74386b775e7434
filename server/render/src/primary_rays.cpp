#include "render/src/primary_rays.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "render/src/luminaire_outline.h"

namespace luxbound::render {
namespace {

// Embree hands our context pointer to the filter, so the query's data rides behind it.
struct FrontContext {
  RTCIntersectContext embree;  // must stay the first member
  const int* triangle_facet;
  const Vec3* facet_normal;
};

// Rejects hits on back faces: a hit counts only if the ray meets the polygon's front.
void reject_back_faces(const RTCFilterFunctionNArguments* args) {
  const auto* q = reinterpret_cast<const FrontContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const Vec3& n = q->facet_normal[q->triangle_facet[RTCHitN_primID(args->hit, args->N, i)]];
    const double d = n.x * RTCRayN_dir_x(args->ray, args->N, i) +
                     n.y * RTCRayN_dir_y(args->ray, args->N, i) +
                     n.z * RTCRayN_dir_z(args->ray, args->N, i);
    if (!(d < 0)) args->valid[i] = 0;
  }
}

}  // namespace

PrimaryRays::PrimaryRays(PrimaryRays&&) noexcept = default;
PrimaryRays& PrimaryRays::operator=(PrimaryRays&&) noexcept = default;
PrimaryRays::~PrimaryRays() = default;

absl::StatusOr<PrimaryRays> PrimaryRays::build(const Scene& scene) {
  PrimaryRays r;
  std::vector<std::span<const Vec3>> shapes;
  for (size_t s = 0; s < scene.surfaces.size(); ++s) {
    const Surface& surface = scene.surfaces[s];
    for (size_t p = 0; p < surface.polygons.size(); ++p) {
      const ConvexPolygon& poly = surface.polygons[p];
      for (const Vec3& v : poly.vertices) {
        if (!fits_embree_float(v.x) || !fits_embree_float(v.y) || !fits_embree_float(v.z)) {
          return absl::InvalidArgumentError(
              absl::StrCat("surfaces[", s, "].polygons[", p, "]: a vertex is outside float range"));
        }
      }
      if (poly.vertices.size() < 3) continue;
      r.facets_.push_back({static_cast<int>(s), static_cast<int>(p)});
      r.facet_normal_.push_back(poly.normal);
      shapes.emplace_back(poly.vertices);
    }
  }
  std::vector<std::vector<Vec3>> outlines;
  outlines.reserve(scene.luminaires.size());
  for (size_t l = 0; l < scene.luminaires.size(); ++l) {
    outlines.push_back(luminaire_outline(scene.luminaires[l]));
    for (const Vec3& v : outlines.back()) {
      if (!fits_embree_float(v.x) || !fits_embree_float(v.y) || !fits_embree_float(v.z)) {
        return absl::InvalidArgumentError(
            absl::StrCat("luminaires[", l, "]: the opening is outside float range"));
      }
    }
    r.facets_.push_back({-1, -1, static_cast<int>(l)});
    r.facet_normal_.push_back(scene.luminaires[l].aim / norm(scene.luminaires[l].aim));
    shapes.emplace_back(outlines.back());
  }
  absl::StatusOr<EmbreePolygonScene> embree = EmbreePolygonScene::build(shapes);
  if (!embree.ok()) return embree.status();
  r.embree_ = std::move(*embree);
  return r;
}

PrimaryRays::Hit PrimaryRays::closest_front_hit(const Vec3& origin, const Vec3& direction) const {
  if (embree_.triangle_polygon().empty()) return {};
  FrontContext q;
  rtcInitIntersectContext(&q.embree);
  q.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // camera rays
  q.embree.filter = reject_back_faces;
  q.triangle_facet = embree_.triangle_polygon().data();
  q.facet_normal = facet_normal_.data();
  RTCRayHit rh;
  rh.ray.org_x = to_embree_float(origin.x);
  rh.ray.org_y = to_embree_float(origin.y);
  rh.ray.org_z = to_embree_float(origin.z);
  rh.ray.dir_x = to_embree_float(direction.x);
  rh.ray.dir_y = to_embree_float(direction.y);
  rh.ray.dir_z = to_embree_float(direction.z);
  rh.ray.tnear = 0;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.time = 0;
  rh.ray.mask = ~0u;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_.scene(), &q.embree, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  return {embree_.triangle_polygon()[rh.hit.primID], static_cast<double>(rh.ray.tfar)};
}

}  // namespace luxbound::render

#include "render/src/camera_view.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "render/src/plane_frame.h"
#include "render/src/polygon_index.h"
#include "render/src/primary_rays.h"

namespace luxbound::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 normalized(const Vec3& a) { return a / norm(a); }

// The elements of one scene polygon, located in that polygon's plane.
struct FacetElements {
  PlaneFrame frame;
  std::vector<Vec2> outline;  // the polygon's, in `frame` (none for a luminaire)
  double tolerance = 0;       // distance to its plane and outline that still counts as on it
  std::vector<int> elements;  // indices into SolveResult::elements
  std::vector<std::vector<Vec2>> polygons;
  std::optional<PolygonIndex> index;
};

// Which scene polygon an element refines: the one that faces the same way and whose plane
// and outline hold its centroid, else the nearest plane facing that way (else any).
// The solver lists leaves in the order it made them (unsplit polygons in order, the
// children of a split together), so the previous element's polygon and the one after it
// are tried first, then the polygon that a short ray back along the element's normal hits,
// and only then every polygon of the surface (which a 10^5-polygon surface cannot afford
// per element).
class FacetFinder {
 public:
  FacetFinder(const Scene& scene, const PrimaryRays& rays, const std::vector<int>& first_facet,
              const std::vector<FacetElements>& facets)
      : scene_(scene), rays_(rays), first_facet_(first_facet), facets_(facets) {}

  int find(const ElementSolution& e) {
    Vec3 c;
    for (const Vec3& v : e.vertices) c += v / static_cast<double>(e.vertices.size());
    const Vec3 n = cross(e.vertices[1] - e.vertices[0], e.vertices[2] - e.vertices[0]);
    const int first = first_facet_[e.surface];
    const int count = static_cast<int>(scene_.surfaces[e.surface].polygons.size());
    auto holds = [&](int f) {
      if (f < first || f >= first + count) return false;
      const FacetElements& fe = facets_[f];
      return dot(fe.frame.n, n) > 0 && std::fabs(fe.frame.height(c)) <= fe.tolerance &&
             convex_contains(fe.outline, fe.frame.to_plane(c), fe.tolerance);
    };
    if (holds(last_)) return last_;
    if (holds(last_ + 1)) return ++last_;
    const double size = norm(e.vertices[2] - e.vertices[0]);
    const Vec3 unit = n / norm(n);
    const PrimaryRays::Hit hit = rays_.closest_front_hit(c + unit * (1e-3 * size), -unit);
    if (hit.facet >= 0 && holds(hit.facet)) return last_ = hit.facet;
    int best = -1;
    double best_height = 1e300;
    for (int f = first; f < first + count; ++f) {
      if (holds(f)) return last_ = f;
      // Facing the other way counts as far: back-to-back polygons share a plane.
      const bool same_way = dot(facets_[f].frame.n, n) > 0;
      const double h = std::fabs(facets_[f].frame.height(c)) + (same_way ? 0 : 1e300);
      if (h < best_height || best < 0) {
        best_height = h;
        best = f;
      }
    }
    return best;
  }

 private:
  const Scene& scene_;
  const PrimaryRays& rays_;
  const std::vector<int>& first_facet_;
  const std::vector<FacetElements>& facets_;
  int last_ = -1;
};

}  // namespace

Vec3 CameraRig::direction(double x, double y) const {
  const double sx = (2 * x / width - 1) * tan_half_fov * aspect;
  const double sy = (1 - 2 * y / height) * tan_half_fov;
  return normalized(forward + right * sx + up * sy);
}

CameraRig camera_rig(const ViewSpec& view) {
  CameraRig rig;
  rig.position = view.position;
  rig.forward = normalized(view.look_at - view.position);
  rig.right = normalized(cross(rig.forward, view.up));
  rig.up = cross(rig.right, rig.forward);
  rig.tan_half_fov = std::tan(0.5 * view.vertical_fov_deg * kPi / 180);
  rig.width = view.width_px;
  rig.height = view.height_px;
  rig.aspect = static_cast<double>(view.width_px) / view.height_px;
  return rig;
}

absl::StatusOr<SampledView> sample_camera(const Scene& scene, const SolveResult& solution,
                                          const ViewSpec& view) {
  absl::StatusOr<PrimaryRays> rays = PrimaryRays::build(scene);
  if (!rays.ok()) return rays.status();

  std::vector<int> first_facet(scene.surfaces.size() + 1, 0);
  std::vector<FacetElements> facets(rays->facet_count());
  for (int f = 0; f < rays->facet_count(); ++f) {
    const PrimaryRays::Facet& id = rays->facet(f);
    if (id.luminaire >= 0) {
      const Luminaire& l = scene.luminaires[id.luminaire];
      facets[f].frame = frame_facing(l.position, l.aim / norm(l.aim));
      continue;
    }
    const ConvexPolygon& poly = scene.surfaces[id.surface].polygons[id.polygon];
    facets[f].frame = frame_facing(poly.vertices.front(), poly.normal);
    facets[f].outline = to_plane(facets[f].frame, poly.vertices);
    facets[f].tolerance = 1e-6 * poly.diameter;
    if (id.polygon == 0) first_facet[id.surface] = f;
  }
  FacetFinder finder(scene, *rays, first_facet, facets);
  for (int i = 0; i < static_cast<int>(solution.elements.size()); ++i) {
    const ElementSolution& e = solution.elements[i];
    if (e.surface < 0 || e.surface >= static_cast<int>(scene.surfaces.size())) continue;
    const int f = finder.find(e);
    if (f < 0) continue;
    facets[f].elements.push_back(i);
    facets[f].polygons.push_back(to_plane(facets[f].frame, e.vertices));
  }
  for (FacetElements& f : facets) {
    if (!f.elements.empty()) f.index.emplace(std::move(f.polygons));
  }

  const CameraRig rig = camera_rig(view);
  SampledView out;
  out.width = rig.width;
  out.height = rig.height;
  const size_t n = static_cast<size_t>(out.width) * out.height;
  out.kind.assign(n, PixelKind::kBackground);
  out.source.assign(n, -1);
  out.shade.assign(n, 0);
  out.facet.assign(n, -1);
  out.ranges.reserve(solution.elements.size());
  for (const ElementSolution& e : solution.elements) out.ranges.push_back(e.irradiance_lux);
  std::vector<bool> seen(solution.elements.size(), false);
  std::vector<int> near;

  for (int y = 0; y < rig.height; ++y) {
    for (int x = 0; x < rig.width; ++x) {
      const Vec3 d = rig.direction(x + 0.5, y + 0.5);
      const PrimaryRays::Hit hit = rays->closest_front_hit(rig.position, d);
      if (hit.facet < 0) continue;
      const size_t p = out.pixel(x, y);
      const FacetElements& fe = facets[hit.facet];
      out.facet[p] = hit.facet;
      const double cosine = std::fabs(dot(fe.frame.n, d));
      out.shade[p] = static_cast<uint8_t>(std::lround(255 * (0.3 + 0.6 * cosine)));
      if (rays->facet(hit.facet).luminaire >= 0) {  // a photometric luminaire: no elements
        out.kind[p] = PixelKind::kEmitter;
        continue;
      }
      const Surface& surface = scene.surfaces[rays->facet(hit.facet).surface];
      int element = -1;
      if (fe.index) {
        // The hit comes from float geometry: look a little beyond the polygon's outline too.
        const Vec2 q = fe.frame.to_plane(rig.position + d * hit.t);
        const int local = fe.index->find(q);
        if (local >= 0) {
          element = fe.elements[local];
        } else {
          const double r = 1e-5 * (hit.t + 1);
          near.clear();
          fe.index->candidates({q.x - r, q.y - r}, {q.x + r, q.y + r}, near);
          for (int c : near) {
            if (convex_contains(fe.index->polygon(c), q, r)) {
              element = fe.elements[c];
              break;
            }
          }
        }
      }
      out.source[p] = element;
      if (surface.exitance_lm_per_m2 > 0) {
        out.kind[p] = PixelKind::kEmitter;
      } else if (element >= 0) {
        out.kind[p] = PixelKind::kValue;
        if (!seen[element]) {
          seen[element] = true;
          out.scale_sources.push_back(element);
        }
      } else {
        out.kind[p] = PixelKind::kUnlit;
      }
    }
  }
  return out;
}

}  // namespace luxbound::render

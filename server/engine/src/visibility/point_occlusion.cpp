#include "src/visibility/point_occlusion.h"

#include <algorithm>
#include <cmath>

#include "luxbound/form_factor.h"
#include "luxbound/tangent_frame.h"
#include "src/math/convex2d.h"
#include "src/math/polygon_clip.h"
#include "src/math/polygon_distance.h"

namespace luxbound {
namespace {

enum class Shadow { kNone, kPartial, kFull, kUnknown };

struct ShadowPart {
  Shadow kind = Shadow::kUnknown;
  double f_hidden_lower = 0, f_hidden_upper = 1;  // bounds on F of source ∩ projection
};

ShadowPart shadow_of(const Vec3& p, const Vec3& n, const ConvexPolygon& s,
                     const ConvexPolygon& occ) {
  const Vec3 ns = s.normal;
  const double d = dot(ns, p - s.vertices[0]);  // > 0: p sees the source's front
  // Only the part of the occluder strictly between p and the source's plane can block.
  VertexBuffer<double> a, b;
  ClipResult c1 = clip_to_half_space<double>(occ.vertices, ns, dot(ns, s.vertices[0]), a.all());
  if (c1.size < 3) return {Shadow::kNone, 0, 0};
  // Occluder points within delta of p's level block only segments within
  // (delta / d) max|y - p| of p; with delta so small that this is less than p's distance to
  // the occluder, that slice is dropped, which keeps the projection bounded.
  const double dist = distance_point_polygon(p, occ.vertices, occ.normal);
  double reach = 0;
  for (const Vec3& v : s.vertices) reach = std::max(reach, norm(v - p));
  if (!(dist > 0)) return {};
  const double delta = 0.5 * d * dist / reach;
  ClipResult c2 = clip_to_half_space<double>(a.first(c1.size), -ns, -(dot(ns, p) - delta), b.all());
  if (c2.size < 3) return {Shadow::kNone, 0, 0};
  // Project from p onto the source's plane, in the source's 2-D frame.
  const TangentFrame f = TangentFrame::from_normal(ns);
  const Vec3 o = s.vertices[0];
  Polygon2 proj;
  for (size_t i = 0; i < c2.size; ++i) {
    const Vec3 y = b.v[i];
    const double h = dot(ns, y - o);
    if (!(d - h > 1e-9 * d)) return {};  // at p's level: the projection is unbounded
    proj.push_back(f.to_plane(p + (y - p) * (d / (d - h)), o));
  }
  if (signed_area(proj) < 0) std::reverse(proj.begin(), proj.end());
  Polygon2 hidden;
  for (const Vec3& v : s.vertices) hidden.push_back(f.to_plane(v, o));
  const double source_area = signed_area(hidden);
  for (size_t i = 0; i < proj.size() && hidden.size() >= 3; ++i) {
    const Vec2 a0 = proj[i], a1 = proj[(i + 1) % proj.size()];
    const Vec2 e = a1 - a0;
    hidden = clip_half_plane(hidden, {-e.y, e.x}, dot(Vec2{-e.y, e.x}, a0));
  }
  const double area = hidden.size() >= 3 ? signed_area(hidden) : 0;
  if (area <= 1e-12 * source_area) return {Shadow::kNone, 0, 0};
  std::vector<Vec3> h3;
  for (const Vec2& q : hidden) h3.push_back(f.from_plane(q, o));
  // The hidden piece's form factor, or, for a sliver the validator rejects, the kernel bound
  // area / (pi d^2) (every point of it is at least d from p).
  const double kernel_bound = area / (3.141592653589793 * d * d);
  auto part = make_convex_polygon(h3);
  if (!part.ok()) return {Shadow::kPartial, 0, kernel_bound};
  const PointFormFactor hf = point_form_factor(p, n, *part, Derivatives::kNone);
  const double lo = std::max(0.0, hf.F - hf.abs_error), hi = hf.F + hf.abs_error;
  const bool full = area >= source_area * (1 - 1e-12);
  return {full ? Shadow::kFull : Shadow::kPartial, lo, hi};
}

}  // namespace

PointVisibility point_visibility(const Vec3& p, const Vec3& n, const ConvexPolygon& source,
                                 double f, double f_err,
                                 std::span<const std::pair<int, const ConvexPolygon*>> candidates) {
  PointVisibility out;
  double hidden_sum = 0, hidden_max = 0;
  bool unknown = false;
  for (const auto& [id, occ] : candidates) {
    const ShadowPart s = shadow_of(p, n, source, *occ);
    switch (s.kind) {
      case Shadow::kNone:
        break;
      case Shadow::kFull:
        out.f_min = out.f_max = 0;
        out.blocking.clear();
        return out;
      case Shadow::kPartial:
        out.blocking.push_back(id);
        hidden_sum += s.f_hidden_upper;
        hidden_max = std::max(hidden_max, s.f_hidden_lower);
        break;
      case Shadow::kUnknown:
        out.blocking.push_back(id);
        unknown = true;
        break;
    }
  }
  out.f_max = std::max(0.0, std::min(1.0, f + f_err) - hidden_max);
  out.f_min = unknown ? 0 : std::clamp(f - f_err - hidden_sum, 0.0, out.f_max);
  return out;
}

}  // namespace luxbound

#include "src/visibility/element_occlusion.h"

#include <algorithm>
#include <cmath>

#include "luxbound/tangent_frame.h"
#include "src/math/convex2d.h"
#include "src/math/polygon_clip.h"

namespace luxbound {
namespace {

// Hull edges shorter than this fraction of the coordinates' size have no reliable direction.
constexpr double kShortHullEdge = 1e-9;

// q at least `margin` inside every edge of the counter-clockwise convex polygon.
bool well_inside(const Polygon2& convex_ccw, const Vec2& q, double margin) {
  for (size_t i = 0; i < convex_ccw.size(); ++i) {
    const Vec2 a = convex_ccw[i], b = convex_ccw[(i + 1) % convex_ccw.size()];
    if (cross(b - a, q - a) < margin * std::hypot(b.x - a.x, b.y - a.y)) return false;
  }
  return true;
}

}  // namespace

ElementShadow element_shadow(const ConvexPolygon& r, const ConvexPolygon& s,
                             const ConvexPolygon& occ, std::vector<Vec3>* penumbra,
                             std::vector<Vec3>* umbra) {
  const Vec3 ns = s.normal;
  // Only the occluder's part in front of the source and in front of the receiver can block.
  VertexBuffer<double> a, b;
  const ClipResult c1 =
      clip_to_half_space<double>(occ.vertices, ns, dot(ns, s.vertices[0]), a.all());
  if (c1.size < 3) return ElementShadow::kNone;
  const ClipResult c2 =
      clip_to_half_space<double>(a.first(c1.size), r.normal, dot(r.normal, r.vertices[0]), b.all());
  if (c2.size < 3) return ElementShadow::kNone;
  const TangentFrame f = TangentFrame::from_normal(ns);
  const Vec3 o = s.vertices[0];
  Polygon2 all_points;
  std::vector<Polygon2> per_vertex;
  for (const Vec3& v : r.vertices) {
    const double d = dot(ns, v - o);
    Polygon2 proj;
    for (size_t i = 0; i < c2.size; ++i) {
      const Vec3 y = b.v[i];
      const double h = dot(ns, y - o);
      if (!(d - h > 1e-9 * d)) return ElementShadow::kUnknown;
      proj.push_back(f.to_plane(v + (y - v) * (d / (d - h)), o));
    }
    all_points.insert(all_points.end(), proj.begin(), proj.end());
    per_vertex.push_back(convex_hull(proj));
  }
  Polygon2 src;
  for (const Vec3& v : s.vertices) src.push_back(f.to_plane(v, o));
  double scale = 0;
  for (const Vec2& q : src) scale = std::max({scale, std::fabs(q.x), std::fabs(q.y)});
  const double tol = 1e-12 * scale;
  // Penumbra: clip the source by the hull of every projected point, grown by the rounding
  // tolerance (only a clear miss may drop the occluder).
  // Occluder vertices on the source's plane project onto themselves from every receiver
  // vertex, leaving hull edges ~1e-16 long whose direction is rounding noise: clipping by
  // one of those can cut the whole source away. Skipping an edge only enlarges the region
  // clipped to, so short edges are skipped.
  const Polygon2 hull = convex_hull(all_points);
  double extent = scale;
  for (const Vec2& q : hull) extent = std::max({extent, std::fabs(q.x), std::fabs(q.y)});
  Polygon2 pen = src;
  for (size_t i = 0; i < hull.size() && pen.size() >= 3; ++i) {
    const Vec2 e = hull[(i + 1) % hull.size()] - hull[i];
    const double len = std::hypot(e.x, e.y);
    if (!(len > kShortHullEdge * extent)) continue;
    const Vec2 w{-e.y, e.x};
    pen = clip_half_plane(pen, w, dot(w, hull[i]) - tol * len);
  }
  if (pen.size() < 3 || signed_area(pen) <= 0) return ElementShadow::kNone;
  if (penumbra) {
    penumbra->clear();
    for (const Vec2& q : pen) penumbra->push_back(f.from_plane(q, o));
  }
  // Umbra: the source well inside every vertex's projection.
  bool full = true;
  for (const Polygon2& p : per_vertex) {
    full &= p.size() >= 3;
    for (const Vec2& q : src) full = full && well_inside(p, q, tol);
  }
  if (full) return ElementShadow::kFull;
  if (umbra) {
    // Clipped by every projection's edges moved inwards by a rounding margin, so that it only
    // ever shrinks; a projection with an edge too short for a reliable direction (occluder
    // vertices on the source's plane) leaves no umbra.
    const double margin = 1e-9 * extent;
    Polygon2 u = src;
    for (const Polygon2& p : per_vertex) {
      for (size_t i = 0; i < p.size() && u.size() >= 3; ++i) {
        const Vec2 e = p[(i + 1) % p.size()] - p[i];
        const double len = std::hypot(e.x, e.y);
        if (!(len > kShortHullEdge * extent)) u.clear();
        const Vec2 w{-e.y, e.x};
        u = clip_half_plane(u, w, dot(w, p[i]) + margin * len);
      }
      if (p.size() < 3) u.clear();
    }
    umbra->clear();
    if (u.size() >= 3 && signed_area(u) > 0)
      for (const Vec2& q : u) umbra->push_back(f.from_plane(q, o));
  }
  return ElementShadow::kPartial;
}

namespace {

// The source in its own plane's coordinates, and back.
struct SourcePlane {
  TangentFrame frame;
  Vec3 origin;
  Polygon2 poly;
  double scale = 0;  // largest coordinate: rounding margins are relative to it

  explicit SourcePlane(const ConvexPolygon& s)
      : frame(TangentFrame::from_normal(s.normal)), origin(s.vertices[0]) {
    for (const Vec3& v : s.vertices) poly.push_back(frame.to_plane(v, origin));
    for (const Vec2& q : poly) scale = std::max({scale, std::fabs(q.x), std::fabs(q.y)});
  }
  Polygon2 to_plane(const std::vector<Vec3>& points) const {
    Polygon2 out;
    for (const Vec3& v : points) out.push_back(frame.to_plane(v, origin));
    if (signed_area(out) < 0) std::reverse(out.begin(), out.end());
    return out;
  }
  std::optional<ConvexPolygon> to_polygon(const Polygon2& q) const {
    std::vector<Vec3> v3;
    for (const Vec2& p : q) v3.push_back(frame.from_plane(p, origin));
    auto p = make_convex_polygon(v3);
    if (!p.ok()) return std::nullopt;
    return *std::move(p);
  }
};

// The part [t0, t1] of segment a + t (b - a), t in [0, 1], inside the convex counter-clockwise
// polygon u; t0 > t1 when it misses.
std::pair<double, double> inside_interval(const Polygon2& u, const Vec2& a, const Vec2& b) {
  double t0 = 0, t1 = 1;
  for (size_t i = 0; i < u.size() && t0 <= t1; ++i) {
    const Vec2 e = u[(i + 1) % u.size()] - u[i];
    const Vec2 w{-e.y, e.x};  // inside: dot(w, q - u[i]) >= 0
    const double fa = dot(w, a - u[i]), fb = dot(w, b - u[i]);
    if (fa < 0 && fb < 0) return {1, 0};
    if (fa < 0) t0 = std::max(t0, fa / (fa - fb));
    if (fb < 0) t1 = std::min(t1, fa / (fa - fb));
  }
  return {t0, t1};
}

}  // namespace

std::optional<ConvexPolygon> maximal_emitter(const ConvexPolygon& s,
                                             const std::vector<std::vector<Vec3>>& umbras) {
  const SourcePlane plane(s);
  const Polygon2& src = plane.poly;
  const double scale = plane.scale, margin = 1e-9 * scale;
  Polygon2 keep = src;
  for (const auto& umbra3 : umbras) {
    if (umbra3.size() < 3) continue;
    const Polygon2 u = plane.to_plane(umbra3);
    // S \ U's extreme points: the source's vertices outside U and where U's boundary crosses
    // the source's (U's boundary inside S bends away from S \ U and adds none).
    std::vector<Vec2> outside;
    for (size_t i = 0; i < src.size(); ++i) {
      const Vec2 a = src[i], b = src[(i + 1) % src.size()];
      const auto [t0, t1] = inside_interval(u, a, b);
      if (t0 > t1) {
        outside.push_back(a);
        continue;
      }
      if (t0 > 0) {
        outside.push_back(a);
        outside.push_back(a + (b - a) * t0);
      }
      if (t1 < 1) outside.push_back(a + (b - a) * t1);
    }
    const Polygon2 hull = convex_hull(outside);
    if (hull.size() < 3) return std::nullopt;
    // Clipped by the hull grown by a rounding margin; edges too short for a reliable direction
    // are skipped. Both only enlarge what is kept.
    for (size_t i = 0; i < hull.size() && keep.size() >= 3; ++i) {
      const Vec2 e = hull[(i + 1) % hull.size()] - hull[i];
      const double len = std::hypot(e.x, e.y);
      if (!(len > kShortHullEdge * scale)) continue;
      const Vec2 w{-e.y, e.x};
      keep = clip_half_plane(keep, w, dot(w, hull[i]) - margin * len);
    }
  }
  if (keep.size() < 3 || !(signed_area(keep) < signed_area(src) * (1 - 1e-9))) return std::nullopt;
  return plane.to_polygon(keep);
}

std::optional<ConvexPolygon> minimal_emitter(const ConvexPolygon& s,
                                             const std::vector<std::vector<Vec3>>& penumbras) {
  const SourcePlane plane(s);
  Polygon2 keep = plane.poly;
  const double margin = 1e-9 * plane.scale;  // stay clear of each penumbra by more than rounding
  for (const auto& pen3 : penumbras) {
    const Polygon2 pen = plane.to_plane(pen3);
    Polygon2 best;
    double best_area = 0;
    for (size_t i = 0; i < pen.size(); ++i) {
      const Vec2 a = pen[i], e = pen[(i + 1) % pen.size()] - a;
      const double len = std::hypot(e.x, e.y);
      if (!(len > 0)) continue;
      // The right of edge i (outside the counter-clockwise penumbra), `margin` away from it.
      const Vec2 w{e.y / len, -e.x / len};
      Polygon2 part = clip_half_plane(keep, w, dot(w, a) + margin);
      const double area = part.size() >= 3 ? signed_area(part) : 0;
      if (area > best_area) {
        best_area = area;
        best = std::move(part);
      }
    }
    if (!(best_area > 0)) return std::nullopt;
    keep = std::move(best);
  }
  return plane.to_polygon(keep);
}

}  // namespace luxbound

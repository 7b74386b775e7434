#include "src/math/convex2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace luxbound {

Polygon2 clip_half_plane(const Polygon2& poly, const Vec2& w, double c) {
  Polygon2 out;
  const size_t m = poly.size();
  for (size_t i = 0; i < m; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % m];
    const double ha = dot(w, a) - c, hb = dot(w, b) - c;
    if (ha >= 0) out.push_back(a);
    if ((ha >= 0) != (hb >= 0)) out.push_back(a + (b - a) * (ha / (ha - hb)));
  }
  return out;
}

double signed_area(std::span<const Vec2> poly) {
  double s = 0;
  for (size_t i = 0; i < poly.size(); ++i) s += cross(poly[i], poly[(i + 1) % poly.size()]);
  return s / 2;
}

Polygon2 convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  Polygon2 h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

Rectangle2 min_area_rectangle(std::span<const Vec2> hull) {
  Rectangle2 best;
  double best_area = std::numeric_limits<double>::infinity();
  const size_t m = hull.size();
  for (size_t i = 0; i < m; ++i) {
    Vec2 u = hull[(i + 1) % m] - hull[i];
    const double len = std::hypot(u.x, u.y);
    if (!(len > 0)) continue;
    u = u * (1 / len);
    const Vec2 v{-u.y, u.x};
    double lo_u = std::numeric_limits<double>::infinity(), hi_u = -lo_u, lo_v = lo_u, hi_v = -lo_u;
    for (const Vec2& p : hull) {
      lo_u = std::min(lo_u, dot(u, p));
      hi_u = std::max(hi_u, dot(u, p));
      lo_v = std::min(lo_v, dot(v, p));
      hi_v = std::max(hi_v, dot(v, p));
    }
    const double area = (hi_u - lo_u) * (hi_v - lo_v);
    if (area < best_area) {
      best_area = area;
      best.u = u;
      best.half_u = (hi_u - lo_u) / 2;
      best.half_v = (hi_v - lo_v) / 2;
      best.centre = u * ((lo_u + hi_u) / 2) + v * ((lo_v + hi_v) / 2);
    }
  }
  if (m == 1 || !std::isfinite(best_area)) {  // a single point: a degenerate rectangle there
    best.centre = hull.empty() ? Vec2{} : hull[0];
    best.u = {1, 0};
  }
  return best;
}

}  // namespace luxbound

#include "src/bounds/geometric_bound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "luxbound/polygon.h"
#include "src/math/convex2d.h"
#include "src/math/polygon_clip.h"

namespace luxbound {
namespace {

constexpr double kRoundingMargin = 1e-12;
// An emitter whose lowest point is below this fraction of its highest is split in a strip
// near the plane (kernel-bounded) and the rest (projected).
constexpr double kTouchingRatio = 1e-3;
constexpr std::array<double, 3> kStripFractions = {1.0 / 32, 1.0 / 8, 1.0 / 2};

double polygon_area(std::span<const Vec3> v, const Vec3& n) {
  return 0.5 * std::fabs(dot(n, newell_normal(v)));
}

// The projection construction for an emitter strictly above the plane (z_min > 0).
double projected_bound(const PolygonRef& r, const TangentFrame& f, std::span<const Vec3> e) {
  const Vec3 o = r.vertices[0];
  std::vector<double> z(e.size());
  double z_min = std::numeric_limits<double>::infinity(), z_max = 0;
  for (size_t i = 0; i < e.size(); ++i) {
    z[i] = dot(f.n, e[i] - o);
    z_min = std::min(z_min, z[i]);
    z_max = std::max(z_max, z[i]);
  }
  double best = 1;
  for (double h : {z_min, std::sqrt(z_min * z_max), z_max}) {
    std::vector<Vec2> pts;
    double scale = 0;
    for (const Vec3& v : r.vertices) {
      const Vec2 pv = f.to_plane(v, o);
      for (size_t i = 0; i < e.size(); ++i) {
        const Vec2 pe = f.to_plane(e[i], o);
        pts.push_back(pv + (pe - pv) * (h / z[i]));
        scale = std::max({scale, std::fabs(pts.back().x), std::fabs(pts.back().y)});
      }
    }
    const Rectangle2 k = min_area_rectangle(convex_hull(pts));
    // Grow K slightly so that rounding in the projections cannot leave a point outside it.
    const double grow = kRoundingMargin * (scale + h);
    best = std::min(best, centred_rectangle_form_factor(k.half_u + grow, k.half_v + grow, h));
  }
  return best;
}

}  // namespace

double centred_rectangle_form_factor(double a, double b, double h) {
  const double x = a / h, y = b / h;
  const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
  const double f =
      (2 / std::numbers::pi) * (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy));
  return std::min(1.0, f * (1 + kRoundingMargin));
}

std::optional<double> geometric_upper_bound(const PolygonRef& r, const TangentFrame& f,
                                            const PolygonRef& e) {
  const Vec3 o = r.vertices[0];
  double z_min = std::numeric_limits<double>::infinity(), z_max = 0;
  for (const Vec3& v : e.vertices) {
    z_min = std::min(z_min, dot(f.n, v - o));
    z_max = std::max(z_max, dot(f.n, v - o));
  }
  if (!(z_max > 0)) return 0.0;
  if (z_min > kTouchingRatio * z_max) return projected_bound(r, f, e.vertices);

  std::optional<double> best;
  std::array<Vec3, kMaxPolygonVertices + 1> top, low;
  for (double fraction : kStripFractions) {
    const double delta = fraction * z_max;
    const double plane = dot(f.n, o) + delta;
    const ClipResult t = clip_to_half_space<double>(e.vertices, f.n, plane, top);
    const ClipResult l = clip_to_half_space<double>(e.vertices, -f.n, -plane, low);
    if (t.size < 3 || l.size < 3) continue;
    const std::span<const Vec3> low_part(low.data(), l.size);
    const PolygonRef strip{low_part, e.normal, polygon_area(low_part, e.normal)};
    const double strip_bound = kernel_upper_bound(r, strip);
    if (!std::isfinite(strip_bound)) return std::nullopt;  // the emitter meets the receiver
    const double bound =
        projected_bound(r, f, std::span<const Vec3>(top.data(), t.size)) + strip_bound;
    best = std::min(best.value_or(1.0), bound);
  }
  return best;
}

}  // namespace luxbound

#include "src/visibility/shaft.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace luxbound {
namespace {

struct Interval {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

}  // namespace

bool separated_from_shaft(std::span<const Vec3> a, std::span<const Vec3> b,
                          std::span<const Vec3> occ, const Vec3& occ_normal) {
  double scale = 0;
  for (auto set : {a, b, occ})
    for (const Vec3& v : set) scale = std::max(scale, max_abs(v));
  auto separates = [&](const Vec3& axis) {
    const double len = norm(axis);
    if (!(len > 0)) return false;
    const Vec3 d = axis / len;
    Interval hull, o;
    for (const Vec3& v : a) hull.add(dot(d, v));
    for (const Vec3& v : b) hull.add(dot(d, v));
    for (const Vec3& v : occ) o.add(dot(d, v));
    // Rounding in the projections is ~1e-15 of the coordinates: within that they touch.
    const double tol = 1e-12 * scale;
    return o.lo >= hull.hi - tol || o.hi <= hull.lo + tol;
  };
  if (separates(occ_normal)) return true;
  auto edges = [](std::span<const Vec3> p, size_t i) { return p[(i + 1) % p.size()] - p[i]; };
  for (auto [p, q] : {std::pair{a, b}, std::pair{b, a}}) {
    if (separates(newell_normal(p))) return true;
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec3 e = edges(p, i);
      for (const Vec3& v : q) {
        if (separates(cross(e, v - p[i]))) return true;
      }
      for (size_t j = 0; j < occ.size(); ++j) {
        if (separates(cross(e, edges(occ, j)))) return true;
      }
    }
  }
  return false;
}

}  // namespace luxbound

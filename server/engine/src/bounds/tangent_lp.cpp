#include "src/bounds/tangent_lp.h"

#include <cmath>
#include <limits>
#include <vector>

namespace luxbound {
namespace {

double envelope(std::span<const Affine2> fs, const Vec2& p) {
  double v = std::numeric_limits<double>::infinity();
  for (const Affine2& f : fs) v = std::min(v, f.at(p));
  return v;
}

bool inside(std::span<const Vec2> poly, const Vec2& p, double tol) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    if (cross(e, p - poly[i]) < -tol * std::hypot(e.x, e.y)) return false;
  }
  return true;
}

}  // namespace

LpMaximum max_of_min(std::span<const Vec2> poly, std::span<const Affine2> fs) {
  LpMaximum best{-std::numeric_limits<double>::infinity(), {}};
  auto consider = [&](const Vec2& p) {
    const double v = envelope(fs, p);
    if (v > best.value) best = {v, p};
  };
  for (const Vec2& p : poly) consider(p);
  const size_t m = poly.size(), n = fs.size();
  double diam = 0;
  for (const Vec2& a : poly)
    for (const Vec2& b : poly) diam = std::max(diam, std::hypot(a.x - b.x, a.y - b.y));
  // Crossings f_j = f_k on each polygon edge.
  for (size_t e = 0; e < m; ++e) {
    const Vec2 a = poly[e], b = poly[(e + 1) % m];
    for (size_t j = 0; j < n; ++j) {
      for (size_t k = j + 1; k < n; ++k) {
        const double da = fs[j].at(a) - fs[k].at(a), db = fs[j].at(b) - fs[k].at(b);
        if ((da > 0) != (db > 0) && da != db) consider(a + (b - a) * (da / (da - db)));
      }
    }
  }
  // Interior points where three functions are equal.
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      for (size_t k = j + 1; k < n; ++k) {
        const Vec2 w1 = fs[i].w - fs[j].w, w2 = fs[i].w - fs[k].w;
        const double c1 = fs[j].c - fs[i].c, c2 = fs[k].c - fs[i].c;
        const double det = cross(w1, w2);
        if (std::fabs(det) <= 1e-300) continue;
        const Vec2 p{(c1 * w2.y - c2 * w1.y) / det, (w1.x * c2 - w2.x * c1) / det};
        if (std::isfinite(p.x) && std::isfinite(p.y) && inside(poly, p, 1e-12 * diam)) consider(p);
      }
    }
  }
  return best;
}

}  // namespace luxbound

// The luminaire model evaluated from scratch for tests: the photometric angles of a direction
// from the placement (written here, not taken from the engine), and a bilinear table lookup
// by linear scan, 0 outside the table.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "luxbound/scene.h"
#include "support/random_geometry.h"

namespace luxbound::testing {

struct ReferenceTable {
  photometry::PhotometricType type = photometry::PhotometricType::kC;
  std::vector<double> az, pol;          // as IntensityDistribution takes them
  std::vector<std::vector<double>> cd;  // cd[az][pol]
};

inline double reference_lookup(const ReferenceTable& t, double a, double p) {
  if (p < t.pol.front() || p > t.pol.back()) return 0;
  size_t j = 0;
  while (j + 2 < t.pol.size() && p > t.pol[j + 1]) ++j;
  const double s = (p - t.pol[j]) / (t.pol[j + 1] - t.pol[j]);
  auto plane = [&](size_t i) { return (1 - s) * t.cd[i][j] + s * t.cd[i][j + 1]; };
  if (t.az.size() == 1) return plane(0);
  if (a < t.az.front() || a > t.az.back()) return 0;
  size_t i = 0;
  while (i + 2 < t.az.size() && a > t.az[i + 1]) ++i;
  const double u = (a - t.az[i]) / (t.az[i + 1] - t.az[i]);
  return (1 - u) * plane(i) + u * plane(i + 1);
}

// I towards unit direction w from a luminaire aimed along `aim` with C0 (type B: H = 90)
// along `c0`, times `scale`.
inline double reference_intensity(const ReferenceTable& t, Vec3 aim, Vec3 c0, const Vec3& w) {
  aim = aim / norm(aim);
  c0 = c0 - aim * dot(c0, aim);
  c0 = c0 / norm(c0);
  const Vec3 up = -aim, side = cross(up, c0);
  const double x = dot(w, c0), y = dot(w, side), z = dot(w, up);
  constexpr double deg = 180 / std::numbers::pi;
  if (t.type == photometry::PhotometricType::kC) {
    const double gamma = std::acos(std::clamp(-z, -1.0, 1.0)) * deg;
    double c = std::atan2(y, x) * deg;
    if (c < 0) c += 360;
    return reference_lookup(t, c, gamma);
  }
  const double h = std::atan2(x, -z) * deg, v = std::asin(std::clamp(y, -1.0, 1.0)) * deg;
  return reference_lookup(t, h, v);
}

// A random table for the random-placement tests: type C (70%: 30 or 45 degree planes, polar
// angles to 90 or 180) or B, a fifth of the values 0, the rest up to 5000 cd.
inline ReferenceTable random_table(RandomGeometry& g) {
  ReferenceTable t;
  if (g.chance(0.7)) {
    t.type = photometry::PhotometricType::kC;
    const double step = g.chance(0.5) ? 30 : 45;
    for (double a = 0; a <= 360; a += step) t.az.push_back(a);
    const double top = g.chance(0.5) ? 90 : 180;
    for (double p = 0; p <= top; p += 15) t.pol.push_back(p);
  } else {
    t.type = photometry::PhotometricType::kB;
    for (double a = -90; a <= 90; a += 30) t.az.push_back(a);
    for (double p = -90; p <= 90; p += 22.5) t.pol.push_back(p);
  }
  t.cd.assign(t.az.size(), std::vector<double>(t.pol.size()));
  for (auto& plane : t.cd)
    for (double& v : plane) v = g.chance(0.2) ? 0 : g.uniform(0, 5000);
  if (t.type == photometry::PhotometricType::kC) t.cd.back() = t.cd.front();
  return t;
}

}  // namespace luxbound::testing

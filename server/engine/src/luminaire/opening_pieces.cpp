#include "src/luminaire/opening_pieces.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace luxbound {
namespace {

constexpr double kPi = std::numbers::pi;
// The whole disk is covered by a circumscribed and holds an inscribed regular polygon.
constexpr int kDiskSides = 16;
// Sectors are at most this wide (radians), so their tangent polygons stay close.
constexpr double kWidestSector = kPi / 8;
// Covers grow and inner polygons shrink by this relative margin against rounding.
constexpr double kMargin = 1e-12;

Vec3 at(const OpeningFrame& f, double a, double b) { return f.centre + f.along * a + f.across * b; }
Vec3 polar(const OpeningFrame& f, double r, double phi) {
  return at(f, r * std::cos(phi), r * std::sin(phi));
}

OpeningPiece bare_piece(double s0, double s1, double t0, double t1, double weight) {
  OpeningPiece p;
  p.s0 = s0;
  p.s1 = s1;
  p.t0 = t0;
  p.t1 = t1;
  p.weight = weight;
  return p;
}

double diameter_of(const std::vector<Vec3>& v) {
  double d = 0;
  for (const Vec3& a : v)
    for (const Vec3& b : v) d = std::max(d, norm(a - b));
  return d;
}

OpeningPiece rectangle_piece(const OpeningFrame& f, double s0, double s1, double t0, double t1) {
  OpeningPiece p = bare_piece(s0, s1, t0, t1, (s1 - s0) * (t1 - t0) / f.area);
  p.cover = {at(f, s0, t0), at(f, s1, t0), at(f, s1, t1), at(f, s0, t1)};
  p.inner = p.cover;
  p.centre = at(f, (s0 + s1) / 2, (t0 + t1) / 2);
  p.diameter = diameter_of(p.cover);
  return p;
}

// The annular sector r in [s0, s1], angle in [t0, t1] (at most kWidestSector): covered by
// the quadrilateral whose outer edge is tangent to the outer circle, and holding the one
// whose inner edge is tangent to the inner circle.
OpeningPiece sector_piece(const OpeningFrame& f, double s0, double s1, double t0, double t1) {
  const double radius = f.length / 2;
  OpeningPiece p =
      bare_piece(s0, s1, t0, t1, (t1 - t0) / 2 * (s1 * s1 - s0 * s0) / (kPi * radius * radius));
  const double c = std::cos((t1 - t0) / 2);
  const double outer = s1 / c * (1 + kMargin), inner_s0 = s0 / c * (1 + kMargin);
  const double inner_s1 = s1 * (1 - kMargin);
  if (s0 == 0) {
    p.cover = {f.centre, polar(f, outer, t0), polar(f, outer, t1)};
    p.inner = {f.centre, polar(f, inner_s1, t0), polar(f, inner_s1, t1)};
  } else {
    p.cover = {polar(f, s0 * (1 - kMargin), t0), polar(f, outer, t0), polar(f, outer, t1),
               polar(f, s0 * (1 - kMargin), t1)};
    if (inner_s0 < inner_s1) {
      p.inner = {polar(f, inner_s0, t0), polar(f, inner_s1, t0), polar(f, inner_s1, t1),
                 polar(f, inner_s0, t1)};
    }
  }
  p.centre = polar(f, (s0 + s1) / 2, (t0 + t1) / 2);
  p.diameter = diameter_of(p.cover);
  return p;
}

}  // namespace

OpeningFrame opening_frame(const Luminaire& l) {
  OpeningFrame f;
  f.normal = l.aim / norm(l.aim);
  const Vec3 x = l.c0 - f.normal * dot(l.c0, f.normal);
  f.along = x / norm(x);
  f.across = cross(f.normal, f.along);
  f.centre = l.position;
  f.length = l.opening.length;
  f.width = l.opening.disk ? l.opening.length : l.opening.width;
  f.disk = l.opening.disk;
  f.area = f.disk ? kPi * f.length * f.length / 4 : f.length * f.width;
  return f;
}

OpeningPiece whole_opening(const OpeningFrame& f) {
  if (!f.disk) return rectangle_piece(f, -f.length / 2, f.length / 2, -f.width / 2, f.width / 2);
  const double radius = f.length / 2;
  OpeningPiece p = bare_piece(0, radius, 0, 2 * kPi, 1);
  const double out = radius / std::cos(kPi / kDiskSides) * (1 + kMargin);
  for (int k = 0; k < kDiskSides; ++k) {
    const double phi = 2 * kPi * k / kDiskSides;
    p.cover.push_back(polar(f, out, phi));
    p.inner.push_back(polar(f, radius * (1 - kMargin), phi));
  }
  p.centre = f.centre;
  p.diameter = diameter_of(p.cover);
  return p;
}

std::vector<OpeningPiece> split_piece(const OpeningFrame& f, const OpeningPiece& p) {
  if (!f.disk) {
    const double sm = (p.s0 + p.s1) / 2, tm = (p.t0 + p.t1) / 2;
    if (p.s1 - p.s0 >= p.t1 - p.t0) {
      return {rectangle_piece(f, p.s0, sm, p.t0, p.t1), rectangle_piece(f, sm, p.s1, p.t0, p.t1)};
    }
    return {rectangle_piece(f, p.s0, p.s1, p.t0, tm), rectangle_piece(f, p.s0, p.s1, tm, p.t1)};
  }
  if (p.t1 - p.t0 > 1.5 * kWidestSector) {  // the whole disk: sixteen sectors
    std::vector<OpeningPiece> out;
    const int n = static_cast<int>(std::round(2 * kPi / kWidestSector));
    for (int k = 0; k < n; ++k)
      out.push_back(sector_piece(f, p.s0, p.s1, 2 * kPi * k / n, 2 * kPi * (k + 1) / n));
    return out;
  }
  const double sm = (p.s0 + p.s1) / 2, tm = (p.t0 + p.t1) / 2;
  if (p.s1 - p.s0 >= p.s1 * (p.t1 - p.t0)) {
    return {sector_piece(f, p.s0, sm, p.t0, p.t1), sector_piece(f, sm, p.s1, p.t0, p.t1)};
  }
  return {sector_piece(f, p.s0, p.s1, p.t0, tm), sector_piece(f, p.s0, p.s1, tm, p.t1)};
}

}  // namespace luxbound

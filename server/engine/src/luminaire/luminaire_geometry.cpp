#include "src/luminaire/luminaire_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

namespace luxbound {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;
// Angles computed here carry errors of a few ulps of pi; this covers them many times over.
constexpr double kAngleMargin = 1e-9;  // degrees
// Within this angle (degrees) of the pole, an azimuth is not trusted: every azimuth is taken.
constexpr double kPoleAngle = 1e-6;

// An azimuth's rounding grows as 1 / sin(polar) towards the pole (degrees, with room).
double azimuth_margin(double polar_lo, double polar_hi) {
  const double s = std::min(std::sin(polar_lo / kDeg), std::sin(polar_hi / kDeg));
  return kAngleMargin + 1e-12 / std::max(s, 1e-300);
}

Vec3 unit(const Vec3& v) { return v / norm(v); }

double angle_between(const Vec3& a, const Vec3& b) {  // degrees, a and b of any length
  return std::atan2(norm(cross(a, b)), dot(a, b)) * kDeg;
}

// The least angle (degrees) from unit `p` to the great-circle arc from a to b (the short way).
double angle_to_arc(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double ends = std::min(angle_between(p, a), angle_between(p, b));
  const Vec3 n = cross(a, b);
  const double len = norm(n);
  if (!(len > 1e-12 * norm(a) * norm(b))) return ends;
  const Vec3 m = n / len;
  const Vec3 q = p - m * dot(p, m);  // p's projection onto the arc's plane
  if (dot(cross(a, q), m) >= 0 && dot(cross(q, b), m) >= 0)
    return std::min(ends, std::atan2(std::fabs(dot(p, m)), norm(q)) * kDeg);
  return ends;
}

// The cosine of the least angle from unit `p` to the short great-circle arc from unit a to b
// (as angle_to_arc, without its trigonometry: for ranking arcs).
double arc_cosine(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double ends = std::max(dot(p, a), dot(p, b));
  const Vec3 n = cross(a, b);
  const double len = norm(n);
  if (!(len > 1e-12)) return ends;
  const Vec3 m = n / len;
  const Vec3 q = p - m * dot(p, m);
  if (dot(cross(a, q), m) >= 0 && dot(cross(q, b), m) >= 0) return std::max(ends, norm(q));
  return ends;
}

// Whether the ray from `from` along `d` meets the polygon, or comes within rounding of it
// (true is the safe answer).
bool ray_may_hit(const Vec3& from, const Vec3& d, std::span<const Vec3> v, const Vec3& n) {
  const double den = dot(n, d);
  const double h = dot(n, v[0] - from);
  double scale = norm(d);
  for (const Vec3& x : v) scale = std::max(scale, norm(x - from));
  if (std::fabs(den) <= 1e-12 * norm(d)) return std::fabs(h) <= 1e-9 * scale;
  const double t = h / den;
  if (t < -1e-9 * scale) return false;
  const Vec3 x = from + d * t;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec3& a = v[i];
    const Vec3& b = v[(i + 1) % v.size()];
    // Inside is to the left of each edge (counter-clockwise about n).
    if (dot(cross(b - a, x - a), n) < -1e-9 * scale * norm(b - a)) return false;
  }
  return true;
}

// Whether the projections of `a` and `b` along `axis_normal` onto its plane (coordinates
// along u and v) may overlap: no separating direction among their edges' directions and
// normals clears them by more than `margin`.
bool projections_may_overlap(std::span<const Vec3> a, std::span<const Vec3> b, const Vec3& u,
                             const Vec3& v, double margin) {
  auto flat = [&](std::span<const Vec3> p) {
    std::vector<Vec2> out;
    for (const Vec3& x : p) out.push_back({dot(x, u), dot(x, v)});
    return out;
  };
  const std::vector<Vec2> pa = flat(a), pb = flat(b);
  std::vector<Vec2> axes;
  for (const std::vector<Vec2>* p : {&pa, &pb}) {
    for (size_t i = 0; i + 1 < p->size() || (p->size() > 2 && i < p->size()); ++i) {
      const Vec2 e = (*p)[(i + 1) % p->size()] - (*p)[i];
      if (e.x == 0 && e.y == 0) continue;
      axes.push_back(e);
      axes.push_back({-e.y, e.x});
    }
  }
  for (const Vec2& axis : axes) {
    const double len = std::hypot(axis.x, axis.y);
    auto extent = [&](const std::vector<Vec2>& p) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Vec2& x : p) {
        const double s = (x.x * axis.x + x.y * axis.y) / len;
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      return std::pair{lo, hi};
    };
    const auto [alo, ahi] = extent(pa);
    const auto [blo, bhi] = extent(pb);
    if (ahi < blo - margin || bhi < alo - margin) return false;
  }
  return true;
}

}  // namespace

PolarFrame polar_frame(const Luminaire& l) {
  const Vec3 aim = unit(l.aim);
  const Vec3 x = unit(l.c0 - aim * dot(l.c0, aim));
  const Vec3 up = -aim;
  const Vec3 y = cross(up, x);
  if (l.distribution->type() == photometry::PhotometricType::kC) {
    return {photometry::PhotometricType::kC, aim, x, y};
  }
  return {photometry::PhotometricType::kB, y, aim, x};
}

TableAngles table_angles(const PolarFrame& f, const Vec3& w) {
  const double az = std::atan2(dot(w, f.u90), dot(w, f.u0)) * kDeg;
  const double polar = angle_between(f.pole, w);
  if (f.type == photometry::PhotometricType::kC) return {az < 0 ? az + 360 : az, polar};
  return {az, 90 - polar};
}

AngleBox direction_box(const PolarFrame& f, const Vec3& w) {
  const double polar = angle_between(f.pole, w);
  const double az = std::atan2(dot(w, f.u90), dot(w, f.u0)) * kDeg;
  const double m = azimuth_margin(polar, polar);
  AngleBox b{az - m, az + m, std::max(0.0, polar - kAngleMargin),
             std::min(180.0, polar + kAngleMargin), polar < kPoleAngle || polar > 180 - kPoleAngle};
  return b;
}

namespace {

// The azimuth interval of `directions` (none on the pole's line, so their azimuths span less
// than 180 degrees), widened by the margin of b's polar range; full when nearly edge-on about
// the axis, where the interval is not to be trusted.
void set_azimuth_span(const PolarFrame& f, std::span<const Vec3> directions, AngleBox& b) {
  const double ref = std::atan2(dot(directions[0], f.u90), dot(directions[0], f.u0)) * kDeg;
  double lo = 0, hi = 0;
  for (const Vec3& d : directions) {
    double delta = std::atan2(dot(d, f.u90), dot(d, f.u0)) * kDeg - ref;
    if (delta > 180) delta -= 360;
    if (delta <= -180) delta += 360;
    lo = std::min(lo, delta);
    hi = std::max(hi, delta);
  }
  if (hi - lo >= 179) {
    b.full_azimuth = true;
  } else {
    const double m = azimuth_margin(b.pol_lo, b.pol_hi);
    b.az_lo = ref + lo - m;
    b.az_hi = ref + hi + m;
  }
}

}  // namespace

AngleBox polygon_box(const PolarFrame& f, const Vec3& from, std::span<const Vec3> vertices,
                     const Vec3& n) {
  AngleBox b;
  const bool pole_in = ray_may_hit(from, f.pole, vertices, n);
  const bool anti_in = ray_may_hit(from, -f.pole, vertices, n);
  double near = 180, far = 180;  // least angles to the pole and to its antipode
  for (size_t i = 0; i < vertices.size(); ++i) {
    const Vec3 a = vertices[i] - from, c = vertices[(i + 1) % vertices.size()] - from;
    near = std::min(near, angle_to_arc(f.pole, unit(a), unit(c)));
    far = std::min(far, angle_to_arc(-f.pole, unit(a), unit(c)));
  }
  b.pol_lo = pole_in ? 0 : std::max(0.0, near - kAngleMargin);
  b.pol_hi = anti_in ? 180 : std::min(180.0, 180 - far + kAngleMargin);
  b.full_azimuth = pole_in || anti_in || b.pol_lo < kPoleAngle || b.pol_hi > 180 - kPoleAngle;
  if (!b.full_azimuth) {
    // The pole's line misses the polygon, so the azimuths of its points form an interval
    // shorter than 180 degrees spanned by the vertices.
    std::vector<Vec3> directions;
    for (const Vec3& v : vertices) directions.push_back(v - from);
    set_azimuth_span(f, directions, b);
  }
  return b;
}

AngleBox difference_box(const PolarFrame& f, std::span<const Vec3> to, std::span<const Vec3> from) {
  const AngleBox every{0, 0, 0, 180, true};
  // The set of differences is the convex hull of these; its edges are among the segments
  // between the differences of one end and the two ends of an edge of the other.
  const size_t nt = to.size(), nf = from.size();
  std::vector<Vec3> g(nt * nf);
  double scale = 0, least = std::numeric_limits<double>::infinity();
  double along_lo = least, along_hi = -least;
  for (size_t i = 0; i < nt; ++i) {
    for (size_t j = 0; j < nf; ++j) {
      g[i * nf + j] = to[i] - from[j];
      scale = std::max(scale, norm(g[i * nf + j]));
      least = std::min(least, norm(g[i * nf + j]));
      along_lo = std::min(along_lo, dot(g[i * nf + j], f.pole));
      along_hi = std::max(along_hi, dot(g[i * nf + j], f.pole));
    }
  }
  if (!(least > 1e-9 * scale)) return every;
  std::vector<std::pair<Vec3, Vec3>> edges;
  for (size_t i = 0; i < nt; ++i) {
    for (size_t j = 0; j < nf; ++j) {
      const Vec3 a = unit(g[i * nf + j]);
      edges.push_back({a, unit(g[i * nf + (j + 1) % nf])});
      if (nt > 1) edges.push_back({a, unit(g[((i + 1) % nt) * nf + j])});
    }
  }
  // The arcs nearest the pole and its antipode, chosen by the cosine of their least angle
  // (no trigonometry), then measured exactly; a choice that rounding may have swapped costs
  // at most the slack below.
  size_t nearest = 0, farthest = 0;
  double near_cos = -2, far_cos = -2;
  for (size_t k = 0; k < edges.size(); ++k) {
    const auto& [a, b] = edges[k];
    if (dot(a, b) < -0.5) return every;  // nearly opposite directions: do not trust an arc
    const double c = arc_cosine(f.pole, a, b), d = arc_cosine(-f.pole, a, b);
    if (c > near_cos) near_cos = c, nearest = k;
    if (d > far_cos) far_cos = d, farthest = k;
  }
  auto slack = [](double angle) {  // degrees: cosines within 1e-15 of each other
    return 2e-15 / std::max(std::sin(angle / kDeg), 1e-300) * kDeg;
  };
  double near = angle_to_arc(f.pole, edges[nearest].first, edges[nearest].second);
  double far = angle_to_arc(-f.pole, edges[farthest].first, edges[farthest].second);
  near = near < 1e-4 ? 0 : near - slack(near);
  far = far < 1e-4 ? 0 : far - slack(far);
  // The pole's line meets the differences only where the projections along it overlap.
  const bool line_in = projections_may_overlap(to, from, f.u0, f.u90, 1e-9 * scale);
  const bool pole_in = line_in && along_hi > -1e-9 * scale;
  const bool anti_in = line_in && along_lo < 1e-9 * scale;
  AngleBox b;
  b.pol_lo = pole_in ? 0 : std::max(0.0, near - kAngleMargin);
  b.pol_hi = anti_in ? 180 : std::min(180.0, 180 - far + kAngleMargin);
  b.full_azimuth = pole_in || anti_in || b.pol_lo < kPoleAngle || b.pol_hi > 180 - kPoleAngle;
  if (!b.full_azimuth) set_azimuth_span(f, g, b);
  return b;
}

photometry::IntensityRange intensity_over(const photometry::IntensityDistribution& d,
                                          const AngleBox& box) {
  const bool c = d.type() == photometry::PhotometricType::kC;
  const double az_lo = box.full_azimuth ? (c ? 0 : -180) : box.az_lo;
  const double az_hi = box.full_azimuth ? (c ? 360 : 180) : box.az_hi;
  if (c) return d.range(az_lo, az_hi, box.pol_lo, box.pol_hi);
  // Type B azimuths are in [-180, 180]: a box across +-180 is two.
  const double v_lo = 90 - box.pol_hi, v_hi = 90 - box.pol_lo;
  if (az_hi > 180 || az_lo < -180) {
    const double shift = az_hi > 180 ? -360 : 360;
    const auto a = d.range(std::max(az_lo, -180.0), std::min(az_hi, 180.0), v_lo, v_hi);
    const auto b =
        d.range(std::max(az_lo + shift, -180.0), std::min(az_hi + shift, 180.0), v_lo, v_hi);
    return {std::min(a.min, b.min), std::max(a.max, b.max)};
  }
  return d.range(az_lo, az_hi, v_lo, v_hi);
}

}  // namespace luxbound

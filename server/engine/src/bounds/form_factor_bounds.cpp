// The five bound methods of MATH.md section 2 behind one entry point.
#include "luxbound/form_factor_bounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "absl/strings/str_cat.h"
#include "luxbound/form_factor.h"
#include "luxbound/tangent_frame.h"
#include "src/bounds/geometric_bound.h"
#include "src/bounds/kernel_bound.h"
#include "src/bounds/tangent_lp.h"
#include "src/math/convex2d.h"
#include "src/math/polygon_clip.h"
#include "src/math/polygon_distance.h"

namespace luxbound {
namespace {

constexpr double kRelativeMargin = 1e-12;  // outward inflation of every bound (MATH.md 2g)
// Omega (where the maximum may lie) with less than this fraction of the receiver's area is
// a degenerate set on constraint boundaries: the maximum is at a vertex.
constexpr double kEmptyOmegaArea = 1e-12;
// Receiver and emitter closer than this fraction of their sizes are treated as touching.
constexpr double kTouching = 1e-12;
// Closer than this (but not touching), F can dip far below its vertex values between them:
// the 10^6-pair validity sweep found dips of 4e-8 and 6e-8 at gaps of 7e-8 and 3e-7
// (relative), and one from 2e-5 to 6e-11 where a receiver edge passes 1e-10 from the
// emitter's edge between its vertices. Such pairs take the conjecture-free lower bound and
// kContactMargin more on the upper side. (The contact rule's inset does not apply: F changes
// on the scale of the gap, which may be below the inset.) The inset receivers of touching
// pairs are this close too; they keep the contact rule's own margin.
constexpr double kNearContact = 1e-6;

struct Setup {
  const ConvexPolygon& receiver;
  const ConvexPolygon& emitter;
  TangentFrame frame;
  Polygon2 r2;  // receiver in frame coordinates, origin at vertex 0
  std::array<Vec3, kMaxPolygonVertices + 1> clipped;  // emitter part in front of the receiver
  size_t clipped_size = 0;
  double clipped_area = 0;
  bool straddles = false;  // receiver on both sides of the emitter's plane
  bool touching = false;   // receiver and emitter meet: F is discontinuous there

  PolygonRef receiver_ref() const { return {receiver.vertices, receiver.normal, receiver.area}; }
  PolygonRef emitter_ref() const {
    return {std::span<const Vec3>(clipped.data(), clipped_size), emitter.normal, clipped_area};
  }
};

// F, gradient and restricted Hessian at the receiver's vertices, and, once concavity is in
// question, at its edge midpoints and centroid too.
struct Samples {
  static constexpr int kMax = 9;
  std::array<Vec2, kMax> pos{};
  std::array<RestrictedFormFactor, kMax> at{};
  int n = 0;      // vertices: samples [0, n)
  int total = 0;  // all samples taken
  bool any_singular = false;
  double f_min = 1, f_max = 0;             // over the vertices
  double f_err = 0, g_err = 0, g_sum = 0;  // over every sample
  bool all_negative_definite = true;       // over every sample

  void add(const Setup& s, const Vec3& x, Derivatives what) {
    const PointFormFactor f = point_form_factor(x, s.receiver.normal, s.emitter, what);
    pos[total] = s.frame.to_plane(x, s.receiver.vertices[0]);
    const RestrictedFormFactor& r = at[total++] = restrict_to_plane(f, s.frame);
    any_singular |= r.singular;
    f_err = std::max(f_err, r.abs_error);
    g_err = std::max(g_err, r.grad_abs_error);
    g_sum += std::hypot(r.grad.x, r.grad.y);
    all_negative_definite &= r.negative_definite();
  }
};

Samples sample_vertices(const Setup& s, Derivatives what) {
  Samples v;
  v.n = static_cast<int>(s.receiver.vertices.size());
  for (const Vec3& x : s.receiver.vertices) {
    v.add(s, x, what);
    v.f_min = std::min(v.f_min, v.at[v.total - 1].F);
    v.f_max = std::max(v.f_max, v.at[v.total - 1].F);
  }
  return v;
}

// C1 (the concave region is convex) is false: the sweep found receivers whose vertex
// Hessians are all negative definite while F is convex along an edge between them (see
// tests/engine/bounds/concavity_counterexample_test.cpp). Concavity is therefore trusted only
// when the Hessian is also negative definite at every edge midpoint and at the centroid.
bool concave_at_interior_samples(const Setup& s, Samples& v) {
  const auto& r = s.receiver.vertices;
  Vec3 centroid;
  for (int j = 0; j < v.n; ++j) {
    v.add(s, (r[j] + r[(j + 1) % v.n]) * 0.5, Derivatives::kHessian);
    centroid += r[j] / v.n;
  }
  v.add(s, centroid, Derivatives::kHessian);
  return v.all_negative_definite && !v.any_singular;
}

double diameter(const Polygon2& p) {
  double d = 0;
  for (const Vec2& a : p)
    for (const Vec2& b : p) d = std::max(d, std::hypot(a.x - b.x, a.y - b.y));
  return d;
}

// U2: from vertex j, F can only grow into {p : g_j.(p - v_j) >= 0}; the maximum is at a
// vertex unless the receiver meets all these half-planes in a set of positive area.
bool maximum_at_vertex(const Setup& s, const Samples& v) {
  Polygon2 omega = s.r2;
  for (int j = 0; j < v.n && omega.size() >= 3; ++j) {
    const Vec2 g = v.at[j].grad;
    omega = clip_half_plane(omega, g, dot(g, s.r2[j]));
  }
  return omega.size() < 3 || signed_area(omega) <= kEmptyOmegaArea * s.receiver.area;
}

// Under concavity F lies below its tangent plane at every sample.
std::vector<Affine2> tangent_planes(const Samples& v) {
  std::vector<Affine2> t;
  for (int k = 0; k < v.total; ++k)
    t.push_back({v.at[k].F - dot(v.at[k].grad, v.pos[k]), v.at[k].grad});
  return t;
}

// Rounding allowance of an LP value over the receiver: positions err by ~eps * diameter.
double lp_margin(const Setup& s, const Samples& v) {
  const double d = diameter(s.r2);
  return v.f_err + 2 * v.g_err * d + kRelativeMargin * v.g_sum * d;
}

Affine2 affine_through(const Vec2& p0, const Vec2& p1, const Vec2& p2, double f0, double f1,
                       double f2) {
  const Vec2 a = p1 - p0, b = p2 - p0;
  const double det = cross(a, b);
  const Vec2 w{((f1 - f0) * b.y - (f2 - f0) * a.y) / det,
               (a.x * (f2 - f0) - b.x * (f1 - f0)) / det};
  return {f0 - dot(w, p0), w};
}

// The secant of the linear bound lives on a fan around the centroid over the ring of
// vertices and edge midpoints (v0, m01, v1, m12, ...): 2n triangles, all sample points used.
struct SecantFan {
  std::array<Vec2, Samples::kMax> pts{};  // [0, ring) the ring, [ring] the centroid
  int ring = 0;
};

SecantFan secant_fan(std::span<const Vec2> v) {
  SecantFan f;
  const int n = static_cast<int>(v.size());
  f.ring = 2 * n;
  Vec2 c;
  for (int j = 0; j < n; ++j) {
    f.pts[2 * j] = v[j];
    f.pts[2 * j + 1] = (v[j] + v[(j + 1) % n]) * 0.5;
    c = c + v[j] * (1.0 / n);
  }
  f.pts[f.ring] = c;
  return f;
}

// Sample index (Samples order: vertices, midpoints, centroid) of fan point k.
int sample_of_fan_point(int k, int n) {
  if (k == 2 * n) return 2 * n;
  return k % 2 == 0 ? k / 2 : n + k / 2;
}

// Linear bounds (paper 4.3.2): F >= secant S (concavity puts F above every chord) and
// F <= min_k T_k over the sample tangent planes, so F - S <= max_p (min_k T_k(p) - S(p)) =
// E_FF, one LP per fan triangle.
void add_linear_bound(const Setup& s, const Samples& v, FormFactorBounds& out) {
  const double margin = lp_margin(s, v);
  const SecantFan fan = secant_fan(s.r2);
  for (int k = 0; k <= fan.ring; ++k) {
    out.secant_F[k] = std::max(0.0, v.at[sample_of_fan_point(k, v.n)].F - margin);
  }
  const std::vector<Affine2> planes = tangent_planes(v);
  double e_ff = 0;
  for (int k = 0; k < fan.ring; ++k) {
    const int k1 = (k + 1) % fan.ring;
    const int corner[3] = {fan.ring, k, k1};
    const Vec2 p[3] = {fan.pts[corner[0]], fan.pts[corner[1]], fan.pts[corner[2]]};
    const Affine2 secant = affine_through(p[0], p[1], p[2], out.secant_F[corner[0]],
                                          out.secant_F[corner[1]], out.secant_F[corner[2]]);
    // Every tangent plane bounds F everywhere; the triangle's own three are the tight ones
    // there, and a 3-plane LP is far cheaper than a 9-plane one.
    std::array<Affine2, 3> gap;
    for (int c = 0; c < 3; ++c) {
      const Affine2& t = planes[sample_of_fan_point(corner[c], v.n)];
      gap[c] = {t.c - secant.c, t.w - secant.w};
    }
    e_ff = std::max(e_ff, max_of_min(p, gap).value);
  }
  out.linear_error = std::max(0.0, e_ff + margin);
}

// The always-valid bounds: kernel lower (unless only the upper is wanted; then 0),
// min(geometric, kernel upper, lune) upper.
enum class Want { kBoth, kUpperOnly };
void conjecture_free_bounds(const Setup& s, FormFactorBounds& out, BoundPath path_if_kernel,
                            Want want = Want::kBoth) {
  const PolygonRef r = s.receiver_ref(), e = s.emitter_ref();
  const std::optional<double> geo = geometric_upper_bound(r, s.frame, e);
  const double kernel = kernel_upper_bound(r, e);
  out.min = want == Want::kBoth ? kernel_lower_bound(r, e) : 0;
  // Every direction to the emitter lies in the lune between the receiver's horizon and the
  // emitter's plane, whose form factor is (1 + cos(angle between n_R and -n_S)) / 2.
  const double lune = std::min(1.0, (1 - dot(s.receiver.normal, s.emitter.normal)) / 2 + 1e-15);
  out.max = std::min(lune, kernel);
  out.path = path_if_kernel;
  if (geo && *geo < out.max) {
    out.max = *geo;
    if (path_if_kernel == BoundPath::kKernel) out.path = BoundPath::kGeometric;
  }
}

void finish(double margin, FormFactorBounds& out) {
  out.min = std::max(0.0, out.min - margin - kRelativeMargin * out.min);
  out.max = std::min(1.0, out.max + margin + kRelativeMargin * out.max + 1e-300);
}

}  // namespace

std::string_view to_string(BoundMethod m) {
  switch (m) {
    case BoundMethod::kExhaustive:
      return "exhaustive";
    case BoundMethod::kLinear:
      return "linear";
    case BoundMethod::kCertified:
      return "certified";
    case BoundMethod::kSimple:
      return "simple";
    case BoundMethod::kLischinski:
      return "lischinski";
  }
  return "?";
}

std::optional<BoundMethod> parse_bound_method(std::string_view name) {
  for (BoundMethod m : {BoundMethod::kExhaustive, BoundMethod::kLinear, BoundMethod::kCertified,
                        BoundMethod::kSimple, BoundMethod::kLischinski}) {
    if (name == to_string(m)) return m;
  }
  return std::nullopt;
}

std::string_view to_string(BoundPath p) {
  switch (p) {
    case BoundPath::kNotFacing:
      return "not_facing";
    case BoundPath::kVertexMax:
      return "vertex_max";
    case BoundPath::kConcavityLp:
      return "concavity_lp";
    case BoundPath::kGeometric:
      return "geometric";
    case BoundPath::kKernel:
      return "kernel";
    case BoundPath::kSingularFallback:
      return "singular_fallback";
    case BoundPath::kSampled:
      return "sampled";
  }
  return "?";
}

namespace {

absl::StatusOr<FormFactorBounds> bounds_of(const ConvexPolygon& receiver,
                                           const ConvexPolygon& emitter, BoundMethod method,
                                           bool contact_inset);

// Where the receiver touches the emitter, F jumps: it is 0 on the emitter's plane but tends
// to a positive limit from inside the receiver. Radiosity only integrates F, so element bounds
// need to hold almost everywhere, not on the contact line itself. The receiver shrunk towards
// its centroid by kContactInset x its size no longer touches, and the vertex methods apply to
// it; kContactMargin covers the thin strip left out, where F differs from the inset
// receiver's boundary values by about kContactInset x log(1/kContactInset).
constexpr double kContactInset = 1e-9;
constexpr double kContactMargin = 1e-6;

absl::StatusOr<FormFactorBounds> bounds_away_from_contact(const ConvexPolygon& receiver,
                                                          const ConvexPolygon& emitter,
                                                          BoundMethod method) {
  Vec3 centroid;
  for (const Vec3& v : receiver.vertices) centroid += v / receiver.vertices.size();
  std::vector<Vec3> inset;
  for (const Vec3& v : receiver.vertices) inset.push_back(v + (centroid - v) * kContactInset);
  absl::StatusOr<ConvexPolygon> shrunk = make_convex_polygon(inset, "receiver");
  if (!shrunk.ok()) return shrunk.status();
  absl::StatusOr<FormFactorBounds> b = bounds_of(*shrunk, emitter, method, true);
  if (!b.ok()) return b;
  b->min = std::max(0.0, b->min - kContactMargin);
  b->max = std::min(1.0, b->max + kContactMargin);
  if (b->linear_error) *b->linear_error += kContactMargin;
  for (double& f : b->secant_F) f = std::max(0.0, f - kContactMargin);
  b->contact = true;
  return b;
}

absl::StatusOr<FormFactorBounds> bounds_of(const ConvexPolygon& receiver,
                                           const ConvexPolygon& emitter, BoundMethod method,
                                           bool contact_inset) {
  const int n = static_cast<int>(receiver.vertices.size());
  if (n != 3 && n != 4) {
    return absl::InvalidArgumentError(
        absl::StrCat("receiver: has ", n, " vertices, bounds need a triangle or a quad"));
  }
  FormFactorBounds out;
  out.guaranteed = method != BoundMethod::kLischinski;
  Setup s{receiver, emitter, TangentFrame::from_normal(receiver.normal), {}, {}, 0, 0, false};

  // Receiver wholly at or behind the one-sided emitter, or emitter wholly behind the receiver.
  // "Reaching" a plane allows for rounding: a shared edge moved by a rigid motion is off the
  // other plane by ~1e-17 either way.
  const double reach = kTouching * (receiver.diameter + emitter.diameter);
  const double near = kNearContact * (receiver.diameter + emitter.diameter);
  bool any_front = false, any_behind = false, receiver_reaches_plane = false;
  for (const Vec3& v : receiver.vertices) {
    const double h = dot(emitter.normal, v - emitter.vertices[0]);
    any_front |= h > 0;
    any_behind |= h < 0;
    receiver_reaches_plane |= h <= near;
  }
  bool emitter_reaches_plane = false;
  for (const Vec3& v : emitter.vertices) {
    emitter_reaches_plane |= dot(receiver.normal, v - receiver.vertices[0]) <= near;
  }
  const ClipResult clip = clip_to_half_space<double>(
      emitter.vertices, receiver.normal, dot(receiver.normal, receiver.vertices[0]), s.clipped);
  s.clipped_size = clip.size;
  if (!any_front || clip.size < 3) {
    out.min = out.max = 0;
    out.path = BoundPath::kNotFacing;
    return out;
  }
  s.straddles = any_behind;
  // They can only meet (or nearly) where each reaches the other's plane; then measure.
  bool near_contact = false;
  if (receiver_reaches_plane && emitter_reaches_plane) {
    const double gap = distance_polygon_polygon(receiver.vertices, receiver.normal,
                                                emitter.vertices, emitter.normal);
    s.touching = gap <= reach;
    near_contact = gap <= near;
  }
  s.clipped_area =
      clip.cut ? 0.5 * norm(newell_normal(std::span<const Vec3>(s.clipped.data(), clip.size)))
               : emitter.area;
  for (const Vec3& v : receiver.vertices) s.r2.push_back(s.frame.to_plane(v, receiver.vertices[0]));

  if (method == BoundMethod::kCertified) {
    conjecture_free_bounds(s, out, BoundPath::kKernel);
    finish(0, out);
    return out;
  }
  if (method == BoundMethod::kLischinski) {
    Vec3 centre;
    for (const Vec3& v : receiver.vertices) centre += v / n;
    out.min = 1;
    out.max = 0;
    for (int j = 0; j <= n; ++j) {
      const Vec3& x = j < n ? receiver.vertices[j] : centre;
      const double f = point_form_factor(x, receiver.normal, emitter, Derivatives::kNone).F;
      out.min = std::min(out.min, f);
      out.max = std::max(out.max, f);
    }
    out.path = BoundPath::kSampled;
    return out;
  }

  if (s.touching && !contact_inset) return bounds_away_from_contact(receiver, emitter, method);
  const bool uses_hessian = method != BoundMethod::kSimple;
  Samples v = sample_vertices(s, uses_hessian ? Derivatives::kHessian : Derivatives::kGradient);
  if (v.any_singular || s.touching) {
    conjecture_free_bounds(s, out, BoundPath::kSingularFallback);
    finish(0, out);
    return out;
  }
  // U1, U2: the minimum is at a vertex; a receiver reaching behind the emitter has F = 0
  // there. Vertices behind have zero gradient and Hessian, so they constrain nothing below
  // and are never negative definite.
  out.min = s.straddles ? 0 : v.f_min;
  double margin = v.f_err;
  const bool at_vertex = maximum_at_vertex(s, v);
  const bool wants_concavity = method == BoundMethod::kLinear || !at_vertex;
  const bool concave = uses_hessian && v.all_negative_definite && wants_concavity &&
                       concave_at_interior_samples(s, v);
  if (at_vertex) {
    out.max = v.f_max;
    out.path = BoundPath::kVertexMax;
  } else if (concave) {
    out.max = std::max(v.f_max, max_of_min(s.r2, tangent_planes(v)).value);
    out.path = BoundPath::kConcavityLp;
    margin = lp_margin(s, v);
  } else {
    FormFactorBounds upper;
    conjecture_free_bounds(s, upper, BoundPath::kKernel, Want::kUpperOnly);
    out.max = std::max(v.f_max, upper.max);
    out.path = upper.path;
  }
  if (method == BoundMethod::kLinear && concave) add_linear_bound(s, v, out);
  finish(margin, out);
  if (near_contact && !contact_inset) {
    FormFactorBounds safe;
    conjecture_free_bounds(s, safe, out.path);
    finish(0, safe);
    out.min = std::min(out.min, safe.min);
    out.max = std::min(1.0, out.max + kContactMargin);
    out.linear_error.reset();  // its secant rests on the vertex values
  }
  return out;
}

}  // namespace

absl::StatusOr<FormFactorBounds> form_factor_bounds(const ConvexPolygon& receiver,
                                                    const ConvexPolygon& emitter,
                                                    BoundMethod method) {
  return bounds_of(receiver, emitter, method, false);
}

namespace {

// The receiver's secant fan in its tangent frame, for evaluating S at points.
struct PlaneFan {
  TangentFrame frame;
  Vec3 origin;
  SecantFan fan;
  double scale = 0;  // the receiver's diameter in the plane

  explicit PlaneFan(const ConvexPolygon& receiver)
      : frame(TangentFrame::from_normal(receiver.normal)), origin(receiver.vertices[0]) {
    std::array<Vec2, 4> v2{};
    const int n = static_cast<int>(receiver.vertices.size());
    for (int j = 0; j < n; ++j) v2[j] = frame.to_plane(receiver.vertices[j], origin);
    fan = secant_fan(std::span<const Vec2>(v2.data(), n));
    scale = diameter(Polygon2(v2.begin(), v2.begin() + n));
  }
  Vec2 to_plane(const Vec3& p) const { return frame.to_plane(p, origin); }
};

// Where q lies in the fan, as weights over the three fan points of the triangle that contains
// it best: a point near a fan edge is interpolated in its own triangle, never extrapolated
// from a neighbour's (the secant has a kink there). nullopt for a point outside the receiver.
struct FanWeights {
  std::array<int, 3> fan{};
  std::array<double, 3> weight{};
};
std::optional<FanWeights> locate(const SecantFan& fan, const Vec2& q) {
  const Vec2 a = fan.pts[fan.ring];
  double best_inside = -std::numeric_limits<double>::infinity();
  FanWeights best;
  for (int k = 0; k < fan.ring; ++k) {
    const int k1 = (k + 1) % fan.ring;
    const Vec2 b = fan.pts[k], c = fan.pts[k1];
    const double area = cross(b - a, c - a);
    const double la = cross(b - q, c - q) / area, lb = cross(c - q, a - q) / area;
    const double lc = 1 - la - lb;
    const double inside = std::min({la, lb, lc});
    if (inside > best_inside) {
      best_inside = inside;
      best = {{fan.ring, k, k1}, {la, lb, lc}};
    }
  }
  constexpr double kInside = -1e-9;  // barycentric tolerance for points on the boundary
  if (best_inside < kInside) return std::nullopt;
  return best;
}

double interpolate(const FanWeights& at, const std::array<double, 9>& secant_F) {
  return at.weight[0] * secant_F[at.fan[0]] + at.weight[1] * secant_F[at.fan[1]] +
         at.weight[2] * secant_F[at.fan[2]];
}

// S at q; nullopt for a point outside the receiver.
std::optional<double> secant_value(const PlaneFan& f, const std::array<double, 9>& secant_F,
                                   const Vec2& q) {
  const std::optional<FanWeights> at = locate(f.fan, q);
  if (!at) return std::nullopt;
  return interpolate(*at, secant_F);
}

// Where segment [p0, p1] meets segment [q0, q1] (ends included), if it does at one point.
std::optional<Vec2> crossing(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  const Vec2 d = p1 - p0, e = q1 - q0;
  const double den = cross(d, e);
  if (!(std::fabs(den) > 1e-300)) return std::nullopt;  // parallel: the ends cover it
  const double t = cross(q0 - p0, e) / den, u = cross(q0 - p0, d) / den;
  constexpr double kEnds = 1e-12;
  if (t < -kEnds || t > 1 + kEnds || u < -kEnds || u > 1 + kEnds) return std::nullopt;
  return p0 + d * t;
}

bool inside_convex(std::span<const Vec2> poly, const Vec2& q, double tolerance) {
  for (size_t j = 0; j < poly.size(); ++j) {
    const Vec2& a = poly[j];
    const Vec2& b = poly[(j + 1) % poly.size()];
    if (cross(b - a, q - a) < -tolerance) return false;
  }
  return true;
}

}  // namespace

std::optional<double> FormFactorBounds::secant_at(const ConvexPolygon& receiver,
                                                  const Vec3& p) const {
  const PlaneFan f(receiver);
  return secant_value(f, secant_F, f.to_plane(p));
}

ReceiverRegion::ReceiverRegion(const ConvexPolygon& receiver, std::span<const Vec3> region) {
  if (region.size() < 3 || region.size() > 4) return;
  const PlaneFan f(receiver);
  const SecantFan& fan = f.fan;
  vertices_ = static_cast<int>(region.size());
  std::array<Vec2, 4> q{};
  Vec2 mean_q;
  for (int j = 0; j < vertices_; ++j) {
    q[j] = f.to_plane(region[j]);
    mean_q = mean_q + q[j] * (1.0 / vertices_);
  }
  // Least-squares plane through values s_j at the vertices: A(p) = sum_j s_j (1/n + c_j.(p -
  // mean_q)), c_j = M^-1 (q_j - mean_q), M the vertices' second moment (exact for a triangle).
  double sxx = 0, sxy = 0, syy = 0;
  for (int j = 0; j < vertices_; ++j) {
    const Vec2 d = q[j] - mean_q;
    sxx += d.x * d.x;
    sxy += d.x * d.y;
    syy += d.y * d.y;
  }
  const double det = sxx * syy - sxy * sxy;
  if (!(det > 1e-24 * f.scale * f.scale * f.scale * f.scale)) return;
  std::array<Vec2, 4> c{};
  for (int j = 0; j < vertices_; ++j) {
    const Vec2 d = q[j] - mean_q;
    c[j] = {(syy * d.x - sxy * d.y) / det, (sxx * d.y - sxy * d.x) / det};
  }
  double largest_weight = 1;
  auto add = [&](const Vec2& p, const FanWeights& at) {
    Sample smp{at.fan, at.weight, {}};
    double weight = 0;
    for (int j = 0; j < vertices_; ++j) {
      smp.fit[j] = 1.0 / vertices_ + dot(c[j], p - mean_q);
      weight += std::fabs(smp.fit[j]);
    }
    largest_weight = std::max(largest_weight, weight);
    samples_.push_back(smp);
  };
  // S is linear on each fan triangle, so the extremes of S - A over the region are at
  // vertices of the region cut by the fan: its own vertices, fan points inside it, and where
  // its edges cross spokes.
  for (int j = 0; j < vertices_; ++j) {
    const auto at = locate(fan, q[j]);
    if (!at) return;
    add(q[j], *at);
  }
  const std::span<const Vec2> poly(q.data(), vertices_);
  const double tolerance = 1e-12 * f.scale * f.scale;
  for (int k = 0; k <= fan.ring; ++k) {
    if (inside_convex(poly, fan.pts[k], tolerance)) add(fan.pts[k], {{k, k, k}, {1, 0, 0}});
  }
  for (int j = 0; j < vertices_; ++j) {
    const Vec2& a = poly[j];
    const Vec2& b = poly[(j + 1) % vertices_];
    for (int k = 0; k < fan.ring; ++k) {
      const std::optional<Vec2> x = crossing(a, b, fan.pts[fan.ring], fan.pts[k]);
      if (!x) continue;
      const auto at = locate(fan, *x);
      if (!at) return;
      add(*x, *at);
    }
  }
  scale_ = largest_weight;
  inside_ = true;
}

FormFactorBounds::RegionBounds FormFactorBounds::over_region(const ReceiverRegion& r) const {
  RegionBounds out;
  out.lower.fill(min);
  out.upper.fill(max);
  if (!linear_error || !r.inside()) return out;
  const int n = r.vertices_;
  auto secant = [&](const ReceiverRegion::Sample& smp) {
    return interpolate({smp.fan, smp.weight}, secant_F);
  };
  std::array<double, 4> s_at{};
  double s_max = 0;
  for (int j = 0; j < n; ++j) s_at[j] = secant(r.samples_[j]);
  auto fit = [&](const ReceiverRegion::Sample& smp) {
    double a = 0;
    for (int j = 0; j < n; ++j) a += smp.fit[j] * s_at[j];
    return a;
  };
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const ReceiverRegion::Sample& smp : r.samples_) {
    const double s = secant(smp), d = s - fit(smp);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    s_max = std::max(s_max, std::fabs(s));
  }
  // Rounding: every value here is a few ulps of s_max times the fit's weights.
  const double margin = 1e-12 * s_max * (1 + r.scale_) + 1e-300;
  for (int k = 0; k < n; ++k) {
    const double a = fit(r.samples_[k]);
    out.lower[k] = a + lo - margin;
    out.upper[k] = a + hi + *linear_error + margin;
  }
  return out;
}

double FormFactorBounds::lower_at(const ConvexPolygon& receiver, const Vec3& p) const {
  if (!linear_error) return min;
  const std::optional<double> s = secant_at(receiver, p);
  return s ? std::max(min, *s * (1 - kRelativeMargin)) : min;
}

double FormFactorBounds::upper_at(const ConvexPolygon& receiver, const Vec3& p) const {
  if (!linear_error) return max;
  const std::optional<double> s = secant_at(receiver, p);
  return s ? std::min(max, (*s + *linear_error) * (1 + kRelativeMargin)) : max;
}

}  // namespace luxbound

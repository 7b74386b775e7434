// The five bound methods of MATH.md section 2 behind one entry point.
#include "luxbound/form_factor_bounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "luxbound/form_factor.h"
#include "luxbound/tangent_frame.h"
#include "src/bounds/geometric_bound.h"
#include "src/bounds/kernel_bound.h"
#include "src/bounds/tangent_lp.h"
#include "src/math/convex2d.h"
#include "src/math/polygon_clip.h"

namespace luxbound {
namespace {

constexpr double kRelativeMargin = 1e-12;  // outward inflation of every bound (MATH.md 2g)
// Omega (where the maximum may lie) with less than this fraction of the receiver's area is
// a degenerate set on constraint boundaries: the maximum is at a vertex.
constexpr double kEmptyOmegaArea = 1e-12;

struct Setup {
  const ConvexPolygon& receiver;
  const ConvexPolygon& emitter;
  TangentFrame frame;
  Polygon2 r2;                          // receiver in frame coordinates, origin at vertex 0
  std::array<Vec3, kMaxPolygonVertices + 1> clipped;  // emitter part in front of the receiver
  size_t clipped_size = 0;
  double clipped_area = 0;
  bool straddles = false;  // receiver on both sides of the emitter's plane

  PolygonRef receiver_ref() const {
    return {receiver.vertices, receiver.normal, receiver.area};
  }
  PolygonRef emitter_ref() const {
    return {std::span<const Vec3>(clipped.data(), clipped_size), emitter.normal, clipped_area};
  }
};

struct VertexSamples {
  std::array<RestrictedFormFactor, 4> at{};
  int n = 0;
  bool any_singular = false;
  double f_min = 1, f_max = 0, f_err = 0, g_err = 0, g_sum = 0;
  bool all_negative_definite = true;
};

VertexSamples sample_vertices(const Setup& s, Derivatives what) {
  VertexSamples v;
  v.n = static_cast<int>(s.receiver.vertices.size());
  for (int j = 0; j < v.n; ++j) {
    const PointFormFactor f =
        point_form_factor(s.receiver.vertices[j], s.receiver.normal, s.emitter, what);
    v.at[j] = restrict_to_plane(f, s.frame);
    const RestrictedFormFactor& r = v.at[j];
    v.any_singular |= r.singular;
    v.f_min = std::min(v.f_min, r.F);
    v.f_max = std::max(v.f_max, r.F);
    v.f_err = std::max(v.f_err, r.abs_error);
    v.g_err = std::max(v.g_err, r.grad_abs_error);
    v.g_sum += std::hypot(r.grad.x, r.grad.y);
    v.all_negative_definite &= r.negative_definite();
  }
  return v;
}

double diameter(const Polygon2& p) {
  double d = 0;
  for (const Vec2& a : p)
    for (const Vec2& b : p) d = std::max(d, std::hypot(a.x - b.x, a.y - b.y));
  return d;
}

// U2: from vertex j, F can only grow into {p : g_j.(p - v_j) >= 0}; the maximum is at a
// vertex unless the receiver meets all these half-planes in a set of positive area.
bool maximum_at_vertex(const Setup& s, const VertexSamples& v) {
  Polygon2 omega = s.r2;
  for (int j = 0; j < v.n && omega.size() >= 3; ++j) {
    const Vec2 g = v.at[j].grad;
    omega = clip_half_plane(omega, g, dot(g, s.r2[j]));
  }
  return omega.size() < 3 || signed_area(omega) <= kEmptyOmegaArea * s.receiver.area;
}

std::array<Affine2, 4> tangent_planes(const Setup& s, const VertexSamples& v) {
  std::array<Affine2, 4> t{};
  for (int j = 0; j < v.n; ++j) {
    t[j] = {v.at[j].F - dot(v.at[j].grad, s.r2[j]), v.at[j].grad};
  }
  return t;
}

// Rounding allowance of an LP value over the receiver: positions err by ~eps * diameter.
double lp_margin(const Setup& s, const VertexSamples& v) {
  const double d = diameter(s.r2);
  return v.f_err + 2 * v.g_err * d + kRelativeMargin * v.g_sum * d;
}

Affine2 affine_through(const Vec2& p0, const Vec2& p1, const Vec2& p2, double f0, double f1,
                       double f2) {
  const Vec2 a = p1 - p0, b = p2 - p0;
  const double det = cross(a, b);
  const Vec2 w{((f1 - f0) * b.y - (f2 - f0) * a.y) / det, (a.x * (f2 - f0) - b.x * (f1 - f0)) / det};
  return {f0 - dot(w, p0), w};
}

std::array<std::array<int, 3>, 2> triangles(int n, int diagonal) {
  if (n == 3) return {{{0, 1, 2}, {-1, -1, -1}}};
  if (diagonal == 0) return {{{0, 1, 2}, {0, 2, 3}}};
  return {{{0, 1, 3}, {1, 2, 3}}};
}

// Linear bounds (paper 4.3.2): F >= secant S (concavity puts F above every chord) and
// F <= min_j T_j, so F - S <= max_p (min_j T_j(p) - S(p)) = E_FF, an LP per triangle.
void add_linear_bound(const Setup& s, const VertexSamples& v, FormFactorBounds& out) {
  const double margin = lp_margin(s, v);
  for (int j = 0; j < v.n; ++j) out.vertex_F[j] = std::max(0.0, v.at[j].F - margin);
  // For a quad, split along the diagonal whose interpolant is higher (closer to F).
  out.diagonal = (v.n == 4 && v.at[1].F + v.at[3].F > v.at[0].F + v.at[2].F) ? 1 : 0;
  const auto planes = tangent_planes(s, v);
  double e_ff = 0;
  for (const auto& tri : triangles(v.n, out.diagonal)) {
    if (tri[0] < 0) continue;
    const Vec2 p[3] = {s.r2[tri[0]], s.r2[tri[1]], s.r2[tri[2]]};
    const Affine2 secant = affine_through(p[0], p[1], p[2], out.vertex_F[tri[0]],
                                          out.vertex_F[tri[1]], out.vertex_F[tri[2]]);
    std::array<Affine2, 4> gap{};
    for (int j = 0; j < v.n; ++j) gap[j] = {planes[j].c - secant.c, planes[j].w - secant.w};
    e_ff = std::max(e_ff, max_of_min(p, std::span(gap.data(), v.n)).value);
  }
  out.linear_error = std::max(0.0, e_ff + margin);
}

// The always-valid bounds: kernel lower, min(geometric, kernel upper, 1) upper.
void conjecture_free_bounds(const Setup& s, FormFactorBounds& out, BoundPath path_if_kernel) {
  const PolygonRef r = s.receiver_ref(), e = s.emitter_ref();
  const std::optional<double> geo = geometric_upper_bound(r, s.frame, e);
  const double kernel = kernel_upper_bound(r, e);
  out.min = kernel_lower_bound(r, e);
  out.max = std::min(1.0, kernel);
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
    case BoundMethod::kExhaustive: return "exhaustive";
    case BoundMethod::kLinear: return "linear";
    case BoundMethod::kCertified: return "certified";
    case BoundMethod::kSimple: return "simple";
    case BoundMethod::kLischinski: return "lischinski";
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
    case BoundPath::kNotFacing: return "not_facing";
    case BoundPath::kVertexMax: return "vertex_max";
    case BoundPath::kConcavityLp: return "concavity_lp";
    case BoundPath::kGeometric: return "geometric";
    case BoundPath::kKernel: return "kernel";
    case BoundPath::kSingularFallback: return "singular_fallback";
    case BoundPath::kSampled: return "sampled";
  }
  return "?";
}

absl::StatusOr<FormFactorBounds> form_factor_bounds(const ConvexPolygon& receiver,
                                                    const ConvexPolygon& emitter,
                                                    BoundMethod method) {
  const int n = static_cast<int>(receiver.vertices.size());
  if (n != 3 && n != 4) {
    return absl::InvalidArgumentError(
        absl::StrCat("receiver: has ", n, " vertices, bounds need a triangle or a quad"));
  }
  FormFactorBounds out;
  out.guaranteed = method != BoundMethod::kLischinski;
  Setup s{receiver, emitter, TangentFrame::from_normal(receiver.normal), {}, {}, 0, 0, false};

  // Receiver wholly at or behind the one-sided emitter, or emitter wholly behind the receiver.
  bool any_front = false, any_behind = false;
  for (const Vec3& v : receiver.vertices) {
    const double h = dot(emitter.normal, v - emitter.vertices[0]);
    any_front |= h > 0;
    any_behind |= h < 0;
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

  const bool uses_hessian = method != BoundMethod::kSimple;
  const VertexSamples v =
      sample_vertices(s, uses_hessian ? Derivatives::kHessian : Derivatives::kGradient);
  if (v.any_singular || s.straddles) {
    conjecture_free_bounds(s, out, BoundPath::kSingularFallback);
    finish(0, out);
    return out;
  }
  out.min = v.f_min;  // U1, U2: the minimum is at a vertex
  const bool concave = uses_hessian && v.all_negative_definite;
  double margin = v.f_err;
  if (maximum_at_vertex(s, v)) {
    out.max = v.f_max;
    out.path = BoundPath::kVertexMax;
  } else if (concave) {
    const auto planes = tangent_planes(s, v);
    out.max = std::max(v.f_max, max_of_min(s.r2, std::span(planes.data(), v.n)).value);
    out.path = BoundPath::kConcavityLp;
    margin = lp_margin(s, v);
  } else {
    FormFactorBounds upper;
    conjecture_free_bounds(s, upper, BoundPath::kKernel);
    out.max = std::max(v.f_max, upper.max);
    out.path = upper.path;
  }
  if (method == BoundMethod::kLinear && concave) add_linear_bound(s, v, out);
  finish(margin, out);
  return out;
}

std::optional<double> FormFactorBounds::secant_at(const ConvexPolygon& receiver,
                                                  const Vec3& p) const {
  const TangentFrame f = TangentFrame::from_normal(receiver.normal);
  const Vec3& o = receiver.vertices[0];
  const Vec2 q = f.to_plane(p, o);
  for (const auto& tri : triangles(static_cast<int>(receiver.vertices.size()), diagonal)) {
    if (tri[0] < 0) continue;
    const Vec2 a = f.to_plane(receiver.vertices[tri[0]], o);
    const Vec2 b = f.to_plane(receiver.vertices[tri[1]], o);
    const Vec2 c = f.to_plane(receiver.vertices[tri[2]], o);
    const double area = cross(b - a, c - a);
    const double la = cross(b - q, c - q) / area, lb = cross(c - q, a - q) / area;
    const double lc = 1 - la - lb;
    constexpr double kInside = -1e-9;  // barycentric tolerance for points on an edge
    if (la >= kInside && lb >= kInside && lc >= kInside) {
      const double s = la * vertex_F[tri[0]] + lb * vertex_F[tri[1]] + lc * vertex_F[tri[2]];
      return s * (1 - kRelativeMargin);
    }
  }
  return std::nullopt;
}

double FormFactorBounds::lower_at(const ConvexPolygon& receiver, const Vec3& p) const {
  if (!linear_error) return min;
  return std::max(min, secant_at(receiver, p).value_or(min));
}

double FormFactorBounds::upper_at(const ConvexPolygon& receiver, const Vec3& p) const {
  if (!linear_error) return max;
  const std::optional<double> s = secant_at(receiver, p);
  return s ? std::min(max, *s + *linear_error) : max;
}

}  // namespace luxbound

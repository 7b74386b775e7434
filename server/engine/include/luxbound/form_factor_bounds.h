// Bounds on the point-to-polygon form factor over a whole receiver element, for an unoccluded
// emitter (MATH.md section 2; paper sections 3-4).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "luxbound/polygon.h"
#include "luxbound/vec3.h"

namespace luxbound {

enum class BoundMethod {
  kExhaustive,  // the paper's algorithm: U1, U2 and C1 (conjectures), geometric fallback
  kLinear,      // exhaustive plus secant/tangent linear bounds where F is concave (4.3.2)
  kCertified,   // no conjecture: geometric upper bound (Anderson), kernel lower bound
  kSimple,      // the paper's "simpler algorithm": U1, U2, gradient, geometric upper only
  kLischinski,  // sampled min/max at the vertices and centre: a known-unreliable baseline
};
std::string_view to_string(BoundMethod m);
std::optional<BoundMethod> parse_bound_method(std::string_view name);

// What decided the bound (for the upper bound; the lower is at the vertices except in the
// certified, fallback and sampled paths).
enum class BoundPath {
  kNotFacing,         // emitter wholly behind the receiver plane or receiver behind emitter
  kVertexMax,         // U2: the gradients show the maximum is at a vertex
  kConcavityLp,       // C1: every vertex Hessian negative definite; tangent-plane LP
  kGeometric,         // enclosing symmetric emitter (paper 4.2.5.2, MATH.md 2d)
  kKernel,            // bound of the kernel by extreme cosines and distances only
  kSingularFallback,  // singular or straddling: the always-valid bounds of MATH.md 2e
  kSampled,           // Lischinski's sampling: not a bound
};
std::string_view to_string(BoundPath p);

// Where a region (3 or 4 vertices, inside a triangle or quad receiver) meets the receiver's
// secant fan (see FormFactorBounds): the geometry that linear bounds need on the region,
// computed once and shared by every link into that receiver.
class ReceiverRegion {
 public:
  ReceiverRegion(const ConvexPolygon& receiver, std::span<const Vec3> region);
  bool inside() const { return inside_; }  // false: not inside the receiver, or degenerate

 private:
  friend struct FormFactorBounds;
  // A point of the region as a combination of fan points (weights over secant_F).
  struct Sample {
    std::array<int, 3> fan{};
    std::array<double, 3> weight{};
    std::array<double, 4> fit{};  // the least-squares plane's value there, per region vertex
  };
  std::vector<Sample> samples_;  // [0, vertices_) the region's vertices, then the cut points
  int vertices_ = 0;
  double scale_ = 0;  // the receiver's diameter times the fit's largest weight, for rounding
  bool inside_ = false;
};

struct FormFactorBounds {
  double min = 0, max = 1;  // F(p) in [min, max] for every p of the receiver (but see contact)
  BoundPath path = BoundPath::kSingularFallback;
  bool guaranteed = true;  // false only for the sampled baseline
  // The receiver touches the emitter. F is discontinuous on the contact line (0 on the
  // emitter's plane, a positive limit beside it), and [min, max] then holds everywhere but
  // on that line (almost everywhere, which is what radiosity integrals need). Certified
  // bounds stay valid everywhere: they never set this.
  bool contact = false;
  // Linear bounds (method kLinear, where F is concave): S(p) <= F(p) <= S(p) + linear_error,
  // S the piecewise-linear interpolant of `secant_F` over the fan of triangles from the
  // centroid to the ring (v0, m01, v1, m12, ..., m(n-1)0) of vertices and edge midpoints:
  // secant_F[0, 2n) are the ring's values, secant_F[2n] the centroid's.
  std::optional<double> linear_error;
  std::array<double, 9> secant_F{};

  // Pointwise bounds at a point p of the receiver (constant ones when no linear bound).
  double lower_at(const ConvexPolygon& receiver, const Vec3& p) const;
  double upper_at(const ConvexPolygon& receiver, const Vec3& p) const;

  // Affine bounds lower(p) <= F(p) <= upper(p) at every point p of a convex region inside the
  // receiver (an element below it in the hierarchy), given by their values at the region's
  // vertices. With linear bounds, A is a least-squares fit of S at the region's vertices and
  // lower = A + min(S - A), upper = A + max(S - A) + linear_error, the extremes of the
  // piecewise-linear S - A over the region taken exactly. Summed over links, affine bounds keep
  // what constant ones lose: one link's F rising across an element while another's falls.
  // Constant [min, max] without linear bounds, or for a region not inside the receiver.
  struct RegionBounds {
    std::array<double, 4> lower{}, upper{};  // at the region's vertices; 3 used for a triangle
  };
  RegionBounds over_region(const ReceiverRegion& region) const;

 private:
  // S(p), or nullopt for a point outside the receiver (both before the outward rounding).
  std::optional<double> secant_at(const ConvexPolygon& receiver, const Vec3& p) const;
};

// Receiver: a convex polygon with 3 or 4 vertices; its front is its right-hand normal side.
// Emitter: any convex polygon (one-sided, emitting along its normal). Errors are
// INVALID_ARGUMENT for a receiver that is not a triangle or a quad.
absl::StatusOr<FormFactorBounds> form_factor_bounds(const ConvexPolygon& receiver,
                                                    const ConvexPolygon& emitter,
                                                    BoundMethod method);

}  // namespace luxbound

#include "luxbound/polygon.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace luxbound {
namespace {

absl::Status invalid(std::string_view what, std::string_view msg) {
  return absl::InvalidArgumentError(std::string(what) + ": " + std::string(msg));
}

// Shortest round-trip form: a value just over a limit does not print as the limit.
std::string shortest(double x) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

// Whether every vertex lies on the line through v[0] and the vertex farthest from it, within
// `tolerance` (twice a triangle's area); else a zero signed area means a crossed outline.
bool collinear(std::span<const Vec3> v, double tolerance) {
  Vec3 far = v[0];
  for (const Vec3& p : v) {
    if (norm(p - v[0]) > norm(far - v[0])) far = p;
  }
  for (const Vec3& p : v) {
    if (norm(cross(far - v[0], p - v[0])) > tolerance) return false;
  }
  return true;
}

}  // namespace

Vec3 newell_normal(std::span<const Vec3> v) {
  // Relative to the first vertex so that far-from-origin coordinates do not cancel.
  Vec3 n;
  const Vec3 o = v[0];
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec3 a = v[i] - o;
    const Vec3 b = v[(i + 1) % v.size()] - o;
    n += cross(a, b);
  }
  return n;
}

absl::StatusOr<ConvexPolygon> make_convex_polygon(std::span<const Vec3> v, std::string_view what) {
  const int m = static_cast<int>(v.size());
  if (m < 3) return invalid(what, absl::StrCat("has ", m, " vertices, needs at least 3"));
  if (m > kMaxPolygonVertices) {
    return invalid(what, absl::StrCat("has ", m, " vertices, the limit is ", kMaxPolygonVertices));
  }
  for (int i = 0; i < m; ++i) {
    if (!is_finite(v[i])) return invalid(what, absl::StrCat("vertex ", i, " is not finite"));
    if (max_abs(v[i]) > kMaxCoordinate) {
      return invalid(what, absl::StrCat("vertex ", i, " has a coordinate of magnitude ",
                                        shortest(max_abs(v[i])), " m, over the limit of ",
                                        shortest(kMaxCoordinate), " m"));
    }
  }
  double diameter = 0;
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) diameter = std::max(diameter, norm(v[j] - v[i]));
  if (!(diameter > 0)) return invalid(what, "all vertices coincide");
  for (int i = 0; i < m; ++i) {
    const double len = norm(v[(i + 1) % m] - v[i]);
    if (len <= kMinEdgeLength * diameter) {
      return invalid(
          what, absl::StrCat("edge ", i, " (vertex ", i, " to ", (i + 1) % m, ") has zero length"));
    }
  }
  const Vec3 nn = newell_normal(v);
  const double twice_area = norm(nn);
  if (!(twice_area > 2 * kMinArea * diameter * diameter)) {
    // Far above rounding noise: only a real crossing, such as a bow tie, is called one.
    if (!collinear(v, 1e-9 * diameter * diameter)) {
      return invalid(what,
                     "has zero area because its outline crosses itself (self-intersecting), "
                     "not a convex polygon");
    }
    return invalid(what, "has zero area (its vertices are collinear)");
  }
  const Vec3 n = nn / twice_area;
  for (int i = 1; i < m; ++i) {
    const double off = std::fabs(dot(n, v[i] - v[0]));
    if (off > kPlanarityTolerance * diameter) {
      return invalid(what, absl::StrFormat("vertex %d is %.3g m off the polygon's plane "
                                           "(tolerance %.0e x diameter %.3g m)",
                                           i, off, kPlanarityTolerance, diameter));
    }
  }
  // Convex: every turn is to the left (collinear allowed) and the turns add up to one
  // revolution, which rules out star polygons whose turns are all left too.
  double turning = 0;
  for (int i = 0; i < m; ++i) {
    const Vec3 a = v[i] - v[(i + m - 1) % m];
    const Vec3 b = v[(i + 1) % m] - v[i];
    const double s = dot(n, cross(a, b));
    if (s < -1e-12 * norm(a) * norm(b)) {
      return invalid(what, absl::StrCat("vertex ", i, " is reflex, the polygon is not convex"));
    }
    turning += std::atan2(std::max(s, 0.0), dot(a, b));
  }
  if (std::fabs(turning - 2 * std::numbers::pi) > 1e-6) {
    return invalid(what, "winds around more than once (self-intersecting), not convex");
  }
  return ConvexPolygon{{v.begin(), v.end()}, n, 0.5 * twice_area, diameter};
}

}  // namespace luxbound

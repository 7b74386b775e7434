#include "src/visibility/scene_closure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>

#include "src/math/polygon_distance.h"

namespace luxbound {
namespace {

using EdgeKey = std::array<double, 6>;

// +0.0 for -0.0, so that equal coordinates give equal keys.
EdgeKey edge_key(const Vec3& a, const Vec3& b) {
  return {a.x + 0.0, a.y + 0.0, a.z + 0.0, b.x + 0.0, b.y + 0.0, b.z + 0.0};
}

struct Box {
  Vec3 lo, hi;
};

Box box_of(const ConvexPolygon& p) {
  Box b{p.vertices[0], p.vertices[0]};
  for (const Vec3& v : p.vertices) {
    b.lo = {std::min(b.lo.x, v.x), std::min(b.lo.y, v.y), std::min(b.lo.z, v.z)};
    b.hi = {std::max(b.hi.x, v.x), std::max(b.hi.y, v.y), std::max(b.hi.z, v.z)};
  }
  return b;
}

bool boxes_apart(const Box& a, const Box& b, double gap) {
  return a.hi.x + gap < b.lo.x || b.hi.x + gap < a.lo.x || a.hi.y + gap < b.lo.y ||
         b.hi.y + gap < a.lo.y || a.hi.z + gap < b.lo.z || b.hi.z + gap < a.lo.z;
}

double distance(const ConvexPolygon& a, const ConvexPolygon& b) {
  return distance_polygon_polygon(a.vertices, a.normal, b.vertices, b.normal);
}

double plane_distance(const ConvexPolygon& p, const Vec3& x) {
  return dot(p.normal, x - p.vertices[0]);
}

// The signed solid angle of `p` seen from x: positive from behind (Van Oosterom and
// Strackee, per triangle of a fan), so that a closed shell facing out gives 4 pi inside.
double solid_angle(const Vec3& x, const ConvexPolygon& p) {
  double sum = 0;
  const Vec3 a = p.vertices[0] - x;
  const double la = norm(a);
  for (size_t i = 1; i + 1 < p.vertices.size(); ++i) {
    const Vec3 b = p.vertices[i] - x, c = p.vertices[i + 1] - x;
    const double lb = norm(b), lc = norm(c);
    const double num = dot(a, cross(b, c));
    const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    sum += 2 * std::atan2(num, den);
  }
  return sum;
}

// For polygons in planes that cross: the length of their common part, on the line where the
// planes meet (each polygon's chord of the other's plane, intersected); 0 where they only
// touch at a point, and where either does not reach the other's plane.
double common_chord(const ConvexPolygon& p, const ConvexPolygon& q, double tolerance) {
  const Vec3 u = cross(p.normal, q.normal);
  auto chord = [&](const ConvexPolygon& a, const ConvexPolygon& plane, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    const size_t n = a.vertices.size();
    for (size_t k = 0; k < n; ++k) {
      const Vec3 &x = a.vertices[k], &y = a.vertices[(k + 1) % n];
      const double dx = plane_distance(plane, x), dy = plane_distance(plane, y);
      if (std::fabs(dx) <= tolerance) {
        lo = std::min(lo, dot(u, x));
        hi = std::max(hi, dot(u, x));
      }
      if ((dx < -tolerance && dy > tolerance) || (dx > tolerance && dy < -tolerance)) {
        const double t = dot(u, x + (y - x) * (dx / (dx - dy)));
        lo = std::min(lo, t);
        hi = std::max(hi, t);
      }
    }
  };
  double plo, phi, qlo, qhi;
  chord(p, q, plo, phi);
  chord(q, p, qlo, qhi);
  return std::max(0.0, (std::min(phi, qhi) - std::max(plo, qlo)) / norm(u));
}

// Two coplanar convex polygons facing the same way are apart (up to `tolerance`) if an edge
// of either has the other wholly outside it.
bool coplanar_apart(const ConvexPolygon& p, const ConvexPolygon& q, double tolerance) {
  auto separates = [&](const ConvexPolygon& a, const ConvexPolygon& b) {
    const size_t n = a.vertices.size();
    for (size_t k = 0; k < n; ++k) {
      const Vec3 e = a.vertices[(k + 1) % n] - a.vertices[k];
      const Vec3 out = cross(e, a.normal) / norm(e);
      bool all_out = true;
      for (const Vec3& v : b.vertices)
        all_out = all_out && dot(out, v - a.vertices[k]) >= -tolerance;
      if (all_out) return true;
    }
    return false;
  };
  return separates(p, q) || separates(q, p);
}

// Whether q meets r anywhere but on r's boundary.
bool reaches_into(const ConvexPolygon& r, const ConvexPolygon& q, const Box& r_box,
                  double tolerance) {
  if (boxes_apart(r_box, box_of(q), tolerance) || distance(r, q) > tolerance) return false;
  const bool coplanar = std::fabs(dot(r.normal, q.normal)) > 1 - 1e-12 &&
                        std::fabs(plane_distance(q, r.vertices[0])) <= tolerance;
  if (coplanar) return !coplanar_apart(r, q, tolerance);
  // r on one side of q's plane meets it only in a vertex or an edge of r.
  int above = 0, below = 0;
  for (const Vec3& v : r.vertices) {
    above += plane_distance(q, v) > tolerance;
    below += plane_distance(q, v) < -tolerance;
  }
  return above > 0 && below > 0;
}

ConvexPolygon reversed(const ConvexPolygon& p) {
  ConvexPolygon r = p;
  std::reverse(r.vertices.begin(), r.vertices.end());
  r.normal = -p.normal;
  return r;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

SceneClosure::SceneClosure(const Scene& scene, BoundMethod method) : method_(method) {
  for (const Surface& s : scene.surfaces) {
    for (const ConvexPolygon& p : s.polygons) {
      polygons_.push_back(p);
      occluder_.push_back(s.role == SurfaceRole::kNormal);
      source_.push_back(s.role == SurfaceRole::kNormal &&
                        (s.exitance_lm_per_m2 > 0 || s.reflectance > 0));
    }
  }
  shell_of_.assign(polygons_.size(), -1);
  const int occluders = static_cast<int>(std::count(occluder_.begin(), occluder_.end(), 1));
  if (occluders == 0 || occluders > kMaxPolygons) return;
  Box all{polygons_[0].vertices[0], polygons_[0].vertices[0]};
  for (size_t i = 0; i < polygons_.size(); ++i) {
    if (!occluder_[i]) continue;
    const Box b = box_of(polygons_[i]);
    all.lo = {std::min(all.lo.x, b.lo.x), std::min(all.lo.y, b.lo.y), std::min(all.lo.z, b.lo.z)};
    all.hi = {std::max(all.hi.x, b.hi.x), std::max(all.hi.y, b.hi.y), std::max(all.hi.z, b.hi.z)};
  }
  tolerance_ = 1e-9 * std::max(norm(all.hi - all.lo), 1e-300);
  find_shells();
  usable_ = true;
}

void SceneClosure::find_shells() {
  const int n = static_cast<int>(polygons_.size());
  std::map<EdgeKey, std::vector<int>> edges;  // directed edge -> polygons having it
  for (int i = 0; i < n; ++i) {
    if (!occluder_[i]) continue;
    const auto& v = polygons_[i].vertices;
    for (size_t k = 0; k < v.size(); ++k) edges[edge_key(v[k], v[(k + 1) % v.size()])].push_back(i);
  }
  partner_.assign(n, {});
  std::vector<char> closed(n, 0);
  for (int i = 0; i < n; ++i) {
    if (!occluder_[i]) continue;
    const auto& v = polygons_[i].vertices;
    closed[i] = 1;
    for (size_t k = 0; k < v.size(); ++k) {
      const Vec3 &a = v[k], &b = v[(k + 1) % v.size()];
      const auto reverse = edges.find(edge_key(b, a));
      const bool matched = edges[edge_key(a, b)].size() == 1 && reverse != edges.end() &&
                           reverse->second.size() == 1 && reverse->second[0] != i;
      partner_[i].push_back(matched ? reverse->second[0] : -1);
      if (!matched) closed[i] = 0;
    }
  }
  // A polygon whose partner is not closed is not either.
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (!closed[i]) continue;
      for (int j : partner_[i]) {
        if (!closed[j]) {
          closed[i] = 0;
          changed = true;
          break;
        }
      }
    }
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i) {
    if (!closed[i]) continue;
    for (int j : partner_[i]) parent[find_root(parent, i)] = find_root(parent, j);
  }
  std::map<int, int> shell_of_root;
  for (int i = 0; i < n; ++i) {
    if (!closed[i]) continue;
    const int root = find_root(parent, i);
    auto [it, added] = shell_of_root.try_emplace(root, static_cast<int>(shells_.size()));
    if (added) shells_.push_back({});
    shells_[it->second].faces.push_back(i);
  }
  std::vector<Shell> kept;
  for (Shell& s : shells_) {
    // A slab of no thickness: two polygons, each edge matched with the other's.
    const bool slab = s.faces.size() == 2;
    if (!slab && !embedded(s)) continue;
    for (int f : s.faces) {
      const ConvexPolygon& p = polygons_[f];
      s.volume += p.area * dot(p.normal, p.vertices[0]) / 3;
    }
    if (slab) s.volume = 0;
    for (int f : s.faces) shell_of_[f] = static_cast<int>(kept.size());
    kept.push_back(std::move(s));
  }
  shells_ = std::move(kept);
}

// The faces of a shell meet only along their matched edges and at shared corners, so that
// the shell is an embedded surface with an inside and an outside.
bool SceneClosure::embedded(const Shell& s) const {
  const double tol = tolerance_;
  for (size_t a = 0; a < s.faces.size(); ++a) {
    const ConvexPolygon& f = polygons_[s.faces[a]];
    const Box fb = box_of(f);
    for (size_t b = a + 1; b < s.faces.size(); ++b) {
      const ConvexPolygon& g = polygons_[s.faces[b]];
      if (boxes_apart(fb, box_of(g), tol)) continue;
      const double alignment = dot(f.normal, g.normal);
      const bool coplanar =
          std::fabs(alignment) > 1 - 1e-12 && std::fabs(plane_distance(f, g.vertices[0])) <= tol;
      const auto& partners = partner_[s.faces[a]];
      const auto shared_edge = std::find(partners.begin(), partners.end(), s.faces[b]);
      if (shared_edge != partners.end()) {
        // Planes meeting in the shared edge's line cross nowhere else; coplanar neighbours
        // must lie on either side of it.
        if (!coplanar) continue;
        if (alignment < 0) return false;
        const size_t k = static_cast<size_t>(shared_edge - partners.begin());
        const Vec3 p0 = f.vertices[k], dir = f.vertices[(k + 1) % f.vertices.size()] - p0;
        auto widest_side = [&](const ConvexPolygon& q) {
          double best = 0;
          for (const Vec3& v : q.vertices) {
            const double side = dot(cross(dir, v - p0), f.normal);
            if (std::fabs(side) > std::fabs(best)) best = side;
          }
          return best;
        };
        const double sf = widest_side(f), sg = widest_side(g), margin = tol * norm(dir);
        if (!((sf > margin && sg < -margin) || (sf < -margin && sg > margin))) return false;
        continue;
      }
      std::vector<Vec3> shared;
      for (const Vec3& v : f.vertices) {
        if (std::find(g.vertices.begin(), g.vertices.end(), v) != g.vertices.end()) {
          shared.push_back(v);
        }
      }
      if (shared.empty()) {
        if (distance(f, g) > tol) continue;
        return false;
      }
      if (shared.size() > 1) return false;
      // One shared corner: they must meet there only.
      if (coplanar ? alignment > 0 && coplanar_apart(f, g, tol) : common_chord(f, g, tol) <= tol) {
        continue;
      }
      return false;
    }
  }
  return true;
}

double SceneClosure::missing_share_bound(const ConvexPolygon& r, int root_polygon) const {
  if (!usable_ || root_polygon < 0 || root_polygon >= static_cast<int>(polygons_.size())) {
    return 1;
  }
  const double tol = tolerance_;
  const int own_shell = shell_of_[root_polygon];
  const bool own_slab = own_shell >= 0 && shells_[own_shell].faces.size() == 2;
  Vec3 centre;
  for (const Vec3& v : r.vertices) centre += v / static_cast<double>(r.vertices.size());
  // A point just in front of r, nearer to it than to any other polygon.
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < polygons_.size(); ++j) {
    const int q = static_cast<int>(j);
    if (!occluder_[j] || q == root_polygon || (own_slab && shell_of_[j] == own_shell)) continue;
    nearest = std::min(nearest,
                       distance_point_polygon(centre, polygons_[j].vertices, polygons_[j].normal));
  }
  if (!(nearest > tol)) return 1;
  const Vec3 front = centre + r.normal * std::min(1e-3 * r.diameter, 0.25 * nearest);
  const Box rb = box_of(r);
  bool enclosed = false;
  for (size_t s = 0; s < shells_.size(); ++s) {
    const Shell& shell = shells_[s];
    if (static_cast<int>(s) == own_shell) {
      enclosed = enclosed || shell.volume < 0;
      continue;
    }
    double winding = 0;
    for (int f : shell.faces) {
      // A shell that reaches into r might divide it: its points need not share one side.
      if (reaches_into(r, polygons_[f], rb, tol)) return 1;
      winding += solid_angle(front, polygons_[f]);
    }
    winding /= 4 * std::numbers::pi;
    const double k = std::round(winding);
    if (std::fabs(winding - k) > 0.05) return 1;
    if (k == 0) {
      if (shell.volume < 0) return 1;  // outside a room: its backs face r
    } else if (k == -1 && shell.volume < 0) {
      enclosed = true;
    } else {
      return 1;  // inside a solid
    }
  }
  if (!enclosed) return 1;  // rays may leave the scene
  double missing = 0;
  auto add_largest = [&](const ConvexPolygon& emitter) {
    const auto b = form_factor_bounds(r, emitter, method_);
    missing += b.ok() ? b->max : 1;
  };
  for (size_t j = 0; j < polygons_.size() && missing < 1; ++j) {
    if (!occluder_[j] || static_cast<int>(j) == root_polygon) continue;
    const ConvexPolygon& p = polygons_[j];
    double r_behind = 0, r_ahead = 0, p_ahead = 0;
    for (const Vec3& v : r.vertices) {
      r_behind = std::min(r_behind, plane_distance(p, v));
      r_ahead = std::max(r_ahead, plane_distance(p, v));
    }
    for (const Vec3& v : p.vertices) p_ahead = std::max(p_ahead, plane_distance(r, v));
    if (shell_of_[j] < 0 && r_behind < -tol) add_largest(reversed(p));
    if (!source_[j] && r_ahead > tol && p_ahead > tol) add_largest(p);
  }
  return std::min(1.0, missing);
}

}  // namespace luxbound

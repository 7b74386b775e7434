#include "src/visibility/ray_scene.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <numeric>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace luxbound {
namespace {

// Embree passes our context pointer straight to the filter (documented for
// RTCIntersectContext), so the query's data rides behind the Embree part.
struct QueryContext {
  RTCIntersectContext embree;  // must stay the first member
  const int* triangle_polygon;
  const int* ignore;
  size_t ignore_count;
};

void reject_ignored(const RTCFilterFunctionNArguments* args) {
  const auto* q = reinterpret_cast<const QueryContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const int id = q->triangle_polygon[RTCHitN_primID(args->hit, args->N, i)];
    if (std::find(q->ignore, q->ignore + q->ignore_count, id) != q->ignore + q->ignore_count)
      args->valid[i] = 0;
  }
}

// splitmix64: the same stream on every platform, unlike the <random> distributions.
class SampleRng {
 public:
  explicit SampleRng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)

 private:
  uint64_t state_;
};

// Area-uniform map of the unit square onto a convex polygon: u picks a fan triangle by its
// share of the area (and is rescaled within it), then the square-root map fills the triangle.
// Each piece is continuous and measure-preserving, so square strata stay equal-area.
class PolygonSampler {
 public:
  explicit PolygonSampler(const ConvexPolygon& p) : v_(p.vertices) {
    double total = 0;
    for (size_t i = 1; i + 1 < v_.size(); ++i) {
      total += norm(cross(v_[i] - v_[0], v_[i + 1] - v_[0]));
      cumulative_.push_back(total);
    }
    for (double& c : cumulative_) c = total > 0 ? c / total : 1;
    if (!cumulative_.empty()) cumulative_.back() = 1;
  }

  Vec3 point(double u, double v) const {
    const size_t k = std::min<size_t>(
        std::upper_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin(),
        cumulative_.size() - 1);
    const double lo = k == 0 ? 0 : cumulative_[k - 1], hi = cumulative_[k];
    const double w = hi > lo ? std::clamp((u - lo) / (hi - lo), 0.0, 1.0) : 0.5;
    const double r = std::sqrt(w);
    return v_[0] + ((v_[k + 1] - v_[0]) * (1 - v) + (v_[k + 2] - v_[0]) * v) * r;
  }

 private:
  const std::vector<Vec3>& v_;
  std::vector<double> cumulative_;  // normalised cumulative fan-triangle areas
};

std::vector<Vec3> stratified_points(const ConvexPolygon& p, int n, SampleRng& rng) {
  const PolygonSampler sampler(p);
  std::vector<Vec3> pts;
  pts.reserve(static_cast<size_t>(n) * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = (i + rng.unit()) / n, v = (j + rng.unit()) / n;
      pts.push_back(sampler.point(u, v));
    }
  }
  return pts;
}

}  // namespace

RayScene::RayScene(RayScene&& other) noexcept
    : embree_(std::move(other.embree_)),
      polygon_count_(other.polygon_count_),
      rays_cast_(other.rays_cast_.load(std::memory_order_relaxed)) {}

RayScene& RayScene::operator=(RayScene&& other) noexcept {
  if (this != &other) {
    embree_ = std::move(other.embree_);
    polygon_count_ = other.polygon_count_;
    rays_cast_.store(other.rays_cast_.load(std::memory_order_relaxed), std::memory_order_relaxed);
  }
  return *this;
}

RayScene::~RayScene() = default;

absl::StatusOr<RayScene> RayScene::build(std::span<const ConvexPolygon> polygons) {
  for (size_t i = 0; i < polygons.size(); ++i) {
    const std::vector<Vec3>& v = polygons[i].vertices;
    if (v.size() < 3) {
      return absl::InvalidArgumentError(
          absl::StrCat("polygons[", i, "]: ", v.size(), " vertices, at least 3 are needed"));
    }
    for (size_t j = 0; j < v.size(); ++j) {
      if (!fits_embree_float(v[j].x) || !fits_embree_float(v[j].y) || !fits_embree_float(v[j].z)) {
        return absl::InvalidArgumentError(
            absl::StrCat("polygons[", i, "]: vertex ", j, " is not finite or outside float range"));
      }
    }
  }
  RayScene s;
  s.polygon_count_ = static_cast<int>(polygons.size());
  std::vector<std::span<const Vec3>> shapes;
  shapes.reserve(polygons.size());
  for (const ConvexPolygon& p : polygons) shapes.emplace_back(p.vertices);
  absl::StatusOr<EmbreePolygonScene> embree = EmbreePolygonScene::build(shapes);
  if (!embree.ok()) return embree.status();
  s.embree_ = std::move(*embree);
  return s;
}

double RayScene::end_margin(const Vec3& a, const Vec3& b) {
  return 16 * static_cast<double>(FLT_EPSILON) * std::max({norm(b - a), max_abs(a), max_abs(b)});
}

bool RayScene::segment_blocked(const Vec3& a, const Vec3& b,
                               std::span<const int> ignore_ids) const {
  if (!embree_.scene() || !is_finite(a) || !is_finite(b)) return false;
  const Vec3 d = b - a;
  const double length = norm(d);
  const double t0 = end_margin(a, b) / length;
  if (!(2 * t0 < 1)) return false;  // also catches length 0 (t0 = inf or nan)
  QueryContext q;
  rtcInitIntersectContext(&q.embree);
  q.triangle_polygon = embree_.triangle_polygon().data();
  q.ignore = ignore_ids.data();
  q.ignore_count = ignore_ids.size();
  if (!ignore_ids.empty()) q.embree.filter = reject_ignored;
  // Direction b - a, so t runs over [0, 1] along the segment.
  RTCRay ray;
  ray.org_x = to_embree_float(a.x);
  ray.org_y = to_embree_float(a.y);
  ray.org_z = to_embree_float(a.z);
  ray.dir_x = to_embree_float(d.x);
  ray.dir_y = to_embree_float(d.y);
  ray.dir_z = to_embree_float(d.z);
  ray.tnear = to_embree_float(t0);
  ray.tfar = to_embree_float(1 - t0);
  ray.time = 0;
  ray.mask = ~0u;
  ray.id = 0;
  ray.flags = 0;
  rays_cast_.fetch_add(1, std::memory_order_relaxed);
  rtcOccluded1(embree_.scene(), &q.embree, &ray);
  return ray.tfar < 0;  // Embree sets tfar to -inf on a hit
}

double RayScene::visible_fraction(const ConvexPolygon& from, const ConvexPolygon& to,
                                  int samples_per_side, uint64_t seed,
                                  std::span<const int> ignore_ids) const {
  if (from.vertices.size() < 3 || to.vertices.size() < 3) return 1;
  const int n = std::max(1, samples_per_side);
  SampleRng rng(seed);
  const std::vector<Vec3> xs = stratified_points(from, n, rng);
  const std::vector<Vec3> ys = stratified_points(to, n, rng);
  // Pair the strata through a random permutation (Fisher-Yates on our own stream), so each
  // point on either side is used once and no two strata are always joined.
  std::vector<size_t> perm(ys.size());
  std::iota(perm.begin(), perm.end(), size_t{0});
  for (size_t i = perm.size(); i > 1; --i) std::swap(perm[i - 1], perm[rng.next() % i]);
  int64_t visible = 0;
  for (size_t k = 0; k < xs.size(); ++k) {
    if (!segment_blocked(xs[k], ys[perm[k]], ignore_ids)) ++visible;
  }
  return static_cast<double>(visible) / static_cast<double>(xs.size());
}

}  // namespace luxbound

#include "src/visibility/occluder_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <span>

#include "src/math/sah_split.h"

namespace luxbound {
namespace {

constexpr int kMaxLeafItems = 4;
// Cost of one box test against one polygon test, for the heuristic.
constexpr double kTraversalCost = 0.3;

}  // namespace

ShaftAxes::ShaftAxes(std::span<const Vec3> a, std::span<const Vec3> b) {
  for (auto set : {a, b})
    for (const Vec3& v : set) scale_ = std::max(scale_, max_abs(v));
  auto add = [&](const Vec3& axis) {
    const double len = norm(axis);
    if (!(len > 0)) return;
    Axis x{axis / len, 1e300, -1e300};
    for (auto set : {a, b}) {
      for (const Vec3& v : set) {
        x.lo = std::min(x.lo, dot(x.d, v));
        x.hi = std::max(x.hi, dot(x.d, v));
      }
    }
    axes_.push_back(x);
  };
  const std::array<Vec3, 3> unit{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  for (const Vec3& u : unit) add(u);  // first: they reject most boxes
  auto edge = [](std::span<const Vec3> p, size_t i) { return p[(i + 1) % p.size()] - p[i]; };
  for (auto [p, q] : {std::pair{a, b}, std::pair{b, a}}) {
    if (p.size() >= 3) add(newell_normal(p));
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec3 e = edge(p, i);
      for (const Vec3& v : q) add(cross(e, v - p[i]));
      for (const Vec3& u : unit) add(cross(e, u));
    }
  }
}

bool ShaftAxes::separates(const Box& box) const {
  const Vec3 centre = (box.lo + box.hi) * 0.5, half = (box.hi - box.lo) * 0.5;
  // Touching counts as separate, as in separated_from_shaft(), within a tolerance that is
  // never larger than that test's for any polygon in the box (it scales with the shaft's
  // coordinates only): a polygon in a box that only touches the shaft blocks a set of
  // directions of measure zero. This drops the coplanar neighbours of a receiver or source.
  const double tol = 1e-12 * scale_;
  for (const Axis& x : axes_) {
    const double c = dot(x.d, centre);
    const double r =
        std::fabs(x.d.x) * half.x + std::fabs(x.d.y) * half.y + std::fabs(x.d.z) * half.z;
    if (c - r >= x.hi - tol || c + r <= x.lo + tol) return true;
  }
  return false;
}

OccluderBvh::OccluderBvh(const std::vector<std::pair<int, const ConvexPolygon*>>& occluders) {
  if (occluders.empty()) return;
  std::vector<Vec3> centres;
  for (const auto& [id, poly] : occluders) {
    Box b;
    for (const Vec3& v : poly->vertices) b.add(v);
    ids_.push_back(id);
    boxes_.push_back(b);
    centres.push_back((b.lo + b.hi) * 0.5);
  }
  nodes_.reserve(2 * occluders.size());
  nodes_.push_back({});
  build(0, 0, static_cast<int>(ids_.size()), centres);
}

void OccluderBvh::build(int node, int begin, int end, std::vector<Vec3>& centres) {
  Box box, centre_box;
  for (int i = begin; i < end; ++i) {
    box.add(boxes_[i]);
    centre_box.add(centres[i]);
  }
  nodes_[node].box = box;
  const int n = end - begin;
  auto make_leaf = [&] {
    nodes_[node].first = begin;
    nodes_[node].count = n;
  };
  if (n <= kMaxLeafItems) return make_leaf();
  // The split plane of least surface-area cost over the bins of every axis.
  const SahSplit split = best_sah_split(std::span(boxes_).subspan(begin, n),
                                        std::span(centres).subspan(begin, n), centre_box);
  // Worth it when cheaper than a leaf, which tests every polygon.
  const double parent = std::max(box.half_area(), 1e-300);
  const bool worth = split.axis >= 0 && kTraversalCost + split.cost / parent < n;
  int mid = begin;
  if (worth) {
    const double lo = centre_box.lo[split.axis];
    const double extent = centre_box.hi[split.axis] - lo;
    auto left = [&](int i) { return sah_bin(centres[i][split.axis], lo, extent) <= split.bin; };
    // A stable partition of the three parallel arrays keeps the build deterministic.
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), begin);
    std::stable_partition(order.begin(), order.end(), left);
    mid = begin + static_cast<int>(std::count_if(order.begin(), order.end(), left));
    std::vector<int> ids(n);
    std::vector<Box> boxes(n);
    std::vector<Vec3> cs(n);
    for (int k = 0; k < n; ++k) {
      ids[k] = ids_[order[k]];
      boxes[k] = boxes_[order[k]];
      cs[k] = centres[order[k]];
    }
    std::copy(ids.begin(), ids.end(), ids_.begin() + begin);
    std::copy(boxes.begin(), boxes.end(), boxes_.begin() + begin);
    std::copy(cs.begin(), cs.end(), centres.begin() + begin);
  }
  if (mid == begin || mid == end) {
    // No useful plane (coincident centres, or the heuristic prefers one leaf): split large
    // sets in half anyway so that a leaf never holds more than a few dozen polygons.
    if (n <= 8 * kMaxLeafItems) return make_leaf();
    mid = begin + n / 2;
  }
  const int first_child = static_cast<int>(nodes_.size());
  nodes_[node].first = first_child;
  nodes_[node].count = 0;
  nodes_.push_back({});
  nodes_.push_back({});
  build(first_child, begin, mid, centres);
  build(first_child + 1, mid, end, centres);
}

std::vector<int> OccluderBvh::ids() const {
  std::vector<int> out = ids_;
  std::sort(out.begin(), out.end());
  return out;
}

bool OccluderBvh::gather(const ShaftAxes& shaft, std::vector<int>& out, int64_t& box_tests,
                         size_t limit) const {
  out.clear();
  if (nodes_.empty()) return true;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    ++box_tests;
    if (shaft.separates(node.box)) continue;
    if (node.count == 0) {
      stack.push_back(node.first + 1);
      stack.push_back(node.first);
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i) {
      // A polygon's own box is a cheap first test before the exact one.
      ++box_tests;
      if (!shaft.separates(boxes_[i])) out.push_back(ids_[i]);
    }
    if (out.size() > limit) {
      out.clear();
      return false;
    }
  }
  std::sort(out.begin(), out.end());
  return true;
}

}  // namespace luxbound

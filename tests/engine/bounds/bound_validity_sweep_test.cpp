// Bound validity: every method's [min, max] (and linear bounds) against F sampled densely on
// the receiver (vertices, 33 points per edge, a 33x33 interior grid), over random pairs.
// LUXBOUND_SWEEP_PAIRS sets the number of pairs (make test runs 10^5); the linear bounds over
// the elements below each receiver are checked on a fifth of them.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>

#include "luxbound/form_factor.h"
#include "luxbound/form_factor_bounds.h"
#include "src/math/polygon_distance.h"
#include "support/random_pairs.h"

namespace luxbound {
namespace {

using testing::PairCase;
using testing::RandomGeometry;

int sweep_size() {
  const char* env = std::getenv("LUXBOUND_SWEEP_PAIRS");
  return env ? std::max(1, std::atoi(env)) : 20000;
}

// Dense sample of a triangle or quad: vertices, edges, a 33x33 parameter grid and rows 1e-9
// and 1e-5 from each edge.
std::vector<Vec3> dense_samples(const std::vector<Vec3>& r) {
  constexpr int kGrid = 33;
  std::vector<Vec3> pts(r.begin(), r.end());
  for (size_t i = 0; i < r.size(); ++i) {
    for (int k = 1; k < kGrid; ++k)
      pts.push_back(r[i] + (r[(i + 1) % r.size()] - r[i]) * (k / 33.0));
  }
  // Parameters: the interior grid plus rows hugging the edges, where F has its limits when
  // the receiver touches the emitter.
  std::vector<double> params = {1e-9, 1e-5};
  for (int a = 1; a < kGrid; ++a) params.push_back(a / 33.0);
  params.push_back(1 - 1e-5);
  params.push_back(1 - 1e-9);
  for (double s : params) {
    for (double t : params) {
      if (r.size() == 4) {  // bilinear: stays inside a convex quad
        const Vec3 p = r[0] * ((1 - s) * (1 - t)) + r[1] * (s * (1 - t)) + r[2] * (s * t) +
                       r[3] * ((1 - s) * t);
        pts.push_back(p);
      } else {  // collapsed bilinear: t near 1 hugs the edge r1-r2
        pts.push_back(r[0] * ((1 - s) * (1 - t)) + r[1] * s + r[2] * ((1 - s) * t));
      }
    }
  }
  return pts;
}

std::string describe(const PairCase& c) {
  std::string s = c.kind + " receiver=[";
  char buf[96];
  for (const Vec3& v : c.receiver) {
    std::snprintf(buf, sizeof buf, "[%.17g,%.17g,%.17g],", v.x, v.y, v.z);
    s += buf;
  }
  s += "] emitter=[";
  for (const Vec3& v : c.emitter) {
    std::snprintf(buf, sizeof buf, "[%.17g,%.17g,%.17g],", v.x, v.y, v.z);
    s += buf;
  }
  return s + "]";
}

TEST(BoundValiditySweep, NoGuaranteedMethodIsViolated) {
  const int pairs = sweep_size();
  constexpr BoundMethod kMethods[] = {BoundMethod::kExhaustive, BoundMethod::kLinear,
                                      BoundMethod::kCertified, BoundMethod::kSimple,
                                      BoundMethod::kLischinski};
  std::map<BoundMethod, int> violated;
  std::map<std::string, int> lischinski_by_kind, pairs_by_kind;
  std::map<std::pair<BoundMethod, BoundPath>, int> paths;
  int lischinski_over_1pct = 0;
  RandomGeometry rg(1998);
  int tested = 0;
  for (int i = 0; i < pairs; ++i) {
    const PairCase c = testing::random_pair(rg, i);
    auto receiver = make_convex_polygon(c.receiver, "receiver");
    auto emitter = make_convex_polygon(c.emitter, "emitter");
    if (!receiver.ok() || !emitter.ok()) continue;
    ++tested;
    ++pairs_by_kind[c.kind];
    std::map<BoundMethod, FormFactorBounds> bounds;
    for (BoundMethod m : kMethods) {
      auto b = form_factor_bounds(*receiver, *emitter, m);
      ASSERT_TRUE(b.ok()) << b.status();
      ASSERT_TRUE(std::isfinite(b->min) && std::isfinite(b->max) && b->min <= b->max)
          << to_string(m) << " " << describe(c);
      bounds[m] = *b;
      ++paths[{m, b->path}];
    }
    bool lischinski_far = false;
    std::map<BoundMethod, bool> bad;
    const double line_width = 1e-12 * (receiver->diameter + emitter->diameter);
    for (const Vec3& p : dense_samples(receiver->vertices)) {
      const PointFormFactor f =
          point_form_factor(p, receiver->normal, *emitter, Derivatives::kNone);
      // F is discontinuous where the receiver touches the emitter: bounds flagged `contact`
      // hold beside the contact line (the samples 1e-9 from it), not on it: not at points of
      // the emitter, nor in its plane (a line of the receiver, where the emitter is seen
      // edge-on and F is 0 up to rounding).
      if (f.singular) continue;
      const bool on_contact_line =
          std::fabs(dot(emitter->normal, p - emitter->vertices[0])) <= line_width ||
          distance_point_polygon(p, emitter->vertices, emitter->normal) <= line_width;
      for (BoundMethod m : kMethods) {
        const FormFactorBounds& b = bounds[m];
        if (b.contact && on_contact_line) continue;
        const double lo = b.lower_at(*receiver, p), hi = b.upper_at(*receiver, p);
        if (f.F + f.abs_error < lo || f.F - f.abs_error > hi) {
          if (!bad[m] && m != BoundMethod::kLischinski) {
            ADD_FAILURE() << to_string(m) << " violated (path " << to_string(b.path)
                          << "): F=" << f.F << " not in [" << lo << ", " << hi << "] "
                          << describe(c);
          }
          bad[m] = true;
          if (m == BoundMethod::kLischinski && f.F > hi * 1.01) lischinski_far = true;
        }
      }
    }
    for (auto [m, v] : bad) violated[m] += v;
    if (bad[BoundMethod::kLischinski]) ++lischinski_by_kind[c.kind];
    lischinski_over_1pct += lischinski_far;
  }
  std::printf("bound validity sweep: %d pairs tested\n", tested);
  for (BoundMethod m : kMethods) {
    std::printf("  %-11s violated on %d pairs (%.2f%%)\n", std::string(to_string(m)).c_str(),
                violated[m], 100.0 * violated[m] / tested);
  }
  std::printf("  lischinski  misses the maximum by more than 1%% on %d pairs (%.2f%%)\n",
              lischinski_over_1pct, 100.0 * lischinski_over_1pct / tested);
  for (auto [key, n] : paths) {
    std::printf("  path %-11s %-18s %6.2f%%\n", std::string(to_string(key.first)).c_str(),
                std::string(to_string(key.second)).c_str(), 100.0 * n / tested);
  }
  for (auto [kind, n] : pairs_by_kind) {
    std::printf("  lischinski on %-14s %5d of %5d pairs violated\n", kind.c_str(),
                lischinski_by_kind[kind], n);
  }
  EXPECT_GE(tested, pairs * 9 / 10);
  EXPECT_EQ(violated[BoundMethod::kCertified], 0);
  EXPECT_EQ(violated[BoundMethod::kExhaustive], 0);
  EXPECT_EQ(violated[BoundMethod::kLinear], 0);
  EXPECT_EQ(violated[BoundMethod::kSimple], 0);
  // The sampled baseline is not a bound; the sweep must be able to show it.
  EXPECT_GT(violated[BoundMethod::kLischinski], 0);
}

// The four children of a triangle or quad by midpoint subdivision, as the element tree makes.
std::vector<std::vector<Vec3>> children_of(const std::vector<Vec3>& v) {
  auto mid = [](const Vec3& a, const Vec3& b) { return (a + b) * 0.5; };
  if (v.size() == 3) {
    const Vec3 m01 = mid(v[0], v[1]), m12 = mid(v[1], v[2]), m20 = mid(v[2], v[0]);
    return {{v[0], m01, m20}, {m01, v[1], m12}, {m20, m12, v[2]}, {m01, m12, m20}};
  }
  const Vec3 m01 = mid(v[0], v[1]), m12 = mid(v[1], v[2]), m23 = mid(v[2], v[3]),
             m30 = mid(v[3], v[0]), c = (v[0] + v[1] + v[2] + v[3]) / 4.0;
  return {{v[0], m01, c, m30}, {m01, v[1], m12, c}, {c, m12, v[2], m23}, {m30, c, m23, v[3]}};
}

// The affine function over the region's plane with the given values at its vertices 0, 1, 2
// (a quad's vertex 3 agrees with them), at p.
double affine_at(const std::vector<Vec3>& region, const std::array<double, 4>& value,
                 const Vec3& p) {
  const Vec3 e1 = region[1] - region[0], e2 = region[2] - region[0], d = p - region[0];
  const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2);
  const double det = g11 * g22 - g12 * g12;
  const double a = (g22 * dot(d, e1) - g12 * dot(d, e2)) / det;
  const double b = (g11 * dot(d, e2) - g12 * dot(d, e1)) / det;
  return value[0] + a * (value[1] - value[0]) + b * (value[2] - value[0]);
}

// Linear bounds evaluated over the elements below the receiver (what the solver gathers
// with): children, grandchildren and one great-grandchild of each, against F sampled on each.
TEST(BoundValiditySweep, LinearBoundsHoldOnEveryElementBelowTheReceiver) {
  const int pairs = std::max(1, sweep_size() / 5);
  RandomGeometry rg(2024);
  int with_linear = 0, regions = 0, violated = 0, tighter = 0;
  double width_ratio_sum = 0;
  for (int i = 0; i < pairs; ++i) {
    const PairCase c = testing::random_pair(rg, i);
    auto receiver = make_convex_polygon(c.receiver, "receiver");
    auto emitter = make_convex_polygon(c.emitter, "emitter");
    if (!receiver.ok() || !emitter.ok()) continue;
    const auto b = form_factor_bounds(*receiver, *emitter, BoundMethod::kLinear);
    ASSERT_TRUE(b.ok()) << b.status();
    if (!b->linear_error) continue;
    ++with_linear;
    std::vector<std::vector<Vec3>> below;
    for (const auto& child : children_of(receiver->vertices)) {
      below.push_back(child);
      for (const auto& grandchild : children_of(child)) {
        below.push_back(grandchild);
        below.push_back(children_of(grandchild)[i % 4]);
      }
    }
    for (const auto& region : below) {
      const FormFactorBounds::RegionBounds in = b->over_region(ReceiverRegion(*receiver, region));
      // The range the affine bounds give over the region (their extremes are at vertices).
      double lowest = 1, highest = 0;
      for (size_t k = 0; k < region.size(); ++k) {
        lowest = std::min(lowest, in.lower[k]);
        highest = std::max(highest, in.upper[k]);
      }
      ++regions;
      tighter += highest - lowest < 0.5 * (b->max - b->min);
      if (b->max > b->min) width_ratio_sum += (highest - lowest) / (b->max - b->min);
      bool bad = false;
      for (const Vec3& p : dense_samples(region)) {
        const PointFormFactor f =
            point_form_factor(p, receiver->normal, *emitter, Derivatives::kNone);
        if (f.singular) continue;
        const double lower = affine_at(region, in.lower, p), upper = affine_at(region, in.upper, p);
        if (f.F + f.abs_error < lower || f.F - f.abs_error > upper) {
          if (!bad) {
            ADD_FAILURE() << "F=" << f.F << " not in [" << lower << ", " << upper
                          << "] over a region below " << describe(c);
          }
          bad = true;
        }
      }
      violated += bad;
    }
  }
  std::printf(
      "linear bounds below the receiver: %d pairs with linear bounds, %d regions, "
      "%d violated, %.1f%% at most half as wide as [min, max], mean width ratio %.3f\n",
      with_linear, regions, violated, 100.0 * tighter / std::max(1, regions),
      width_ratio_sum / std::max(1, regions));
  EXPECT_GT(with_linear, pairs / 50) << "too few pairs with linear bounds to test anything";
  EXPECT_EQ(violated, 0);
  // The point of evaluating per element: deep elements get much narrower ranges.
  EXPECT_GT(tighter, regions / 2);
}

}  // namespace
}  // namespace luxbound

// Cost and tightness of form_factor_bounds for every BoundMethod.
//
//  (a) Google Benchmark timings: ns per form_factor_bounds call, cycling through a fixed pool of
//      seeded random receiver/emitter pairs from random_pair() (tests/support/random_pairs.h).
//      Unless given on the command line: 9 interleaved repetitions of >= 0.05 s, median reported.
//  (b) After the timings, a tightness report over a fixed random set of pairs (markdown on
//      stdout): relative width (Fmax - Fmin) / Fmax, the linear bounds' error, the distribution
//      of the deciding path, a per-path cost breakdown, and a coarse sampled validity check.
//
// Extra flag: --tightness_pairs=N (default 20000; 0 skips the report).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "luxbound/form_factor.h"
#include "luxbound/form_factor_bounds.h"
#include "luxbound/polygon.h"
#include "support/random_pairs.h"

namespace luxbound {
namespace {

using testing::PairCase;
using testing::RandomGeometry;

constexpr uint64_t kSeed = 20240607;
constexpr size_t kPoolSize = 1024;  // a power of two: the cycling index is a mask
// A sampled violation smaller than this fraction of Fmax is counted as rounding-level.
constexpr double kRoundingLevel = 1e-12;
constexpr BoundMethod kMethods[] = {BoundMethod::kExhaustive, BoundMethod::kLinear,
                                    BoundMethod::kCertified, BoundMethod::kSimple,
                                    BoundMethod::kLischinski};

struct Pair {
  ConvexPolygon receiver, emitter;
  std::string kind;
};

// The first `count` draws of random_pair() with seed kSeed, minus those that fail validation.
std::vector<Pair> make_pairs(int count, int* skipped) {
  RandomGeometry rg(kSeed);
  std::vector<Pair> pairs;
  pairs.reserve(static_cast<size_t>(count));
  *skipped = 0;
  for (int i = 0; i < count; ++i) {
    const PairCase c = testing::random_pair(rg, i);
    auto r = make_convex_polygon(c.receiver, "receiver");
    auto e = make_convex_polygon(c.emitter, "emitter");
    if (!r.ok() || !e.ok()) {
      ++*skipped;
      continue;
    }
    pairs.push_back({*std::move(r), *std::move(e), c.kind});
  }
  return pairs;
}

void BM_FormFactorBounds(benchmark::State& state, const std::vector<Pair>* pool,
                         BoundMethod method) {
  const size_t mask = pool->size() - 1;
  size_t i = 0;
  for (auto _ : state) {
    const Pair& p = (*pool)[i];
    auto b = form_factor_bounds(p.receiver, p.emitter, method);
    benchmark::DoNotOptimize(b);
    i = (i + 1) & mask;
  }
  state.SetItemsProcessed(state.iterations());  // one call per iteration
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  const size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  const double hi = v[k];
  if (v.size() % 2) return hi;
  return (*std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k)) + hi) / 2;
}

// Sample points of a receiver: a barycentric grid of a triangle (15 points), a bilinear grid
// of a quad (25 points), vertices included.
std::vector<Vec3> sample_points(const ConvexPolygon& r) {
  std::vector<Vec3> pts;
  const auto& v = r.vertices;
  constexpr int kN = 4;
  if (v.size() == 3) {
    for (int i = 0; i <= kN; ++i)
      for (int j = 0; i + j <= kN; ++j) {
        const double a = double(i) / kN, b = double(j) / kN;
        pts.push_back(v[0] * (1 - a - b) + v[1] * a + v[2] * b);
      }
  } else {
    for (int i = 0; i <= kN; ++i)
      for (int j = 0; j <= kN; ++j) {
        const double s = double(i) / kN, t = double(j) / kN;
        pts.push_back((v[0] * (1 - s) + v[1] * s) * (1 - t) + (v[3] * (1 - s) + v[2] * s) * t);
      }
  }
  return pts;
}

struct MethodStats {
  int ok = 0, errors = 0, positive = 0;  // positive: Fmax > 0
  int zero_min = 0;                      // Fmax > 0 and Fmin <= 0
  std::vector<double> rel_width;         // (Fmax - Fmin) / Fmax, Fmax > 0
  int linear_applies = 0;
  std::vector<double> linear_rel;           // linear_error / Fmax, where it applies, Fmax > 0
  std::vector<double> rel_width_if_linear;  // constant width on those same pairs
  std::map<int, int> path_count;
  std::map<int, double> path_ns;  // summed wall time per path
  std::map<std::string, std::vector<double>> rel_width_by_kind;
  std::vector<double> overshoot;  // Fmax / (largest sampled F), where that is > 0
  int violated_pairs = 0;         // pairs with a sample point outside the bounds
  int rounding_level = 0;         // ... of which all by less than kRoundingLevel * Fmax
  int checked_pairs = 0;
};

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void tightness_report(int count) {
  int skipped = 0;
  const std::vector<Pair> pairs = make_pairs(count, &skipped);

  // Exact F (with its rounding-error estimate) at the sample points, shared by all methods.
  struct Sample {
    Vec3 p;
    double F, err;
  };
  std::vector<std::vector<Sample>> samples(pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i) {
    for (const Vec3& p : sample_points(pairs[i].receiver)) {
      const PointFormFactor f =
          point_form_factor(p, pairs[i].receiver.normal, pairs[i].emitter, Derivatives::kNone);
      if (!f.singular) samples[i].push_back({p, f.F, f.abs_error});
    }
  }

  std::map<BoundMethod, MethodStats> stats;
  std::map<int, std::string> path_names;
  std::vector<std::string> kinds;
  for (const Pair& p : pairs)
    if (std::find(kinds.begin(), kinds.end(), p.kind) == kinds.end()) kinds.push_back(p.kind);

  for (BoundMethod m : kMethods) {
    MethodStats& s = stats[m];
    for (size_t i = 0; i < pairs.size(); ++i) {
      const Pair& p = pairs[i];
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = form_factor_bounds(p.receiver, p.emitter, m);
      const auto t1 = std::chrono::steady_clock::now();
      if (!r.ok()) {
        ++s.errors;
        continue;
      }
      const FormFactorBounds& b = *r;
      ++s.ok;
      const int path = static_cast<int>(b.path);
      path_names.emplace(path, std::string(to_string(b.path)));
      ++s.path_count[path];
      s.path_ns[path] += std::chrono::duration<double, std::nano>(t1 - t0).count();
      if (b.max > 0) {
        ++s.positive;
        if (b.min <= 0) ++s.zero_min;
        const double w = (b.max - b.min) / b.max;
        s.rel_width.push_back(w);
        s.rel_width_by_kind[p.kind].push_back(w);
        if (b.linear_error) {
          s.linear_rel.push_back(*b.linear_error / b.max);
          s.rel_width_if_linear.push_back(w);
        }
      }
      if (b.linear_error) ++s.linear_applies;
      if (!samples[i].empty()) {
        ++s.checked_pairs;
        double worst = 0, sampled_max = 0;  // worst: largest excess over the bounds
        for (const Sample& q : samples[i]) {
          double lo = b.min, hi = b.max;
          if (b.linear_error) {
            lo = std::max(lo, b.lower_at(p.receiver, q.p));
            hi = std::min(hi, b.upper_at(p.receiver, q.p));
          }
          worst = std::max({worst, (q.F - q.err) - hi, lo - (q.F + q.err)});
          sampled_max = std::max(sampled_max, q.F);
        }
        if (worst > 0) {
          ++s.violated_pairs;
          if (worst < kRoundingLevel * b.max) ++s.rounding_level;
        }
        if (sampled_max > 0) s.overshoot.push_back(b.max / sampled_max);
      }
    }
  }

  std::printf("\n## form_factor_bounds: tightness over %zu pairs\n\n", pairs.size());
  std::printf(
      "random_pair() draws 0..%d with seed %llu; %d draws skipped (make_convex_polygon "
      "failed). Relative width is (Fmax - Fmin) / Fmax over the pairs with Fmax > 0.\n\n",
      count - 1, static_cast<unsigned long long>(kSeed), skipped);
  std::printf(
      "| method | ok | errors | Fmax > 0 | of which Fmin = 0 | mean rel. width | "
      "median rel. width | mean Fmax / sampled max | median Fmax / sampled max | sampled "
      "violations "
      "(rounding-level) |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (BoundMethod m : kMethods) {
    const MethodStats& s = stats[m];
    std::printf("| %s | %d | %d | %d | %s | %s | %s | %s | %s | %d / %d (%d) |\n",
                std::string(to_string(m)).c_str(), s.ok, s.errors, s.positive,
                fmt("%.4f", s.positive ? double(s.zero_min) / s.positive : NAN).c_str(),
                fmt("%.4f", mean(s.rel_width)).c_str(), fmt("%.4f", median(s.rel_width)).c_str(),
                fmt("%.3f", mean(s.overshoot)).c_str(), fmt("%.3f", median(s.overshoot)).c_str(),
                s.violated_pairs, s.checked_pairs, s.rounding_level);
  }
  std::printf(
      "\nSampled max: the largest F over the receiver's 15 (triangle) or 25 (quad) grid points "
      "(vertices included; points where F is singular skipped), a lower estimate of the true "
      "max, so Fmax / sampled max slightly overstates the upper bound's overshoot. Sampled "
      "violations: pairs where F at a grid point, +- its rounding-error estimate, falls outside "
      "[Fmin, Fmax] (intersected with the pointwise linear bounds where they apply); in "
      "parentheses those whose every excess is below %g Fmax. A coarse check, not the validity "
      "sweep; the %s baseline is expected to fail it.\n",
      kRoundingLevel, std::string(to_string(BoundMethod::kLischinski)).c_str());

  {
    const MethodStats& s = stats[BoundMethod::kLinear];
    std::printf(
        "\n### Linear bounds (method %s)\n\n"
        "| applies (of ok pairs) | mean linear_error / Fmax | median linear_error / Fmax | "
        "mean rel. width, same pairs | median rel. width, same pairs |\n"
        "|---:|---:|---:|---:|---:|\n",
        std::string(to_string(BoundMethod::kLinear)).c_str());
    std::printf("| %s (%d / %d) | %s | %s | %s | %s |\n",
                fmt("%.4f", s.ok ? double(s.linear_applies) / s.ok : NAN).c_str(), s.linear_applies,
                s.ok, fmt("%.4g", mean(s.linear_rel)).c_str(),
                fmt("%.4g", median(s.linear_rel)).c_str(),
                fmt("%.4f", mean(s.rel_width_if_linear)).c_str(),
                fmt("%.4f", median(s.rel_width_if_linear)).c_str());
  }

  std::printf("\n### Deciding path (fraction of ok pairs)\n\n| method |");
  for (const auto& [path, name] : path_names) std::printf(" %s |", name.c_str());
  std::printf("\n|---|");
  for (size_t i = 0; i < path_names.size(); ++i) std::printf("---:|");
  std::printf("\n");
  for (BoundMethod m : kMethods) {
    const MethodStats& s = stats[m];
    std::printf("| %s |", std::string(to_string(m)).c_str());
    for (const auto& [path, name] : path_names) {
      const auto it = s.path_count.find(path);
      const int c = it == s.path_count.end() ? 0 : it->second;
      std::printf(" %s |", c ? fmt("%.4f", s.ok ? double(c) / s.ok : NAN).c_str() : "0");
    }
    std::printf("\n");
  }

  std::printf(
      "\n### Mean ns per call by deciding path (single timed pass, steady_clock per call)\n\n"
      "| method | all |");
  for (const auto& [path, name] : path_names) std::printf(" %s |", name.c_str());
  std::printf("\n|---|---:|");
  for (size_t i = 0; i < path_names.size(); ++i) std::printf("---:|");
  std::printf("\n");
  for (BoundMethod m : kMethods) {
    const MethodStats& s = stats[m];
    double total = 0;
    for (const auto& [path, ns] : s.path_ns) total += ns;
    std::printf("| %s | %s |", std::string(to_string(m)).c_str(),
                fmt("%.0f", s.ok ? total / s.ok : NAN).c_str());
    for (const auto& [path, name] : path_names) {
      const auto it = s.path_count.find(path);
      std::printf(" %s |", it == s.path_count.end()
                               ? "-"
                               : fmt("%.0f", s.path_ns.at(path) / it->second).c_str());
    }
    std::printf("\n");
  }

  std::printf("\n### Mean relative width by pair kind\n\n| method |");
  for (const std::string& k : kinds) std::printf(" %s |", k.c_str());
  std::printf("\n|---|");
  for (size_t i = 0; i < kinds.size(); ++i) std::printf("---:|");
  std::printf("\n");
  for (BoundMethod m : kMethods) {
    const MethodStats& s = stats[m];
    std::printf("| %s |", std::string(to_string(m)).c_str());
    for (const std::string& k : kinds) {
      const auto it = s.rel_width_by_kind.find(k);
      std::printf(" %s |",
                  it == s.rel_width_by_kind.end() ? "-" : fmt("%.4f", mean(it->second)).c_str());
    }
    std::printf("\n");
  }
}

}  // namespace
}  // namespace luxbound

int main(int argc, char** argv) {
  using namespace luxbound;
  // Our own flag, removed before Google Benchmark sees the arguments.
  int tightness_pairs = 20000;
  // Defaults first, so that the same flags given on the command line override them: as in
  // form_factor_bench.cpp, many short interleaved repetitions and their median.
  char min_time[] = "--benchmark_min_time=0.05";
  char reps[] = "--benchmark_repetitions=9";
  char interleave[] = "--benchmark_enable_random_interleaving=true";
  char aggregates[] = "--benchmark_report_aggregates_only=true";
  std::vector<char*> args{argv[0], min_time, reps, interleave, aggregates};
  constexpr std::string_view kFlag = "--tightness_pairs=";
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a.substr(0, kFlag.size()) == kFlag) {
      tightness_pairs = std::atoi(argv[i] + kFlag.size());
    } else {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  int skipped = 0;
  std::vector<Pair> pool = make_pairs(static_cast<int>(kPoolSize) * 2, &skipped);
  if (pool.size() < kPoolSize) {
    std::fprintf(stderr, "only %zu valid pairs for the timing pool\n", pool.size());
    return 1;
  }
  pool.resize(kPoolSize);
  for (BoundMethod m : kMethods) {
    const std::string name = std::string("form_factor_bounds/") + std::string(to_string(m));
    benchmark::RegisterBenchmark(name.c_str(), BM_FormFactorBounds, &pool, m)
        ->Unit(benchmark::kNanosecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  std::fflush(stdout);
  if (tightness_pairs > 0) tightness_report(tightness_pairs);
  benchmark::Shutdown();
  return 0;
}

// Nanoseconds per evaluation of point_form_factor (F only, F + gradient, F + gradient +
// Hessian) for triangle and quad emitters, and the cost ratios of the derivatives, all from one
// run. Each benchmark cycles through a fixed pool of seeded random configurations so that
// branch prediction and caches see realistic variety.
//
// Regimes:
//   typical  emitter of diameter ~1 at distance 0.5-3, receiver facing it, no horizon clip
//   clipped  the same, but the receiver's plane cuts the emitter (horizon clip and the extra
//            Hessian term of a moving horizon)
//   tiny     emitter of diameter ~1e-3 at distance 1: every edge subtends less than the
//            quadrature angle, so the gradient and Hessian take the Gauss-Legendre path
//
// Unless given on the command line, the binary runs 9 repetitions of at least 0.05 s each with
// random interleaving and reports their median (the machine is shared and noisy: many short
// interleaved repetitions spread slow phases evenly over the benchmarks whose ratios are
// printed at the end, and the median drops the bursts). About 12 s in all.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "luxbound/form_factor.h"
#include "luxbound/polygon.h"
#include "support/random_geometry.h"

namespace luxbound {
namespace {

using testing::RandomGeometry;

constexpr size_t kPoolSize = 1024;  // a power of two: the cycling index is a mask
// Mirrors kQuadratureAngle in src/formfactor/edge_moments.h (only for the pool statistics).
constexpr double kQuadratureAngle = 0.1;

enum class Regime { kTypical, kClipped, kTiny };
constexpr Regime kRegimes[] = {Regime::kTypical, Regime::kClipped, Regime::kTiny};

const char* regime_name(Regime r) {
  switch (r) {
    case Regime::kTypical:
      return "typical";
    case Regime::kClipped:
      return "clipped";
    case Regime::kTiny:
      return "tiny";
  }
  return "?";
}

struct Shape {
  const char* name;
  int sides;
};
constexpr Shape kShapes[] = {{"triangle", 3}, {"quad", 4}};

constexpr Derivatives kDerivs[] = {Derivatives::kNone, Derivatives::kGradient,
                                   Derivatives::kHessian};
const char* deriv_name(Derivatives d) {
  switch (d) {
    case Derivatives::kNone:
      return "F";
    case Derivatives::kGradient:
      return "F_grad";
    case Derivatives::kHessian:
      return "F_grad_hess";
  }
  return "?";
}

struct Config {
  Vec3 x, n;  // receiver point and its unit normal
  ConvexPolygon emitter;
};

// One random configuration of `regime`, or nothing if the draw does not fit it.
std::optional<Config> try_config(RandomGeometry& rg, int sides, Regime regime) {
  const bool tiny = regime == Regime::kTiny;
  const Vec3 ns = rg.unit_vector();
  const Vec3 centre = rg.point_in_box(2);
  const double radius = tiny ? 5e-4 : rg.uniform(0.35, 0.7);  // diameter ~1e-3 or ~1
  const double dist = tiny ? 1.0 : rg.uniform(0.5, 3);
  auto emitter =
      make_convex_polygon(rg.convex_polygon(centre, ns, sides, radius, rg.uniform(0.4, 1)));
  if (!emitter.ok()) return std::nullopt;
  Vec3 dir = rg.unit_vector();
  if (dot(dir, ns) < 0) dir = -dir;
  if (dot(dir, ns) < 0.2) return std::nullopt;  // keep away from the emitter's plane
  const Vec3 x = centre + dir * dist;
  Vec3 n = rg.unit_vector();
  if (dot(n, centre - x) < 0) n = -n;  // the receiver faces the emitter's centre
  const PointFormFactor f = point_form_factor(x, n, *emitter, Derivatives::kHessian);
  if (f.singular || !(f.F > 0)) return std::nullopt;
  if (f.horizon_clipped != (regime == Regime::kClipped)) return std::nullopt;
  return Config{x, n, *std::move(emitter)};
}

std::vector<Config> make_pool(int sides, Regime regime) {
  RandomGeometry rg(20240601 + 10 * sides + static_cast<int>(regime));
  std::vector<Config> pool;
  pool.reserve(kPoolSize);
  while (pool.size() < kPoolSize) {
    if (auto c = try_config(rg, sides, regime)) pool.push_back(*std::move(c));
  }
  return pool;
}

struct PoolStats {
  double mean_F = 0;
  double small_edge_fraction = 0;  // edges (unclipped) subtending < kQuadratureAngle
};

PoolStats pool_stats(const std::vector<Config>& pool) {
  PoolStats s;
  size_t edges = 0, small = 0;
  for (const Config& c : pool) {
    s.mean_F += point_form_factor(c.x, c.n, c.emitter, Derivatives::kNone).F;
    const auto& v = c.emitter.vertices;
    for (size_t i = 0; i < v.size(); ++i) {
      const Vec3 r0 = v[i] - c.x, r1 = v[(i + 1) % v.size()] - c.x;
      const double gamma = std::atan2(norm(cross(r0, r1)), dot(r0, r1));
      ++edges;
      if (gamma < kQuadratureAngle) ++small;
    }
  }
  s.mean_F /= static_cast<double>(pool.size());
  s.small_edge_fraction = static_cast<double>(small) / static_cast<double>(edges);
  return s;
}

void BM_PointFormFactor(benchmark::State& state, const std::vector<Config>* pool,
                        Derivatives what) {
  size_t i = 0;
  for (auto _ : state) {
    const Config& c = (*pool)[i];
    PointFormFactor f = point_form_factor(c.x, c.n, c.emitter, what);
    benchmark::DoNotOptimize(f);
    i = (i + 1) & (kPoolSize - 1);
  }
  state.SetItemsProcessed(state.iterations());  // one evaluation per iteration
}

std::string bench_name(const Shape& s, Regime r, Derivatives d) {
  return std::string("point_form_factor/") + s.name + "/" + regime_name(r) + "/" + deriv_name(d);
}

double to_ns(double t, benchmark::TimeUnit unit) {
  switch (unit) {
    case benchmark::kNanosecond:
      return t;
    case benchmark::kMicrosecond:
      return t * 1e3;
    case benchmark::kMillisecond:
      return t * 1e6;
    case benchmark::kSecond:
      return t * 1e9;
  }
  return t;
}

struct Timing {
  double real_ns = 0, cpu_ns = 0;
};

double median_of(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  const size_t k = t.size() / 2;
  return t.size() % 2 ? t[k] : (t[k - 1] + t[k]) / 2;
}

// The console reporter, also keeping each benchmark's real and CPU time per iteration: the
// median aggregate when there are repetitions, else the median of the iteration runs.
class CapturingReporter : public benchmark::ConsoleReporter {
 public:
  CapturingReporter() : ConsoleReporter(OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      const Timing t{to_ns(r.GetAdjustedRealTime(), r.time_unit),
                     to_ns(r.GetAdjustedCPUTime(), r.time_unit)};
      const std::string& name = r.run_name.function_name;
      if (r.run_type == Run::RT_Iteration) {
        iterations_[name].push_back(t);
      } else if (r.aggregate_name == "median") {
        medians_[name] = t;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }

  std::optional<Timing> timing(const std::string& name) const {
    if (auto it = medians_.find(name); it != medians_.end()) return it->second;
    auto it = iterations_.find(name);
    if (it == iterations_.end() || it->second.empty()) return std::nullopt;
    std::vector<double> real, cpu;
    for (const Timing& t : it->second) {
      real.push_back(t.real_ns);
      cpu.push_back(t.cpu_ns);
    }
    return Timing{median_of(real), median_of(cpu)};
  }

 private:
  std::map<std::string, std::vector<Timing>> iterations_;
  std::map<std::string, Timing> medians_;
};

std::string cell(const char* f, std::optional<double> v) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, *v);
  return buf;
}

std::optional<double> ratio(std::optional<double> a, std::optional<double> b) {
  if (!a || !b || !(*b > 0)) return std::nullopt;
  return *a / *b;
}

void print_summary(const CapturingReporter& rep, const std::map<std::string, PoolStats>& stats) {
  std::printf(
      "\n## point_form_factor: ns per evaluation (median real time) and derivative cost ratios\n\n"
      "| emitter | regime | F (ns) | F+grad (ns) | F+grad+Hessian (ns) | F+grad / F | "
      "F+grad+H / F | CPU: F+grad / F | CPU: F+grad+H / F | mean F | edges < %.1f rad |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
      kQuadratureAngle);
  std::vector<std::string> preempted;
  for (const Shape& s : kShapes) {
    for (Regime r : kRegimes) {
      std::optional<double> real[3], cpu[3];
      for (int d = 0; d < 3; ++d) {
        const std::string name = bench_name(s, r, kDerivs[d]);
        if (const auto t = rep.timing(name)) {
          real[d] = t->real_ns;
          cpu[d] = t->cpu_ns;
          if (t->real_ns > 1.05 * t->cpu_ns) preempted.push_back(name);
        }
      }
      if (!real[0] && !real[1] && !real[2]) continue;  // filtered out
      const PoolStats& ps = stats.at(std::string(s.name) + "/" + regime_name(r));
      std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %.3g | %.0f%% |\n", s.name,
                  regime_name(r), cell("%.1f", real[0]).c_str(), cell("%.1f", real[1]).c_str(),
                  cell("%.1f", real[2]).c_str(), cell("%.2fx", ratio(real[1], real[0])).c_str(),
                  cell("%.2fx", ratio(real[2], real[0])).c_str(),
                  cell("%.2fx", ratio(cpu[1], cpu[0])).c_str(),
                  cell("%.2fx", ratio(cpu[2], cpu[0])).c_str(), ps.mean_F,
                  100 * ps.small_edge_fraction);
    }
  }
  std::printf(
      "\nTargets: F+grad / F <= 1.25x, F+grad+H / F <= 1.6x (the paper measured 1.3-1.4x and "
      "2.1x).\n");
  if (!preempted.empty()) {
    std::printf(
        "\nWARNING: median real time exceeds CPU time by more than 5%% (the process was "
        "preempted; real-time ratios are unreliable, re-run on a quieter machine) for:\n");
    for (const std::string& name : preempted) std::printf("  %s\n", name.c_str());
  }
}

}  // namespace
}  // namespace luxbound

int main(int argc, char** argv) {
  using namespace luxbound;
  // Defaults first, so that the same flags given on the command line override them.
  std::vector<char*> args{argv[0]};
  char min_time[] = "--benchmark_min_time=0.05";
  char reps[] = "--benchmark_repetitions=9";
  char interleave[] = "--benchmark_enable_random_interleaving=true";
  char aggregates[] = "--benchmark_report_aggregates_only=true";
  args.insert(args.end(), {min_time, reps, interleave, aggregates});
  args.insert(args.end(), argv + 1, argv + argc);
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  std::map<std::string, std::vector<Config>> pools;
  std::map<std::string, PoolStats> stats;
  for (const Shape& s : kShapes) {
    for (Regime r : kRegimes) {
      const std::string key = std::string(s.name) + "/" + regime_name(r);
      pools[key] = make_pool(s.sides, r);
      stats[key] = pool_stats(pools[key]);
    }
  }
  for (const Shape& s : kShapes) {
    for (Regime r : kRegimes) {
      const std::vector<Config>* pool = &pools.at(std::string(s.name) + "/" + regime_name(r));
      for (Derivatives d : kDerivs) {
        benchmark::RegisterBenchmark(bench_name(s, r, d).c_str(), BM_PointFormFactor, pool, d)
            ->Unit(benchmark::kNanosecond);
      }
    }
  }

  CapturingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::fflush(stdout);
  print_summary(reporter, stats);
  benchmark::Shutdown();
  return 0;
}

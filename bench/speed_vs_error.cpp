// Speed against error of luxbound::solve: for a few scenes with reference values, each
// refinement criterion and a sweep of element budgets, the wall time, the work done, the
// largest range the solver reports and the true error of its estimate. A plain program (not
// Google Benchmark): one solve per configuration is seconds long, so repetitions would not fit.
//
//   luxbound-bench-speed-vs-error [--out DIR] [--shared DIR] [--max-seconds S]
//                                 [--budgets N,N,...] [--scenes cornell,demo,hard]
//                                 [--criteria NAME,...] [--no-plot]
//
// Writes DIR/speed_vs_error.md (tables), DIR/speed_vs_error.dat (whitespace columns),
// DIR/speed_vs_error.gp and, when gnuplot is on PATH, DIR/speed_vs_error.png. See README.md.
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bench/stop_names.h"
#include "luxbound/form_factor.h"
#include "luxbound/polygon.h"
#include "luxbound/solve.h"
#include "server/api/scene_conversion.h"
#include "server/api/scene_json.h"

#ifndef LUXBOUND_SHARED_DIR
#define LUXBOUND_SHARED_DIR "../shared"
#endif
#ifndef LUXBOUND_SOURCE_DIR
#define LUXBOUND_SOURCE_DIR "."
#endif
#ifndef LUXBOUND_BUILD_TYPE
#define LUXBOUND_BUILD_TYPE "unknown"
#endif

namespace luxbound {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr double kTargetRelativeWidth = 0.02;

struct CriterionInfo {
  Criterion criterion;
  const char* name;  // the engine/CLI name
  bool guaranteed;
  Scheme scheme = Scheme::kConstant;
  bool opt_in = false;  // run only when --criteria names it
};

// In the order of the brief: the bounding criteria first, then the two baselines; then the
// residual scheme (README, "The residual scheme"), on request.
constexpr CriterionInfo kCriteria[] = {
    {Criterion::kExhaustive, "exhaustive", true},
    {Criterion::kExhaustiveLinear, "linear", true},
    {Criterion::kCertified, "certified", true},
    {Criterion::kSimple, "simple", true},
    {Criterion::kLischinskiSampled, "lischinski", false},
    {Criterion::kHanrahan, "hanrahan", false},
    {Criterion::kExhaustive, "exhaustive-residual", true, Scheme::kResidual, true},
};

// ---------------------------------------------------------------------------------------------
// Scenes and their references.

struct RefValue {
  std::string id;
  double value = 0;      // lux
  double tolerance = 0;  // lux: a value counts as outside only beyond [lower - tol, upper + tol]
};

struct Variant {
  std::string key;    // short id, e.g. "cornell-direct" (the .dat and the plot use it)
  std::string title;  // e.g. "Cornell box, direct only"
  Scene scene;
  std::vector<RefValue> reference;     // empty when reference_from_finest
  bool reference_from_finest = false;  // the estimate of the finest guaranteed run
  std::string reference_note;          // what the reference is, for the table
  // For a point whose reference value falls outside a guaranteed range: the unoccluded direct
  // light there recomputed in long double, when no polygon can occlude a luminaire from it
  // (a second opinion on the reference; empty when it does not apply).
  std::function<std::optional<double>(const std::string& id)> second_opinion = nullptr;
};

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Half a unit in the last place of a value printed with 6 significant digits (%g), as the
// shared reference.csv is: its own rounding.
double csv_rounding(double v) {
  if (v == 0) return 0;
  return 0.5 * std::pow(10.0, std::floor(std::log10(std::fabs(v))) - 5);
}

std::optional<std::map<std::string, std::vector<double>>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::map<std::string, std::vector<double>> out;
  std::string line;
  std::getline(in, line);  // header: point,direct_lux,total_lux,total_uncertainty_lux
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string id, cell;
    std::getline(ss, id, ',');
    std::vector<double> values;
    while (std::getline(ss, cell, ',')) values.push_back(std::stod(cell));
    if (values.size() != 3) return std::nullopt;
    out[id] = values;
  }
  return out;
}

Scene without_reflections(Scene scene) {
  for (Surface& s : scene.surfaces) s.reflectance = 0;
  return scene;
}

std::optional<double> unoccluded_direct_long_double(const Scene& scene, const Vec3& p,
                                                    const Vec3& n);

bool add_cornell(const fs::path& shared, std::vector<Variant>& out) {
  const fs::path dir = shared / "scenes" / "cornell";
  auto proto = api::scene_from_file(dir / "scene.json");
  if (!proto.ok()) {
    std::cerr << "cornell: skipped: " << proto.status() << "\n";
    return false;
  }
  auto scene = api::to_engine_scene(*proto);
  if (!scene.ok()) {
    std::cerr << "cornell: skipped: " << scene.status() << "\n";
    return false;
  }
  auto csv = read_csv(dir / "reference.csv");
  if (!csv || csv->size() != scene->points.size()) {
    std::cerr << "cornell: skipped: " << (dir / "reference.csv")
              << " is missing, malformed or does not match the scene's points\n";
    return false;
  }
  Variant direct{"cornell-direct",
                 "Cornell box, direct only (reflectances 0)",
                 without_reflections(*scene),
                 {},
                 false,
                 "`direct_lux` of ../shared/scenes/cornell/reference.csv (exact; tolerance: its "
                 "stated 0.02%, or its rounding if larger)"};
  Variant total{"cornell-total",
                "Cornell box, with interreflections",
                *scene,
                {},
                false,
                "`total_lux` of ../shared/scenes/cornell/reference.csv (Radiance Monte Carlo; "
                "tolerance: `total_uncertainty_lux`, 0.3% + run spread)"};
  direct.second_opinion = [scene = direct.scene](const std::string& id) -> std::optional<double> {
    for (const CalculationPoint& p : scene.points)
      if (p.id == id) return unoccluded_direct_long_double(scene, p.position, p.normal);
    return std::nullopt;
  };
  for (const CalculationPoint& p : scene->points) {
    auto it = csv->find(p.id);
    if (it == csv->end()) {
      std::cerr << "cornell: skipped: no reference for point " << p.id << "\n";
      return false;
    }
    const std::vector<double>& v = it->second;
    // The reference states its direct values to < 0.02% (../shared/scenes/README.md); a few of
    // them are also rounded one digit short (486.51 for 486.5105).
    direct.reference.push_back({p.id, v[0], std::max(csv_rounding(v[0]), 2e-4 * v[0])});
    total.reference.push_back({p.id, v[1], v[2]});
  }
  out.push_back(std::move(direct));
  out.push_back(std::move(total));
  return true;
}

// Separating-axis test for two convex point sets (strict, with a margin for rounding): true
// when some plane separates them, so they do not meet.
bool separated(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
               const std::vector<Vec3>& axes) {
  double scale = 0;
  for (const Vec3& v : a) scale = std::max(scale, max_abs(v));
  for (const Vec3& v : b) scale = std::max(scale, max_abs(v));
  const double margin = 1e-12 * scale;
  for (const Vec3& raw : axes) {
    const double len = norm(raw);
    if (!(len > 1e-300)) continue;
    const Vec3 axis = raw / len;
    double amin = std::numeric_limits<double>::infinity(), amax = -amin;
    double bmin = amin, bmax = -amin;
    for (const Vec3& v : a) {
      amin = std::min(amin, dot(v, axis));
      amax = std::max(amax, dot(v, axis));
    }
    for (const Vec3& v : b) {
      bmin = std::min(bmin, dot(v, axis));
      bmax = std::max(bmax, dot(v, axis));
    }
    if (amax < bmin - margin || bmax < amin - margin) return true;
  }
  return false;
}

// Whether `occluder` stays clear of every segment from `p` to a point of `source`: it is
// separated from the pyramid conv(p, source), shrunk by 1e-6 of itself towards its apex and
// its base so that polygons touching the source's plane or the point's do not count (they
// cannot hide a part of the source with non-zero form factor).
bool clear_of_pyramid(const Vec3& p, const ConvexPolygon& source, const ConvexPolygon& occluder) {
  constexpr double kShrink = 1e-6;
  Vec3 centroid;
  for (const Vec3& q : source.vertices) centroid += q;
  centroid = centroid / static_cast<double>(source.vertices.size());
  const Vec3 apex = p + (centroid - p) * kShrink;
  std::vector<Vec3> pyramid{apex};
  for (const Vec3& q : source.vertices) pyramid.push_back(q + (p - q) * kShrink);
  std::vector<Vec3> edges_a, edges_b, axes;
  const size_t n = source.vertices.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec3& q0 = pyramid[1 + i];
    const Vec3& q1 = pyramid[1 + (i + 1) % n];
    edges_a.push_back(q1 - q0);
    edges_a.push_back(q0 - apex);
    axes.push_back(cross(q0 - apex, q1 - apex));  // lateral face
  }
  axes.push_back(source.normal);  // base
  const size_t m = occluder.vertices.size();
  for (size_t i = 0; i < m; ++i) {
    const Vec3 e = occluder.vertices[(i + 1) % m] - occluder.vertices[i];
    edges_b.push_back(e);
    axes.push_back(cross(occluder.normal, e));  // the flat polygon's side faces
  }
  axes.push_back(occluder.normal);
  edges_b.push_back(occluder.normal);
  for (const Vec3& ea : edges_a)
    for (const Vec3& eb : edges_b) axes.push_back(cross(ea, eb));
  return separated(pyramid, occluder.vertices, axes);
}

struct DirectSource {
  const ConvexPolygon* polygon;
  double exitance;
};

std::vector<DirectSource> luminaires(const Scene& scene) {
  std::vector<DirectSource> out;
  for (const Surface& s : scene.surfaces) {
    if (s.role != SurfaceRole::kNormal || s.exitance_lm_per_m2 <= 0) continue;
    for (const ConvexPolygon& poly : s.polygons) out.push_back({&poly, s.exitance_lm_per_m2});
  }
  return out;
}

// Exact direct illuminance without occlusion, E = sum M F, with its rounding bound.
std::pair<double, double> exact_direct(const Vec3& p, const Vec3& n,
                                       const std::vector<DirectSource>& sources) {
  double e = 0, err = 0;
  for (const DirectSource& s : sources) {
    const PointFormFactor f = point_form_factor(p, n, *s.polygon, Derivatives::kNone);
    e += s.exitance * f.F;
    err += s.exitance * f.abs_error;
  }
  return {e, err + 4 * std::numeric_limits<double>::epsilon() * e};
}

// The direct illuminance at (p, n), in long double, if no polygon can occlude any luminaire
// from p (clear_of_pyramid); nullopt otherwise.
std::optional<double> unoccluded_direct_long_double(const Scene& scene, const Vec3& p,
                                                    const Vec3& n) {
  using LVec = Vec3T<long double>;
  long double e = 0;
  for (const DirectSource& s : luminaires(scene)) {
    for (const Surface& occ : scene.surfaces) {
      if (occ.role != SurfaceRole::kNormal) continue;
      for (const ConvexPolygon& poly : occ.polygons)
        if (&poly != s.polygon && !clear_of_pyramid(p, *s.polygon, poly)) return std::nullopt;
    }
    std::vector<LVec> vertices;
    for (const Vec3& v : s.polygon->vertices) vertices.emplace_back(v);
    const auto f = point_form_factor<long double>(LVec(p), LVec(n), vertices,
                                                  LVec(s.polygon->normal), Derivatives::kNone);
    e += static_cast<long double>(s.exitance) * f.F;
  }
  return static_cast<double>(e);
}

struct GridPoint {
  std::string id;
  Vec3 position, normal;
};

// The engine's grid points (solve.h: cell centres, row-major, u fastest) with the ids used below.
std::vector<GridPoint> grid_points(const CalculationGrid& g) {
  std::vector<GridPoint> out;
  for (int j = 0; j < g.count_v; ++j) {
    for (int i = 0; i < g.count_u; ++i) {
      const Vec3 p =
          g.origin + g.edge_u * ((i + 0.5) / g.count_u) + g.edge_v * ((j + 0.5) / g.count_v);
      out.push_back({g.id + "[" + std::to_string(i) + "," + std::to_string(j) + "]", p, g.normal});
    }
  }
  return out;
}

// The demo office as it was before its photometric luminaires (scenes/lambertian-office.json:
// four diffuse ceiling panels), kept so that this table's rows stay comparable over time.
bool add_demo(std::vector<Variant>& out) {
  const absl::StatusOr<v1::Scene> file =
      api::scene_from_file(LUXBOUND_SOURCE_DIR "/scenes/lambertian-office.json");
  if (!file.ok()) {
    std::cerr << "demo office: skipped: " << file.status() << "\n";
    return false;
  }
  auto scene = api::to_engine_scene(*file);
  if (!scene.ok()) {
    std::cerr << "demo office: skipped: " << scene.status() << "\n";
    return false;
  }
  Variant direct{"demo-direct",
                 "Demo office, direct only (reflectances 0)",
                 without_reflections(*scene),
                 {},
                 false,
                 "exact direct light computed here: sum of M F(point, luminaire) by "
                 "point_form_factor over the four panels (no occluder between any grid point and "
                 "any panel, checked); tolerance: the kernel's rounding bound"};
  // Every grid point must see every luminaire unoccluded for the reference to be exact: the
  // desk top (0.75 m) is below the work plane (0.8 m) and the panels are above it.
  const std::vector<DirectSource> sources = luminaires(direct.scene);
  for (const CalculationGrid& g : direct.scene.grids) {
    for (const GridPoint& gp : grid_points(g)) {
      for (const DirectSource& s : sources) {
        for (const Surface& occ : direct.scene.surfaces) {
          if (occ.role != SurfaceRole::kNormal) continue;
          for (const ConvexPolygon& poly : occ.polygons) {
            if (&poly == s.polygon) continue;
            if (!clear_of_pyramid(gp.position, *s.polygon, poly)) {
              std::cerr << "demo office: skipped: surface " << occ.id
                        << " may occlude a luminaire from grid point " << gp.id
                        << ", so the direct reference would not be exact\n";
              return false;
            }
          }
        }
      }
      const auto [e, err] = exact_direct(gp.position, gp.normal, sources);
      direct.reference.push_back({gp.id, e, err});
    }
  }
  out.push_back(std::move(direct));
  out.push_back({"demo-total",
                 "Demo office, with interreflections",
                 *scene,
                 {},
                 true,
                 "the estimate of the finest guaranteed run in this table (the narrowest largest "
                 "range)"});
  return true;
}

absl::StatusOr<ConvexPolygon> quad(std::vector<Vec3> v, const char* what) {
  return make_convex_polygon(v, what);
}

bool add_hard_case(std::vector<Variant>& out) {
  // A 1 m x 0.5 m luminaire in the plane x = 0 (y in [0, 1], z in [0, 0.5]) facing +x, its
  // lower edge shared with a black 1 m x 1 m floor (z = 0, x in [0, 1], y in [0, 1]).
  auto light = quad({{0, 0, 0}, {0, 1, 0}, {0, 1, 0.5}, {0, 0, 0.5}}, "luminaire");
  auto floor = quad({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, "floor");
  if (!light.ok() || !floor.ok()) {
    std::cerr << "hard case: skipped: " << (light.ok() ? floor.status() : light.status()) << "\n";
    return false;
  }
  Variant v{"hard-case",
            "Hard case: wall luminaire meeting a black floor",
            {},
            {},
            false,
            "exact direct light computed here: M F(point, luminaire) by point_form_factor (the "
            "floor is black, nothing occludes); tolerance: the kernel's rounding bound"};
  v.scene.name = "wall-luminaire-on-black-floor";
  Surface s_light;
  s_light.id = "luminaire";
  s_light.polygons = {*light};
  s_light.exitance_lm_per_m2 = 1000;
  Surface s_floor;
  s_floor.id = "floor";
  s_floor.polygons = {*floor};
  v.scene.surfaces = {s_light, s_floor};
  const std::vector<DirectSource> sources = luminaires(v.scene);
  for (double d : {1e-3, 1e-2, 0.1, 0.5}) {
    CalculationPoint p{"x=" + fmt("%g", d), {d, 0.5, 0}, {0, 0, 1}};
    const auto [e, err] = exact_direct(p.position, p.normal, sources);
    v.scene.points.push_back(p);
    v.reference.push_back({p.id, e, err});
  }
  out.push_back(std::move(v));
  return true;
}

// ---------------------------------------------------------------------------------------------
// Runs and their metrics.

struct Violation {
  std::string point;
  double lower, upper, reference, tolerance;
};

using bench::stop_name;

struct Run {
  const CriterionInfo* criterion = nullptr;
  int64_t max_elements = 0;
  double wall_s = 0;
  SolveStats stats;
  bool all_met = false;
  std::string stop;                                   // why the solver stopped
  std::vector<std::pair<std::string, Range>> ranges;  // every point and grid cell
  bool is_reference = false;                          // its estimate is the variant's reference
  // Metrics over the reference points.
  double max_width = 0, max_rel_width = 0;
  double max_abs_err = 0, max_rel_err = 0, median_rel_err = 0;
  int outside = 0, count = 0;
  std::vector<Violation> violations;
};

std::vector<std::pair<std::string, Range>> collect(const SolveResult& r) {
  std::vector<std::pair<std::string, Range>> out;
  for (const PointResult& p : r.points) out.push_back({p.id, p.illuminance_lux});
  for (const GridResult& g : r.grids) {
    // Cells in the engine's order (row-major, u fastest); main() names them as grid_points().
    for (const Range& c : g.cells) out.push_back({"", c});
  }
  return out;
}

void compute_metrics(Run& run, const std::vector<RefValue>& reference) {
  std::map<std::string, const RefValue*> by_id;
  for (const RefValue& r : reference) by_id[r.id] = &r;
  std::vector<double> rel_errors;
  run.count = 0;
  for (const auto& [id, range] : run.ranges) {
    auto it = by_id.find(id);
    if (it == by_id.end()) continue;
    const RefValue& ref = *it->second;
    ++run.count;
    const double w = range.width();
    run.max_width = std::max(run.max_width, w);
    run.max_rel_width = std::max(run.max_rel_width, range.upper > 0 ? w / range.upper : 0.0);
    const double err = std::fabs(range.estimate - ref.value);
    run.max_abs_err = std::max(run.max_abs_err, err);
    if (ref.value > 0) rel_errors.push_back(err / ref.value);
    if (ref.value < range.lower - ref.tolerance || ref.value > range.upper + ref.tolerance) {
      ++run.outside;
      run.violations.push_back({id, range.lower, range.upper, ref.value, ref.tolerance});
    }
  }
  std::sort(rel_errors.begin(), rel_errors.end());
  if (!rel_errors.empty()) {
    run.max_rel_err = rel_errors.back();
    const size_t n = rel_errors.size();
    run.median_rel_err =
        n % 2 ? rel_errors[n / 2] : (rel_errors[n / 2 - 1] + rel_errors[n / 2]) / 2;
  }
}

struct Options {
  fs::path out = "bench/results";
  fs::path shared = LUXBOUND_SHARED_DIR;
  double max_seconds = 20;
  std::vector<int64_t> budgets = {1000, 4000, 16000, 64000};
  std::set<std::string> scenes = {"cornell", "demo", "hard"};
  std::set<std::string> criteria;  // empty: all but the opt-in ones
  bool plot = true;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

int usage(const char* argv0, const std::string& problem) {
  if (!problem.empty()) std::cerr << argv0 << ": " << problem << "\n";
  std::cerr << "usage: " << argv0
            << " [--out DIR] [--shared DIR] [--max-seconds S] [--budgets N,N,...]\n"
               "       [--scenes cornell,demo,hard] [--criteria NAME,...] [--no-plot]\n";
  return 2;
}

std::string read_first_line_with(const char* path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) {
      const size_t colon = line.find(':');
      std::string v = colon == std::string::npos ? line : line.substr(colon + 1);
      v.erase(0, v.find_first_not_of(" \t"));
      return v;
    }
  }
  return "";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The first line a shell command prints ("" if none or it fails).
std::string command_output(const std::string& cmd) {
  FILE* f = popen((cmd + " 2>/dev/null").c_str(), "r");
  if (!f) return "";
  char buf[256];
  std::string out;
  if (std::fgets(buf, sizeof buf, f)) out = buf;
  pclose(f);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// Which source was measured: the commit and whether server/engine has uncommitted changes.
// Read-only git (GIT_OPTIONAL_LOCKS=0: not even an index refresh).
// When the running executable was last written, UTC.
std::string binary_built() {
  struct stat st {};
  if (stat("/proc/self/exe", &st) != 0) return "at an unknown time";
  const std::time_t tt = st.st_mtime;
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&tt));
  return buf;
}

std::string source_state() {
  const std::string git = "GIT_OPTIONAL_LOCKS=0 git -C " + shell_quote(LUXBOUND_SOURCE_DIR);
  const std::string head = command_output(git + " rev-parse --short HEAD");
  if (head.empty()) return "unknown (no git)";
  const std::string dirty =
      command_output(git + " status --porcelain --untracked-files=no -- server/engine");
  return "git " + head +
         (dirty.empty() ? ", server/engine clean" : ", with uncommitted changes in server/engine");
}

std::string cell(double v, const char* format = "%.3g") { return fmt(format, v); }

std::string second_opinion_text(const Variant& v, const std::string& point) {
  if (!v.second_opinion) return "-";
  const std::optional<double> e = v.second_opinion(point);
  return e ? fmt("%.12g", *e) + " (unoccluded, long double)" : std::string("- (may be occluded)");
}

}  // namespace
}  // namespace luxbound

int main(int argc, char** argv) {
  using namespace luxbound;
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= argc) return std::nullopt;
      return std::string(argv[++i]);
    };
    if (a == "--no-plot") {
      opt.plot = false;
      continue;
    }
    if (a == "--help" || a == "-h") return usage(argv[0], "");
    const std::optional<std::string> v = value();
    if (!v) return usage(argv[0], a + " needs a value");
    try {
      if (a == "--out") {
        opt.out = *v;
      } else if (a == "--shared") {
        opt.shared = *v;
      } else if (a == "--max-seconds") {
        opt.max_seconds = std::stod(*v);
        if (!(opt.max_seconds > 0)) return usage(argv[0], "--max-seconds must be > 0");
      } else if (a == "--budgets") {
        opt.budgets.clear();
        for (const std::string& b : split(*v)) opt.budgets.push_back(std::stoll(b));
        if (opt.budgets.empty()) return usage(argv[0], "--budgets is empty");
      } else if (a == "--scenes") {
        opt.scenes.clear();
        for (const std::string& s : split(*v)) {
          if (s != "cornell" && s != "demo" && s != "hard")
            return usage(argv[0], "unknown scene " + s);
          opt.scenes.insert(s);
        }
      } else if (a == "--criteria") {
        for (const std::string& c : split(*v)) {
          bool known = false;
          for (const CriterionInfo& ci : kCriteria) known |= c == ci.name;
          if (!known) return usage(argv[0], "unknown criterion " + c);
          opt.criteria.insert(c);
        }
      } else {
        return usage(argv[0], "unknown flag " + a);
      }
    } catch (const std::exception&) {
      return usage(argv[0], "bad value for " + a + ": " + *v);
    }
  }

  const auto t_start = Clock::now();
  const std::string started = utc_now();
  std::vector<Variant> variants;
  if (opt.scenes.count("cornell")) add_cornell(opt.shared, variants);
  if (opt.scenes.count("demo")) add_demo(variants);
  if (opt.scenes.count("hard")) add_hard_case(variants);
  if (variants.empty()) {
    std::cerr << "no scene to run\n";
    return 1;
  }

  // Grid-cell ids, in the engine's order, per variant (collect() leaves them empty).
  std::map<std::string, std::vector<std::string>> cell_ids;
  for (const Variant& v : variants) {
    for (const CalculationGrid& g : v.scene.grids)
      for (const GridPoint& gp : grid_points(g)) cell_ids[v.key].push_back(gp.id);
  }

  std::vector<std::vector<Run>> runs(variants.size());
  for (size_t vi = 0; vi < variants.size(); ++vi) {
    const Variant& var = variants[vi];
    {
      // One untimed solve first, so that the first timed run does not pay for cold caches.
      Targets warm;
      warm.max_relative_width = kTargetRelativeWidth;
      warm.budget.max_elements = *std::min_element(opt.budgets.begin(), opt.budgets.end());
      warm.budget.max_seconds = opt.max_seconds;
      (void)solve(var.scene, warm);
    }
    for (const CriterionInfo& ci : kCriteria) {
      if (opt.criteria.empty() ? ci.opt_in : !opt.criteria.count(ci.name)) continue;
      for (int64_t budget : opt.budgets) {
        Targets t;
        t.max_relative_width = kTargetRelativeWidth;
        t.criterion = ci.criterion;
        t.scheme = ci.scheme;
        t.budget.max_elements = budget;
        t.budget.max_seconds = opt.max_seconds;
        std::cerr << "[" << var.key << "] " << ci.name << " max_elements=" << budget << " ..."
                  << std::flush;
        const auto t0 = Clock::now();
        absl::StatusOr<SolveResult> r = solve(var.scene, t);
        const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
        if (!r.ok()) {
          std::cerr << " failed: " << r.status() << "\n";
          break;
        }
        Run run;
        run.criterion = &ci;
        run.max_elements = budget;
        run.wall_s = wall;
        run.stats = r->stats;
        run.all_met = r->all_targets_met;
        run.ranges = collect(*r);
        size_t cell = 0;
        const std::vector<std::string>& ids = cell_ids[var.key];
        for (auto& [id, range] : run.ranges) {
          if (!id.empty()) continue;
          id = cell < ids.size() ? ids[cell] : "cell" + std::to_string(cell);
          ++cell;
        }
        run.stop = stop_name(r->stats.stop_reason);
        if (wall > opt.max_seconds) run.stop += " (over max_seconds)";
        if (!var.reference_from_finest) compute_metrics(run, var.reference);
        std::cerr << " " << fmt("%.2f", wall) << " s, " << run.stats.elements << " elements, "
                  << run.stats.links << " links, " << run.stats.form_factor_evaluations
                  << " FF evals, stop: " << run.stop;
        if (!var.reference_from_finest) {
          std::cerr << ", widest rel " << fmt("%.3g", run.max_rel_width) << ", max rel err "
                    << fmt("%.3g", run.max_rel_err) << ", outside " << run.outside << "/"
                    << run.count;
        }
        std::cerr << "\n";
        const bool slow = wall > opt.max_seconds;
        const bool done = run.all_met || run.stop.rfind("no split left", 0) == 0;
        runs[vi].push_back(std::move(run));
        if (slow) {
          std::cerr << "[" << var.key << "] " << ci.name << ": run took > " << opt.max_seconds
                    << " s, rest of the sweep skipped\n";
          break;
        }
        if (done) {
          // A larger budget would repeat the same solve.
          std::cerr << "[" << var.key << "] " << ci.name << ": stopped before the budget ("
                    << runs[vi].back().stop << "), rest of the sweep skipped\n";
          break;
        }
      }
    }
    // A reference from the finest guaranteed run: the narrowest largest range.
    if (var.reference_from_finest) {
      Run* best = nullptr;
      for (Run& run : runs[vi]) {
        if (!run.criterion->guaranteed) continue;
        double w = 0;
        for (const auto& [id, range] : run.ranges) w = std::max(w, range.width());
        double best_w = 0;
        if (best)
          for (const auto& [id, range] : best->ranges) best_w = std::max(best_w, range.width());
        if (!best || w < best_w || (w == best_w && run.stats.elements > best->stats.elements))
          best = &run;
      }
      if (best) {
        best->is_reference = true;
        variants[vi].reference.clear();
        for (const auto& [id, range] : best->ranges)
          variants[vi].reference.push_back({id, range.estimate, 0});
        variants[vi].reference_note +=
            std::string(", here ") + best->criterion->name + " at " +
            std::to_string(best->max_elements) +
            " elements, the row marked *reference* (its own error is 0 by construction). A finer "
            "solve, NOT exact: the errors are against it, and *outside* compares with an "
            "estimate, so it is a consistency check, not a validity test; tolerance 0";
        for (Run& run : runs[vi]) compute_metrics(run, variants[vi].reference);
      }
    }
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - t_start).count();

  // Consistency across runs: every guaranteed range contains the exact value, so the guaranteed
  // ranges of one point must all overlap (a check that needs no reference).
  struct Disjoint {
    std::string variant, point, run_a, run_b;
    Range a, b;
  };
  std::vector<Disjoint> disjoint;
  for (size_t vi = 0; vi < variants.size(); ++vi) {
    std::map<std::string, std::pair<const Run*, Range>> low, high;  // highest lower, lowest upper
    for (const Run& run : runs[vi]) {
      if (!run.criterion->guaranteed) continue;
      for (const auto& [id, range] : run.ranges) {
        auto l = low.find(id);
        if (l == low.end() || range.lower > l->second.second.lower) low[id] = {&run, range};
        auto h = high.find(id);
        if (h == high.end() || range.upper < h->second.second.upper) high[id] = {&run, range};
      }
    }
    for (const auto& [id, lo] : low) {
      const auto& hi = high.at(id);
      const double slack = 1e-9 * std::max(1.0, std::fabs(hi.second.upper));
      if (lo.second.lower > hi.second.upper + slack) {
        auto name = [](const Run* r) {
          return std::string(r->criterion->name) + "@" + std::to_string(r->max_elements);
        };
        disjoint.push_back(
            {variants[vi].key, id, name(lo.first), name(hi.first), lo.second, hi.second});
      }
    }
  }

  // ---- Files.
  std::error_code ec;
  fs::create_directories(opt.out, ec);
  if (ec) {
    std::cerr << "cannot create " << opt.out << ": " << ec.message() << "\n";
    return 1;
  }
  const fs::path md_path = opt.out / "speed_vs_error.md";
  const fs::path dat_path = opt.out / "speed_vs_error.dat";
  const fs::path gp_path = opt.out / "speed_vs_error.gp";
  const fs::path png_path = opt.out / "speed_vs_error.png";

  // .dat: one gnuplot data block (index) per variant and criterion, two blank lines apart.
  struct Block {
    size_t variant;
    const CriterionInfo* criterion;
    int index;
  };
  std::vector<Block> blocks;
  {
    std::ofstream dat(dat_path);
    dat << "# luxbound-bench-speed-vs-error, " << started << "\n"
        << "# one block per scene variant and criterion (gnuplot `index`), blocks 2 blank lines "
           "apart\n"
        << "# columns: 1 max_elements  2 wall_s  3 elements  4 links  5 ff_evaluations  "
           "6 max_width_lux  7 max_rel_width  8 max_abs_err_lux  9 max_rel_err  "
           "10 median_rel_err  11 outside_fraction  12 guaranteed(1/0)\n"
        << "# zero errors (the reference run itself) are written as nan (log axes)\n";
    int index = 0;
    for (size_t vi = 0; vi < variants.size(); ++vi) {
      for (const CriterionInfo& ci : kCriteria) {
        std::vector<const Run*> rs;
        for (const Run& run : runs[vi])
          if (run.criterion == &ci) rs.push_back(&run);
        if (rs.empty()) continue;
        dat << "# index " << index << ": " << variants[vi].key << " " << ci.name << "\n";
        for (const Run* r : rs) {
          auto pos = [](double v) { return v > 0 ? fmt("%.6g", v) : std::string("nan"); };
          dat << r->max_elements << " " << fmt("%.6g", r->wall_s) << " " << r->stats.elements << " "
              << r->stats.links << " " << r->stats.form_factor_evaluations << " "
              << fmt("%.6g", r->max_width) << " " << pos(r->max_rel_width) << " "
              << pos(r->max_abs_err) << " " << pos(r->max_rel_err) << " " << pos(r->median_rel_err)
              << " " << fmt("%.6g", r->count ? double(r->outside) / r->count : 0.0) << " "
              << (ci.guaranteed ? 1 : 0) << "\n";
        }
        dat << "\n\n";
        blocks.push_back({vi, &ci, index++});
      }
    }
  }

  // The plot: one panel per scene variant, and a last one for the legend.
  bool png_written = false;
  std::string plot_note;
  {
    std::ofstream gp(gp_path);
    const size_t panels = variants.size() + 1;
    const int cols = panels <= 2 ? static_cast<int>(panels) : (panels <= 4 ? 2 : 3);
    const int rows = static_cast<int>((panels + cols - 1) / cols);
    gp << "# gnuplot script written by luxbound-bench-speed-vs-error; run it in this folder.\n"
       << "set terminal pngcairo size " << 620 * cols << "," << 470 * rows
       << " font 'DejaVu Sans,11'\n"
       << "set output 'speed_vs_error.png'\n"
       << "set datafile missing 'nan'\n"
       << "set logscale xy\n"
       << "set format x '10^{%L}'\nset format y '10^{%L}'\n"
       << "set grid xtics ytics mxtics mytics lc rgb '#dddddd'\n"
       << "set offsets graph 0.03, graph 0.03, 0, 0\n"
       << "set xlabel 'wall time (s)'\n"
       << "set ylabel 'relative width / relative error'\n"
       << "set key off\n"
       << "set multiplot layout " << rows << "," << cols
       << " title \"luxbound solve: largest relative range width (solid) and true max relative "
          "error of the estimate (dashed) against wall time\\nelement budgets ";
    for (size_t k = 0; k < opt.budgets.size(); ++k) gp << (k ? ", " : "") << opt.budgets[k];
    gp << "; at most " << fmt("%g", opt.max_seconds) << " s per run (checked between rounds)"
       << "; target relative width " << kTargetRelativeWidth << "\" font ',13'\n";
    const char* colors[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd",
                            "#ff7f0e", "#8c564b", "#e377c2"};
    static_assert(std::size(colors) == std::size(kCriteria));
    auto color_of = [&](const CriterionInfo* c) {
      for (size_t k = 0; k < std::size(kCriteria); ++k)
        if (&kCriteria[k] == c) return colors[k];
      return colors[0];
    };
    for (size_t vi = 0; vi < variants.size(); ++vi) {
      gp << "set title \"" << variants[vi].title
         << (variants[vi].reference_from_finest ? "\\n(error against the finest run, not exact)"
                                                : "")
         << "\"\n";
      // Degenerate panels say why they are (nearly) empty.
      bool first_round = !runs[vi].empty(), zero_error = !runs[vi].empty();
      for (const Run& r : runs[vi]) {
        first_round &= r.all_met && r.stats.refinement_rounds == 0;
        zero_error &= r.max_rel_err == 0;
      }
      // Relative widths reach 1: keep the top line off the border without a decade of blank.
      double y_max = 0;
      for (const Run& r : runs[vi]) y_max = std::max({y_max, r.max_rel_width, r.max_rel_err});
      if (y_max >= 0.3 && y_max <= 1.2) {
        gp << "set yrange [*:1.6]\n";
      } else {
        gp << "set autoscale y\n";
      }
      std::string note;
      if (first_round) note += "every criterion met the target in round 0";
      if (zero_error)
        note += std::string(note.empty() ? "" : "\\n") +
                "true error 0 at every point (dashed lines not drawable on log axes)";
      if (!note.empty())
        gp << "set label 1 \"" << note << "\" at graph 0.03, graph 0.1 left font ',10'\n";
      std::vector<std::string> parts;
      for (const Block& b : blocks) {
        if (b.variant != vi) continue;
        const std::string lc = std::string("lc rgb '") + color_of(b.criterion) + "'";
        parts.push_back("'speed_vs_error.dat' index " + std::to_string(b.index) +
                        " using 2:7 with linespoints lw 2 pt 7 ps 0.8 " + lc + " dt 1 notitle");
        if (!zero_error) {
          parts.push_back("'' index " + std::to_string(b.index) +
                          " using 2:9 with linespoints lw 1.5 pt 6 ps 0.8 " + lc +
                          " dt (6,4) notitle");
        }
      }
      if (parts.empty()) parts.push_back("NaN notitle");
      gp << "plot ";
      for (size_t k = 0; k < parts.size(); ++k) gp << (k ? ", \\\n     " : "") << parts[k];
      gp << "\n";
      if (!note.empty()) gp << "unset label 1\n";
    }
    // Legend panel.
    gp << "unset title\nunset xlabel\nunset ylabel\nunset border\nunset tics\nunset grid\n"
       << "unset logscale\nunset offsets\nset xrange [0:1]\nset yrange [0:1]\n"
       << "set key center center box spacing 1.4 font ',12'\n"
       << "plot ";
    bool first_entry = true;
    for (size_t k = 0; k < std::size(kCriteria); ++k) {
      bool ran = false;  // the legend names the criteria that were run
      for (const auto& variant_runs : runs)
        for (const Run& r : variant_runs) ran |= r.criterion == &kCriteria[k];
      if (!ran) continue;
      gp << (first_entry ? "" : ", \\\n     ") << "NaN with linespoints lw 2 pt 7 lc rgb '"
         << colors[k] << "' title '" << kCriteria[k].name
         << (kCriteria[k].guaranteed ? " (guaranteed)" : " (baseline, not guaranteed)") << "'";
      first_entry = false;
    }
    gp << ", \\\n     NaN with linespoints lw 2 pt 7 lc rgb 'black' dt 1 title "
          "'solid: largest relative width (upper-lower)/upper'"
       << ", \\\n     NaN with linespoints lw 1.5 pt 6 lc rgb 'black' dt (6,4) title "
          "'dashed: true max relative error of the estimate'"
       << ", \\\n     NaN with lines lc rgb 'white' title "
          "'(coinciding lines: identical results)'\n"
       << "unset multiplot\n";
  }
  if (!opt.plot) {
    plot_note = "plot skipped (--no-plot)";
  } else if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    plot_note =
        "gnuplot is not on PATH: no PNG (install gnuplot-nox, then run `gnuplot "
        "speed_vs_error.gp` in " +
        opt.out.string() + ")";
    std::cerr << plot_note << "\n";
  } else {
    const std::string cmd = "cd " + shell_quote(opt.out.string()) + " && gnuplot speed_vs_error.gp";
    if (std::system(cmd.c_str()) == 0) {
      png_written = true;
    } else {
      plot_note = "gnuplot failed: no PNG";
      std::cerr << plot_note << "\n";
    }
  }

  // The markdown report.
  {
    std::ofstream md(md_path);
    std::string model = read_first_line_with("/proc/cpuinfo", "model name");
    if (model.empty()) model = "unknown CPU";
    std::string load;
    {
      std::ifstream in("/proc/loadavg");
      std::getline(in, load);
    }
    md << "# Speed against error\n\n"
       << "Written by `luxbound-bench-speed-vs-error` (bench/speed_vs_error.cpp); `make bench` "
          "runs it. Do not edit: re-run.\n\n"
       << "- date: " << started << "\n"
       << "- machine: " << std::thread::hardware_concurrency() << " hardware threads (nproc), "
       << model << "\n"
       << "- build: " << LUXBOUND_BUILD_TYPE << ", "
       << "GCC " << __VERSION__ << "\n"
       << "- source at run time: " << source_state() << "; this binary was built " << binary_built()
       << " (`make bench` builds right before it runs)\n"
       << "- load average at the end (/proc/loadavg): " << load << "\n"
       << "- total run time: " << fmt("%.0f", total_s) << " s\n"
       << "- every run: `luxbound::solve` on one thread, target max_relative_width = "
       << kTargetRelativeWidth << ", budget.max_elements swept over {";
    for (size_t k = 0; k < opt.budgets.size(); ++k) md << (k ? ", " : "") << opt.budgets[k];
    md << "}, budget.max_seconds = " << opt.max_seconds
       << "; a criterion's sweep stops after a run longer than max_seconds or one that stopped "
          "before its budget\n\n"
       << "Columns: *budget* is `max_elements`; *time* the wall time of the `solve` call "
          "(steady_clock); *elements*, *links*, *FF evals* from `SolveStats`; *stop* why it "
          "stopped (`SolveStats::stop_reason`: `elements` the element budget, `time` max_seconds, "
          "`links`, `memory`, `target met`, `no "
          "split left`; `over max_seconds` when the call took longer than max_seconds: the "
          "solver checks its budget between rounds only); *max width* the largest `upper - lower` "
          "over the reference points and "
          "*max rel width* the largest `(upper - lower) / upper` (0 where upper = 0); *max err* "
          "and *max rel err* the largest `|estimate - reference|` and `|estimate - reference| / "
          "reference` (reference > 0), *median rel err* its median; *outside* the reference "
          "values outside `[lower - tol, upper + tol]` (tol per scene below). For `lischinski` "
          "and `hanrahan` the ranges are estimates, not bounds (guaranteed = no), so values "
          "outside them are expected.\n\n";
    if (png_written) {
      md << "![speed against error](speed_vs_error.png)\n\n";
    } else {
      md << "(" << plot_note << ")\n\n";
    }
    for (size_t vi = 0; vi < variants.size(); ++vi) {
      const Variant& v = variants[vi];
      size_t n_points = v.reference.size();
      md << "## " << v.title << "\n\n"
         << "Scene `" << v.scene.name << "`, " << v.scene.surfaces.size() << " surfaces, "
         << n_points << " reference points. Reference: " << v.reference_note << ".\n\n"
         << "| criterion | guaranteed | budget | time (s) | elements | links | FF evals | stop | "
            "max width (lx) | max rel width | max err (lx) | max rel err | median rel err | "
            "outside |\n"
         << "|---|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|\n";
      for (const Run& r : runs[vi]) {
        md << "| " << r.criterion->name << (r.is_reference ? " *reference*" : "") << " | "
           << (r.criterion->guaranteed ? "yes" : "no") << " | " << r.max_elements << " | "
           << fmt("%.3f", r.wall_s) << " | " << r.stats.elements << " | " << r.stats.links << " | "
           << r.stats.form_factor_evaluations << " | " << r.stop << " | " << cell(r.max_width)
           << " | " << cell(r.max_rel_width) << " | " << cell(r.max_abs_err) << " | "
           << cell(r.max_rel_err) << " | " << cell(r.median_rel_err) << " | " << r.outside << "/"
           << r.count << " |\n";
      }
      md << "\n";
    }

    // Headline: the fastest run per criterion that reached a largest relative width of 10% / 2%.
    md << "## Time to a guaranteed relative width\n\n"
       << "The shortest wall time among the runs above whose largest relative width over the "
          "reference points is at most 10% and 2% (the budgets are a coarse sweep, so this is "
          "the first budget step that got there, not the exact time). Baselines in italics: "
          "their widths are not guaranteed.\n\n"
       << "| scene | ";
    std::vector<const CriterionInfo*> shown;
    for (const CriterionInfo& ci : kCriteria)
      if (opt.criteria.empty() ? !ci.opt_in : opt.criteria.count(ci.name) > 0) shown.push_back(&ci);
    for (const CriterionInfo* ci : shown) md << ci->name << " 10% | " << ci->name << " 2% | ";
    md << "\n|---|";
    for (size_t k = 0; k < shown.size(); ++k) md << "---:|---:|";
    md << "\n";
    for (size_t vi = 0; vi < variants.size(); ++vi) {
      md << "| " << variants[vi].key << " | ";
      for (const CriterionInfo* ci : shown) {
        for (double goal : {0.1, 0.02}) {
          std::optional<std::pair<double, int64_t>> best;
          for (const Run& r : runs[vi]) {
            if (r.criterion != ci || r.count == 0 || r.max_rel_width > goal) continue;
            if (!best || r.wall_s < best->first) best = {{r.wall_s, r.stats.elements}};
          }
          std::string text =
              best ? fmt("%.3g s", best->first) + " (" + std::to_string(best->second) + " el.)"
                   : "not reached";
          if (!ci->guaranteed) text = "*" + text + "*";
          md << text << " | ";
        }
      }
      md << "\n";
    }
    md << "\n";

    // Validity.
    md << "## Validity\n\n";
    // One row per point and range; the runs that gave it are listed together.
    struct Group {
      size_t variant;
      Violation v;
      std::vector<std::string> runs;
    };
    std::vector<Group> groups;
    for (size_t vi = 0; vi < variants.size(); ++vi) {
      for (const Run& r : runs[vi]) {
        if (!r.criterion->guaranteed) continue;
        for (const Violation& x : r.violations) {
          auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
            return g.variant == vi && g.v.point == x.point && g.v.lower == x.lower &&
                   g.v.upper == x.upper;
          });
          const std::string name =
              std::string(r.criterion->name) + "@" + std::to_string(r.max_elements);
          if (it == groups.end()) {
            groups.push_back({vi, x, {name}});
          } else {
            it->runs.push_back(name);
          }
        }
      }
    }
    const bool any_bad = !groups.empty();
    if (any_bad) {
      md << "Reference values outside a **guaranteed** range (a bug, unless the reference itself "
            "is off). *second opinion*: where no polygon can occlude the luminaire from the "
            "point, its direct light recomputed here in long double; when that lies inside the "
            "range, the reference is what is off.\n\n"
         << "| scene | point | runs (criterion@budget) | lower (lx) | upper (lx) | reference (lx) "
            "| tolerance (lx) | outside by (lx) | second opinion (lx) |\n"
            "|---|---|---|---:|---:|---:|---:|---:|---|\n";
      for (const Group& g : groups) {
        const Violation& x = g.v;
        const double by = x.reference < x.lower ? x.lower - x.reference : x.reference - x.upper;
        std::string list;
        for (const std::string& name : g.runs) list += (list.empty() ? "" : ", ") + name;
        std::string second = "-";
        if (variants[g.variant].second_opinion) {
          const std::optional<double> e = variants[g.variant].second_opinion(x.point);
          second =
              !e ? std::string("- (may be occluded)")
                 : fmt("%.12g", *e) + (*e >= x.lower && *e <= x.upper ? " (inside the range)"
                                                                      : " (OUTSIDE the range)");
        }
        md << "| " << variants[g.variant].key << " | " << x.point << " | " << list << " | "
           << fmt("%.12g", x.lower) << " | " << fmt("%.12g", x.upper) << " | "
           << fmt("%.12g", x.reference) << " | " << fmt("%.3g", x.tolerance) << " | "
           << fmt("%.3g", by) << " | " << second << " |\n";
      }
    }
    if (!any_bad) {
      md << "No reference value lies outside a guaranteed range (beyond the stated tolerance) "
            "in any run.";
      bool finest = false;
      for (const Variant& v : variants) finest |= v.reference_from_finest;
      if (finest)
        md << " For the variants whose reference is the finest run's estimate that is a "
              "consistency check, not a validity test.";
      md << "\n\n";
    } else {
      md << "\n";
    }
    if (disjoint.empty()) {
      md << "Consistency: at every point, the guaranteed ranges of all runs of a scene variant "
            "overlap (they must: each contains the exact value).\n";
    } else {
      md << "Guaranteed ranges of the same point that do not overlap (a bug: both cannot "
            "contain the exact value):\n\n| scene | point | run A | range A (lx) | run B | "
            "range B (lx) |\n|---|---|---|---|---|---|\n";
      for (const Disjoint& d : disjoint) {
        md << "| " << d.variant << " | " << d.point << " | " << d.run_a << " | ["
           << fmt("%.9g", d.a.lower) << ", " << fmt("%.9g", d.a.upper) << "] | " << d.run_b
           << " | [" << fmt("%.9g", d.b.lower) << ", " << fmt("%.9g", d.b.upper) << "] |\n";
      }
    }
    if (!opt.plot || !png_written) md << "\n" << plot_note << "\n";
  }

  // Violations also go to stderr, where they cannot be missed.
  for (size_t vi = 0; vi < variants.size(); ++vi) {
    for (const Run& r : runs[vi]) {
      if (!r.criterion->guaranteed) continue;
      for (const Violation& x : r.violations) {
        std::cerr << "OUTSIDE A GUARANTEED RANGE: " << variants[vi].key << " " << r.criterion->name
                  << "@" << r.max_elements << " " << x.point << ": [" << fmt("%.12g", x.lower)
                  << ", " << fmt("%.12g", x.upper) << "] reference " << fmt("%.9g", x.reference)
                  << " (tol " << fmt("%.3g", x.tolerance)
                  << "), second opinion: " << second_opinion_text(variants[vi], x.point) << "\n";
      }
    }
  }
  for (const Disjoint& d : disjoint) {
    std::cerr << "DISJOINT GUARANTEED RANGES: " << d.variant << " " << d.point << ": " << d.run_a
              << " [" << d.a.lower << ", " << d.a.upper << "] vs " << d.run_b << " [" << d.b.lower
              << ", " << d.b.upper << "]\n";
  }
  std::cerr << "wrote " << md_path.string() << ", " << dat_path.string()
            << (png_written ? ", " + png_path.string() : std::string()) << " in "
            << fmt("%.0f", total_s) << " s\n";
  return 0;
}

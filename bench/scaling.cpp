// How the solver scales with the number of polygons (issue 14): furnished offices of growing
// size (bench/furnished_office.h), each solved in a child process of its own so that its peak
// memory is its own. Reports the time to the first complete guaranteed answer (the end of the
// initial linking and the first bound iterations), the work-plane widths when the budget ends,
// links, shaft tests (box and polygon tests), peak memory and why the solve stopped. The solver
// runs with its defaults (cluster linking, deferred visibility), at each --cluster-shares
// (SolveOptions::cluster_initial_share) and with --max-link-candidates; with
// --compare-up-to K, sizes up to K also run the solvers before them, alternating: the occluder
// BVH alone (no clusters, every link resolved when made) and every occluder tested per initial
// link. Sizes in --meshed-sizes also run with a meshed ball of S^2 - 2 S triangles in each desk
// cell (S = --mesh-segments, default 14; --write-scene after --meshed-sizes writes that scene,
// --write-obj the same as OBJ + MTL, without its grid).
//
//   luxbound-bench-scaling [--sizes 1,2,4,6] [--max-seconds S] [--threads N]
//                          [--compare-up-to K] [--cluster-shares S,S,...]
//                          [--max-link-candidates N] [--meshed-sizes K,...]
//                          [--mesh-segments S] [--out DIR] [--write-scene K FILE]
//                          [--write-obj K FILE.obj]
//
// Writes DIR/scaling.md (default bench/results), DIR/scaling.dat and DIR/scaling.gp (the worst
// work-plane relative width after each round against time) and, with gnuplot on PATH,
// DIR/scaling.png. A plain program: one solve is seconds long.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/furnished_office.h"
#include "bench/scene_obj.h"
#include "bench/stop_names.h"
#include "luxbound/solve.h"
#include "server/api/json_stream.h"
#include "server/api/scene_conversion.h"

namespace luxbound {
namespace {

using Clock = std::chrono::steady_clock;

// The solver as it is, or as it was before clusters and deferred visibility (the occluder BVH
// alone, session 7), or before the BVH (every occluder per initial link).
enum class Mode { kDefault, kBvhOnly, kEveryOccluder };

struct Row {
  int cells = 0;
  Mode mode = Mode::kDefault;
  double share = 0;       // SolveOptions::cluster_initial_share, in the default mode
  int mesh_segments = 0;  // bench::furnished_office's meshed objects
  int64_t polygons = 0, grid_points = 0;
  double first_answer_s = 0, total_s = 0, worst = 0, median = 0;
  int64_t first_links = 0;  // links when the first answer came
  int64_t links = 0, shaft_tests = 0, peak_bytes = 0;
  std::string stop;
  std::vector<std::pair<double, double>> series;  // (seconds, worst relative width) per round
};

// One solve, in this process: what the row needs.
int max_link_candidates = SolveOptions{}.max_link_candidates;  // every mode

Row measure(int cells, Mode mode, double share, int mesh_segments, double max_seconds,
            int threads) {
  Row row;
  row.cells = cells;
  row.mode = mode;
  row.share = share;
  row.mesh_segments = mesh_segments;
  const v1::Scene proto = bench::furnished_office(cells, mesh_segments);
  auto scene = api::to_engine_scene(proto);
  if (!scene.ok()) {
    std::cerr << scene.status() << "\n";
    std::exit(1);
  }
  for (const Surface& s : scene->surfaces) row.polygons += static_cast<int64_t>(s.polygons.size());
  Targets targets;
  targets.max_relative_width = 0.1;
  targets.budget.max_seconds = max_seconds;
  // Time and memory (the default 4 GiB) decide, not the link and element counts.
  targets.budget.max_links = 50'000'000;
  targets.budget.max_elements = 10'000'000;
  SolveOptions options;
  options.threads = threads;
  if (mode == Mode::kDefault) {
    options.cluster_initial_share = share;
    options.max_link_candidates = max_link_candidates;
  } else {
    options.cluster_linking = false;
    options.max_link_candidates = -1;
    options.test_every_occluder = mode == Mode::kEveryOccluder;
  }
  const auto start = Clock::now();
  options.on_progress = [&](const Progress& p) {
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    if (row.first_answer_s == 0) {
      row.first_answer_s = t;
      row.first_links = p.links;
    }
    row.series.push_back({t, p.worst_relative_width});
  };
  auto result = solve(*scene, targets, options);
  row.total_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (!result.ok()) {
    std::cerr << result.status() << "\n";
    std::exit(1);
  }
  std::vector<double> relative;
  for (const GridResult& g : result->grids) {
    for (const Range& c : g.cells)
      relative.push_back(c.upper > 0 ? c.width() / c.upper : (c.width() > 0 ? 1 : 0));
  }
  std::sort(relative.begin(), relative.end());
  row.grid_points = static_cast<int64_t>(relative.size());
  if (!relative.empty()) {
    row.worst = relative.back();
    row.median = relative[relative.size() / 2];
  }
  row.links = result->stats.links;
  row.shaft_tests = result->stats.shaft_tests;
  row.peak_bytes = result->stats.peak_memory_bytes;
  row.stop = bench::stop_name(result->stats.stop_reason);
  return row;
}

// measure() in a child process (its own peak memory), the row back through a pipe.
Row measure_in_child(int cells, Mode mode, double share, int mesh_segments, double max_seconds,
                     int threads) {
  int fd[2];
  if (pipe(fd) != 0) std::exit(1);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const Row r = measure(cells, mode, share, mesh_segments, max_seconds, threads);
    std::ostringstream out;
    out.precision(17);
    out << r.polygons << ' ' << r.grid_points << ' ' << r.first_answer_s << ' ' << r.total_s << ' '
        << r.worst << ' ' << r.median << ' ' << r.links << ' ' << r.shaft_tests << ' '
        << r.peak_bytes << ' ' << r.first_links << ' ' << r.series.size();
    for (const auto& [t, w] : r.series) out << ' ' << t << ' ' << w;
    out << ' ' << r.stop << '\n';
    const std::string s = out.str();
    if (write(fd[1], s.data(), s.size()) != static_cast<ssize_t>(s.size())) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  char buf[512];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) text.append(buf, n);
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  Row r;
  r.cells = cells;
  r.mode = mode;
  r.share = share;
  r.mesh_segments = mesh_segments;
  std::istringstream in(text);
  in >> r.polygons >> r.grid_points >> r.first_answer_s >> r.total_s >> r.worst >> r.median >>
      r.links >> r.shaft_tests >> r.peak_bytes >> r.first_links;
  size_t rounds = 0;
  in >> rounds;
  for (size_t k = 0; k < rounds && in; ++k) {
    double t = 0, w = 0;
    in >> t >> w;
    r.series.push_back({t, w});
  }
  std::getline(in >> std::ws, r.stop);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) r.stop = "failed";
  return r;
}

std::string mode_name(const Row& r) {
  if (r.mesh_segments > 0) return "clusters, meshed balls";
  if (r.mode == Mode::kBvhOnly) return "BVH only";
  if (r.mode == Mode::kEveryOccluder) return "every one";
  if (r.share == SolveOptions{}.cluster_initial_share) return "clusters";
  char name[64];
  std::snprintf(name, sizeof name, "clusters (share %g)", r.share);
  return name;
}

template <typename T>
std::vector<T> parse_list(const std::string& s) {
  std::vector<T> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::atof(item.c_str()));
  return out;
}

int run(int argc, char** argv) {
  std::vector<int> sizes{1, 2, 4, 6};
  double max_seconds = 60;
  int threads = 2, compare_up_to = 0;
  std::vector<double> shares{SolveOptions{}.cluster_initial_share};
  std::vector<int> meshed_sizes;  // also solved with a meshed ball per cell
  int mesh_segments = 14;         // 23 x 23 cells: 88 872 triangles, 99 987 polygons in all
  std::string out_dir = "bench/results";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--sizes") {
      sizes = parse_list<int>(next());
    } else if (a == "--max-seconds") {
      max_seconds = std::atof(next().c_str());
    } else if (a == "--threads") {
      threads = std::atoi(next().c_str());
    } else if (a == "--compare-up-to") {
      compare_up_to = std::atoi(next().c_str());
    } else if (a == "--meshed-sizes") {
      meshed_sizes = parse_list<int>(next());
    } else if (a == "--mesh-segments") {
      mesh_segments = std::atoi(next().c_str());
    } else if (a == "--max-link-candidates") {
      max_link_candidates = std::atoi(next().c_str());
    } else if (a == "--cluster-shares") {
      shares = parse_list<double>(next());
    } else if (a == "--out") {
      out_dir = next();
    } else if (a == "--write-scene" || a == "--write-obj") {
      const int k = std::atoi(next().c_str());
      const std::string file = next();
      const v1::Scene office = bench::furnished_office(k, meshed_sizes.empty() ? 0 : mesh_segments);
      if (a == "--write-obj") return bench::write_scene_obj(office, file) ? 0 : 1;
      std::ofstream out(file);
      return api::write_message_json(office, out).ok() && out ? 0 : 1;
    } else {
      std::cerr << "usage: luxbound-bench-scaling [--sizes K,K,...] [--max-seconds S] "
                   "[--threads N] [--compare-up-to K] "
                   "[--cluster-shares S,S,...] [--max-link-candidates N] [--meshed-sizes K,...] "
                   "[--mesh-segments S] [--out DIR] [--write-scene K FILE] "
                   "[--write-obj K FILE.obj]\n";
      return 2;
    }
  }
  std::vector<Row> rows;
  for (int k : sizes) {
    // Modes alternate per size: the solver at each initial share, and up to --compare-up-to
    // the BVH alone and every occluder.
    auto one = [&](Mode mode, double share, int mesh = 0) {
      const Row r = measure_in_child(k, mode, share, mesh, max_seconds, threads);
      std::fprintf(stderr, "%dx%d %s: %lld polygons, first answer %.2f s, worst %.1f%%, %s\n", k, k,
                   mode_name(r).c_str(), static_cast<long long>(r.polygons), r.first_answer_s,
                   100 * r.worst, r.stop.c_str());
      rows.push_back(r);
    };
    for (double share : shares) one(Mode::kDefault, share);
    if (k <= compare_up_to) {
      one(Mode::kBvhOnly, 0);
      one(Mode::kEveryOccluder, 0);
    }
    if (std::count(meshed_sizes.begin(), meshed_sizes.end(), k))
      one(Mode::kDefault, shares.front(), mesh_segments);
  }
  std::ostringstream md;
  md << "| cells | polygons | grid points | occluders | first answer s | links then | end s | "
        "worst | median | links | shaft tests | peak MiB | stop |\n|---:|---:|---:|---|---:|---:|"
        "---:|---:|---:|---:|---:|---:|---|\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line,
                  "| %dx%d | %lld | %lld | %s | %.2f | %lld | %.1f | %.1f%% | %.1f%% | %lld | %lld "
                  "| %lld | %s |\n",
                  r.cells, r.cells, static_cast<long long>(r.polygons),
                  static_cast<long long>(r.grid_points), mode_name(r).c_str(), r.first_answer_s,
                  static_cast<long long>(r.first_links), r.total_s, 100 * r.worst, 100 * r.median,
                  static_cast<long long>(r.links), static_cast<long long>(r.shaft_tests),
                  static_cast<long long>(r.peak_bytes >> 20), r.stop.c_str());
    md << line;
  }
  std::cout << md.str();
  std::filesystem::create_directories(out_dir);
  std::ofstream(out_dir + "/scaling.md") << md.str();
  // Worst work-plane relative width against time, one gnuplot block per solve.
  std::ofstream dat(out_dir + "/scaling.dat");
  dat << "# seconds worst_relative_width, one block per size and occluder mode (index)\n";
  std::ofstream gp(out_dir + "/scaling.gp");
  gp << "# gnuplot script written by luxbound-bench-scaling; run it in this folder.\n"
        "set terminal pngcairo size 1200,700 font 'DejaVu Sans,11'\nset output 'scaling.png'\n"
        "set logscale x\nset xlabel 'seconds (2 threads)'\n"
        "set ylabel 'worst work-plane width / upper bound'\nset yrange [0:1.05]\n"
        "set key outside right\nset title 'Furnished offices: worst relative width against "
        "time'\nplot ";
  for (size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    dat << "# " << r.polygons << " polygons, " << mode_name(r) << "\n";
    for (const auto& [t, w] : r.series) dat << t << ' ' << w << '\n';
    dat << "\n\n";
    gp << (k ? ", \\\n     " : "") << "'scaling.dat' index " << k << " with linespoints "
       << (r.mode == Mode::kDefault   ? "dt 1"
           : r.mode == Mode::kBvhOnly ? "dt 3"
                                      : "dt 2")
       << " title '" << r.polygons << " polygons"
       << (r.mode == Mode::kDefault ? "" : ", " + mode_name(r)) << "'";
  }
  gp << "\n";
  dat.close();
  gp.close();
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    const std::string cmd = "cd '" + out_dir + "' && gnuplot scaling.gp";
    if (std::system(cmd.c_str()) != 0) std::cerr << "gnuplot failed\n";
  } else {
    std::cerr << "gnuplot not found: no scaling.png\n";
  }
  return 0;
}

}  // namespace
}  // namespace luxbound

int main(int argc, char** argv) { return luxbound::run(argc, argv); }

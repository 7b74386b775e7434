// `luxbound solve`: reads or builds a scene, solves it in-process with the engine, prints a
// summary and optionally writes the result JSON.
#pragma once

#include <algorithm>
#include <ostream>
#include <string>
#include <thread>

#include "client/exit_codes.h"
#include "client/scene_source.h"
#include "client/target_flags.h"

namespace CLI {
class App;
}  // namespace CLI

namespace luxbound::client {

struct SolveCommandOptions {
  SceneSource scene;            // the scene file, or the demo
  std::string dump_scene_path;  // if set: write the scene as JSON there and do not solve
  TargetOptions targets;        // targets and budget
  // SolveOptions.threads: oneTBB threads for the solve; by default the machine's cores.
  int threads = std::max(1u, std::thread::hardware_concurrency());
  bool no_clusters = false;  // SolveOptions.cluster_linking off: for side-by-side comparisons
  std::string out_path;  // if set: write the luxbound.v1.SolveResult JSON there
};

// Adds the `solve` sub-command and its flags to `app`; parsing fills `options`, which must
// outlive the parse.
CLI::App* add_solve_subcommand(CLI::App& app, SolveCommandOptions& options);

// Runs the command: the summary goes to `out`; progress (one line per refinement round) and
// errors go to `err`. An invalid scene prints "luxbound: invalid scene: <source>" and then one
// "  field: reason" line per violation. Returns one of the exit codes of exit_codes.h. Every
// target, point, grid and surface of the scene is asked for; with the demo the summary ends
// with the EN 12464-1 office verdict for the work plane.
int run_solve_command(const SolveCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace luxbound::client

// End-to-end tests of the service commands of `luxbound` (submit, watch, result, cancel,
// delete, list, map, health) against a real luxbound-server on loopback: each test starts its own
// server (one worker, one thread) with a fresh data directory and runs the built binaries.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_run.h"
#include "luxbound/v1/scene.pb.h"
#include "render/decode_image.h"
#include "service/server_process.h"
#include "service/temp_dir.h"

namespace luxbound::client {
namespace {

using ::luxbound::service::testing::ServerProcess;
using ::luxbound::service::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;

constexpr const char* kLuxbound = LUXBOUND_PATH;
constexpr const char* kServer = LUXBOUND_SERVER_PATH;

// A 0.5 m lamp 2 m over a 2 m floor, a point and a 5 x 5 grid: a few refinement rounds and a
// few milliseconds to a relative width of 0.5.
constexpr const char* kSmallScene = R"({
  "name": "small",
  "surfaces": [
    {"id": "floor", "reflectance": 0.3, "polygons": [{"vertices": [
      {"x": 0, "y": 0, "z": 0}, {"x": 2, "y": 0, "z": 0}, {"x": 2, "y": 2, "z": 0},
      {"x": 0, "y": 2, "z": 0}]}]},
    {"id": "lamp", "exitance_lm_per_m2": 10000, "polygons": [{"vertices": [
      {"x": 0.75, "y": 0.75, "z": 2}, {"x": 0.75, "y": 1.25, "z": 2},
      {"x": 1.25, "y": 1.25, "z": 2}, {"x": 1.25, "y": 0.75, "z": 2}]}]}
  ],
  "points": [{"id": "p", "position": {"x": 1, "y": 1, "z": 0.5},
              "normal": {"x": 0, "y": 0, "z": 1}}],
  "grids": [{"id": "g", "origin": {"x": 0, "y": 0, "z": 0.8}, "edge_u": {"x": 2, "y": 0, "z": 0},
             "edge_v": {"x": 0, "y": 2, "z": 0}, "count_u": 5, "count_v": 5,
             "normal": {"x": 0, "y": 0, "z": 1}}]
})";

using testing::read_file;
using testing::RunResult;
using testing::write_file;

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

int count_lines_starting_with(const std::string& text, const std::string& prefix) {
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

// luxbound with `args` as a child process, stdout and stderr in files; started at once,
// waited for by wait() (or killed by the destructor).
class LuxboundProcess {
 public:
  LuxboundProcess(const std::vector<std::string>& args, const std::string& out_path,
                  const std::string& err_path)
      : out_path_(out_path), err_path_(err_path) {
    pid_ = fork();
    if (pid_ == 0) {
      const int in = open("/dev/null", O_RDONLY);
      const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(in, STDIN_FILENO);
      dup2(out, STDOUT_FILENO);
      dup2(err, STDERR_FILENO);
      std::vector<char*> argv{const_cast<char*>(kLuxbound)};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(kLuxbound, argv.data());
      _exit(127);
    }
  }
  ~LuxboundProcess() {
    if (pid_ > 0 && !done_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  LuxboundProcess(const LuxboundProcess&) = delete;
  LuxboundProcess& operator=(const LuxboundProcess&) = delete;

  std::string err_so_far() const { return read_file(err_path_); }

  RunResult wait() {
    RunResult run;
    int status = 0;
    if (pid_ > 0 && waitpid(pid_, &status, 0) == pid_ && WIFEXITED(status)) {
      run.exit_code = WEXITSTATUS(status);
    }
    done_ = true;
    run.out = read_file(out_path_);
    run.err = read_file(err_path_);
    return run;
  }

 private:
  std::string out_path_, err_path_;
  pid_t pid_ = -1;
  bool done_ = false;
};

class ServiceCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = ServerProcess::start(
        kServer,
        {"--listen", "127.0.0.1:0", "--data-dir", dir_.str() + "/data", "--workers", "1",
         "--threads-per-job", "1", "--shutdown-grace-seconds", "0"},
        dir_.str() + "/server.log");
    ASSERT_NE(server_, nullptr) << read_file(dir_.str() + "/server.log");
    scene_path_ = path("small.json");
    write_file(scene_path_, kSmallScene);
  }

  std::string path(const std::string& name) const { return dir_.str() + "/" + name; }
  const std::string& address() const { return server_->address(); }

  // Runs luxbound with `args` and --server of this test's server (unless `with_server` is
  // false) and waits for it.
  RunResult run(std::vector<std::string> args, bool with_server = true) {
    if (with_server) {
      args.push_back("--server");
      args.push_back(address());
    }
    const int n = runs_++;
    return LuxboundProcess(args, path("out" + std::to_string(n)), path("err" + std::to_string(n)))
        .wait();
  }

  std::unique_ptr<LuxboundProcess> start(std::vector<std::string> args) {
    args.push_back("--server");
    args.push_back(address());
    const int n = runs_++;
    return std::make_unique<LuxboundProcess>(args, path("out" + std::to_string(n)),
                                             path("err" + std::to_string(n)));
  }

  // Submits the small scene (relative width 0.5) and returns the job name ("" on failure).
  std::string submit_small(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"submit", scene_path_, "--target-relative", "0.5"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return first_line(r.out);
  }

  TempDir dir_;
  std::unique_ptr<ServerProcess> server_;
  std::string scene_path_;
  int runs_ = 0;
};

v1::SolveResult parse_result(const std::string& json) {
  v1::SolveResult result;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(json, &result).ok()) << json;
  return result;
}

// Timing and the process's peak memory differ between runs and processes; nothing else may.
void clear_run_dependent_stats(v1::SolveResult* result) {
  result->mutable_stats()->clear_seconds_total();
  result->mutable_stats()->clear_seconds_refine();
  result->mutable_stats()->clear_seconds_iterate();
  result->mutable_stats()->clear_peak_memory_bytes();
}

TEST_F(ServiceCliTest, HealthIsServingAndTheAddressCanComeFromTheEnvironment) {
  RunResult r = run({"health"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "SERVING\n");

  setenv("LUXBOUND_SERVER", address().c_str(), 1);
  r = run({"health"}, /*with_server=*/false);
  unsetenv("LUXBOUND_SERVER");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "SERVING\n");
}

TEST_F(ServiceCliTest, AnUnreachableServerIsAnErrorNamingItsAddress) {
  for (std::vector<std::string> args :
       {std::vector<std::string>{"health"}, {"list"}, {"watch", "jobs/0123456789abcdef"}}) {
    args.insert(args.end(), {"--server", "127.0.0.1:1"});
    const RunResult r = run(args, /*with_server=*/false);
    EXPECT_EQ(r.exit_code, 1) << args[0];
    EXPECT_THAT(r.err, HasSubstr("luxbound: cannot reach the server at 127.0.0.1:1: ")) << args[0];
  }
}

TEST_F(ServiceCliTest, SubmitWaitThenResultEqualsTheLocalSolve) {
  const RunResult submitted = run({"submit", scene_path_, "--target-relative", "0.5", "--wait"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string job = first_line(submitted.out);
  EXPECT_THAT(job, MatchesRegex("jobs/[0-9a-f]{16}"));
  EXPECT_THAT(submitted.out, HasSubstr("\n" + job + " SUCCEEDED in "));

  const std::string local_path = path("local.json");
  const RunResult local =
      run({"solve", scene_path_, "--target-relative", "0.5", "--out", local_path}, false);
  ASSERT_EQ(local.exit_code, 0) << local.err;
  const RunResult json = run({"result", job, "--format", "json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  v1::SolveResult from_server = parse_result(json.out);
  v1::SolveResult from_solve = parse_result(read_file(local_path));
  EXPECT_GT(from_server.stats().seconds_total(), 0);
  clear_run_dependent_stats(&from_server);
  clear_run_dependent_stats(&from_solve);
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(from_server, from_solve))
      << json.out;
  EXPECT_EQ(from_server.grids(0).cells_size(), 25);

  const RunResult table = run({"result", job});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("scene \"small\": results for 2 surfaces, 1 grid (25 points)"));
  EXPECT_THAT(table.out, HasSubstr("surfaces (illuminance in lx):"));
  EXPECT_THAT(table.out, HasSubstr("  floor "));
  EXPECT_THAT(table.out, HasSubstr("  g: E_min "));
  EXPECT_THAT(table.out, HasSubstr("worst point: "));
  EXPECT_THAT(table.out, HasSubstr("targets (width / upper <= 0.5): all met"));
  EXPECT_THAT(table.out, Not(HasSubstr("EN 12464-1")));  // the scene names no requirements

  const RunResult csv = run({"result", job, "--format", "csv"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(first_line(csv.out), "kind,id,cell,quantity,lower,estimate,upper,target_met");
  EXPECT_EQ(count_lines_starting_with(csv.out, "point,p,,illuminance_lux,"), 1);
  EXPECT_EQ(count_lines_starting_with(csv.out, "grid_cell,g,"), 25);
  EXPECT_EQ(count_lines_starting_with(csv.out, "grid,g,,"), 4);
  EXPECT_EQ(count_lines_starting_with(csv.out, "surface,floor,,"), 4);
  EXPECT_EQ(count_lines_starting_with(csv.out, "surface,lamp,,"), 4);
}

TEST_F(ServiceCliTest, WatchShowsProgressBeforeTheEndAndCancelStopsALongJob) {
  // The demo office against a target it cannot meet keeps the only worker busy, so the small
  // job waits QUEUED behind it until the long one is cancelled.
  const RunResult long_job =
      run({"submit", "--demo", "--target-relative", "0.0001", "--max-seconds", "60"});
  ASSERT_EQ(long_job.exit_code, 0) << long_job.err;
  const std::string blocker = first_line(long_job.out);
  const std::string job = submit_small();

  std::unique_ptr<LuxboundProcess> watch = start({"watch", job});
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (watch->err_so_far().find("QUEUED") == std::string::npos &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_THAT(watch->err_so_far(), HasSubstr("QUEUED: waiting for a worker\n"));

  const RunResult early = run({"result", blocker});
  EXPECT_EQ(early.exit_code, 1);
  EXPECT_THAT(early.err, HasSubstr("is RUNNING"));
  const RunResult busy = run({"delete", blocker});
  EXPECT_EQ(busy.exit_code, 1);
  EXPECT_THAT(busy.err, HasSubstr("cancel it"));

  const RunResult cancelled = run({"cancel", blocker});
  EXPECT_EQ(cancelled.exit_code, 0) << cancelled.err;
  EXPECT_THAT(cancelled.out, HasSubstr(blocker));

  const RunResult watched_blocker = run({"watch", blocker});
  EXPECT_EQ(watched_blocker.exit_code, 1);
  EXPECT_THAT(watched_blocker.out, HasSubstr(blocker + " CANCELLED"));

  const RunResult watched = watch->wait();
  EXPECT_EQ(watched.exit_code, 0) << watched.err;
  EXPECT_THAT(watched.out, HasSubstr(job + " SUCCEEDED"));
  // At least the QUEUED snapshot came before the terminal event.
  EXPECT_GE(count_lines_starting_with(watched.err, "QUEUED") +
                count_lines_starting_with(watched.err, "RUNNING"),
            1);

  const RunResult again = run({"cancel", job});  // SUCCEEDED: FAILED_PRECONDITION
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.err, HasSubstr("luxbound: cannot cancel " + job + ": "));
}

TEST_F(ServiceCliTest, ResubmittingWithTheSameRequestIdReturnsTheSameJob) {
  const std::string first = submit_small({"--request-id", "cli-test-1"});
  EXPECT_THAT(first, MatchesRegex("jobs/[0-9a-f]{16}"));
  EXPECT_EQ(submit_small({"--request-id", "cli-test-1"}), first);
  EXPECT_NE(submit_small({"--request-id", "cli-test-2"}), first);

  const RunResult changed =
      run({"submit", scene_path_, "--target-relative", "0.25", "--request-id", "cli-test-1"});
  EXPECT_EQ(changed.exit_code, 1);
  EXPECT_THAT(changed.err, HasSubstr("with a different scene or targets"));
  EXPECT_EQ(changed.out, "");
}

TEST_F(ServiceCliTest, AnInvalidSceneIsRejectedWithItsFieldViolations) {
  std::string bad = kSmallScene;
  bad.replace(bad.find("\"reflectance\": 0.3"), 18, "\"reflectance\": 1.2");
  bad.replace(bad.find("\"count_u\": 5"), 12, "\"count_u\": 0");
  const std::string bad_path = path("bad.json");
  write_file(bad_path, bad);
  const RunResult r = run({"submit", bad_path, "--wait"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("luxbound: invalid scene: " + bad_path));
  EXPECT_THAT(r.err, HasSubstr("\n  scene.surfaces[0].reflectance: 1.2 is outside [0, 1)\n"));
  EXPECT_THAT(r.err, HasSubstr("\n  scene.grids[0].count_u: "));

  const RunResult bad_id = run({"submit", scene_path_, "--request-id", "has space"});
  EXPECT_EQ(bad_id.exit_code, 2);
  EXPECT_THAT(bad_id.err, HasSubstr("\n  --request-id: "));

  const RunResult list = run({"list"});
  EXPECT_EQ(list.exit_code, 0) << list.err;
  EXPECT_THAT(list.out, Not(HasSubstr("jobs/")));  // nothing was queued
}

TEST_F(ServiceCliTest, ListShowsTheJobsAndDeleteRemovesThem) {
  const std::string a = submit_small({"--wait"});
  const std::string b = submit_small({"--wait"});

  RunResult list = run({"list"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_THAT(list.out, MatchesRegex("JOB +STATE +CREATED +PROGRESS +SCENE\n"
                                     "jobs/[0-9a-f]{16} +SUCCEEDED .* small\n"
                                     "jobs/[0-9a-f]{16} +SUCCEEDED .* small\n"));
  EXPECT_LT(list.out.find(a), list.out.find(b));  // oldest first

  list = run({"list", "--state", "queued", "--state", "running"});
  EXPECT_THAT(list.out, Not(HasSubstr("jobs/")));
  list = run({"list", "--page-size", "1"});
  EXPECT_THAT(list.out, HasSubstr(a));
  EXPECT_THAT(list.out, Not(HasSubstr(b)));
  EXPECT_THAT(list.err, HasSubstr("--all"));
  list = run({"list", "--page-size", "1", "--all", "--state", "SUCCEEDED"});
  EXPECT_THAT(list.out, HasSubstr(a));
  EXPECT_THAT(list.out, HasSubstr(b));

  const RunResult deleted = run({"delete", a});
  EXPECT_EQ(deleted.exit_code, 0) << deleted.err;
  EXPECT_EQ(deleted.out, "deleted " + a + "\n");
  const RunResult gone = run({"result", a});
  EXPECT_EQ(gone.exit_code, 1);
  EXPECT_THAT(gone.err, HasSubstr(a + " not found"));
  list = run({"list"});
  EXPECT_THAT(list.out, Not(HasSubstr(a)));
  EXPECT_THAT(list.out, HasSubstr(b));
}

// A scene name is the submitter's free text: `list` must not let it forge a row or send an
// escape sequence to the terminal of whoever lists the jobs, nor the server's text log.
TEST_F(ServiceCliTest, ListEscapesControlCharactersInSceneNames) {
  std::string scene = kSmallScene;
  const std::string plain = R"("name": "small")";
  scene.replace(scene.find(plain), plain.size(),
                R"("name": "small\njobs/0000000000000000 SUCCEEDED forged\u001b[2J")");
  write_file(path("evil.json"), scene);
  const RunResult submitted =
      run({"submit", path("evil.json"), "--target-relative", "0.5", "--wait"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const RunResult list = run({"list"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_THAT(list.out, MatchesRegex("JOB +STATE +CREATED +PROGRESS +SCENE\n"
                                     "jobs/[0-9a-f]{16} +SUCCEEDED .* small\\\\njobs/0+ "
                                     "SUCCEEDED forged\\\\x1b\\[2J\n"));
  // The server's log holds no scene contents at all (issue 16), so no name can forge a line.
  const std::string log = read_file(dir_.str() + "/server.log");
  EXPECT_THAT(log, HasSubstr("queued: 2 surfaces"));
  EXPECT_THAT(log, Not(HasSubstr("forged")));
  EXPECT_THAT(log, Not(HasSubstr("\x1b")));
}

TEST_F(ServiceCliTest, DemoResultTableEndsWithTheLuminairesAndTheVerdict) {
  // An element budget instead of time: a few refinement rounds, about a second.
  const RunResult submitted = run({"submit", "--demo", "--max-elements", "2000", "--wait"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const RunResult table = run({"result", first_line(submitted.out), "--format", "table"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("scene \"demo-office\""));
  EXPECT_THAT(table.out, HasSubstr("  desk_top "));
  EXPECT_THAT(table.out, HasSubstr("  workplane: E_min "));
  // The server's result carries the lighting report: the luminaires as read and the verdict.
  EXPECT_THAT(table.out, HasSubstr("  panel_1    POINT  4000 "));
  EXPECT_THAT(table.out, HasSubstr("EN 12464-1:2021 on maintained values: "));
  EXPECT_THAT(table.out, HasSubstr("\n  task E_avg "));
  EXPECT_THAT(table.out, HasSubstr("(band_south, band_north, band_west, band_east), needs >= 300 "
                                   "lx: "));
  // The stop reason came through the server, the job store and GetResult.
  EXPECT_THAT(table.out, HasSubstr("NOT all met: the element budget ran out (--max-elements)"));
}

TEST_F(ServiceCliTest, BadNamesAndCommandLinesAreInvalidInput) {
  RunResult r = run({"result", "jobs/zz"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("\n  name: "));
  r = run({"watch", "jobs/0123456789abcdef"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("jobs/0123456789abcdef not found"));
  for (const std::vector<std::string>& args : {
           std::vector<std::string>{"submit"},
           {"submit", "--demo", "--target-relative", "0"},
           {"submit", "--demo", "--criterion", "bogus"},
           {"submit", "--demo", scene_path_},
           {"result", "jobs/0123456789abcdef", "--format", "xml"},
           {"list", "--state", "bogus"},
           {"list", "--page-size", "0"},
           {"watch"},
       }) {
    r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << "\n" << r.err;
  }
  const RunResult list = run({"list"});
  EXPECT_THAT(list.out, Not(HasSubstr("jobs/")));
}

TEST_F(ServiceCliTest, MapWritesAPngOfAGridAndRefusesBadFlags) {
  const std::string job = submit_small({"--wait"});
  const std::string png = path("grid.png");
  RunResult r = run({"map", job, "--grid", "g", "--isolux", "auto", "--out", png});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("wrote " + png));
  const auto image = luxbound::render::testing::decode_image(read_file(png), "x.png");
  EXPECT_GE(image.spec.width, 1000);  // the default map width plus the legend
  EXPECT_EQ(image.spec.nchannels, 3);

  r = run({"map", job, "--grid", "nope", "--out", png});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("\n  view.grid_id: "));
  for (const std::vector<std::string>& args : {
           std::vector<std::string>{"map", job, "--grid", "g"},
           {"map", job, "--grid", "g", "--quantity", "bogus", "--out", png},
           {"map", job, "--grid", "g", "--surface", "floor", "--out", png},
           {"map", job, "--out", png},
           {"map", job, "--grid", "g", "--out", path("x.tiff")},
           {"map", job, "--camera", "1,2:3,4,5", "--out", png},
       }) {
    r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args[2] << "\n" << r.err;
  }
}

// A result over the server's message limit (GetResult alone could never return it) comes
// through `luxbound result`, which streams it (StreamResult).
TEST_F(ServiceCliTest, AResultOverTheServersMessageLimitIsFetched) {
  server_ = ServerProcess::start(
      kServer,
      {"--listen", "127.0.0.1:0", "--data-dir", dir_.str() + "/data-small-messages", "--workers",
       "1", "--threads-per-job", "2", "--max-message-bytes", "4194304"},
      dir_.str() + "/server-small-messages.log");
  ASSERT_NE(server_, nullptr);
  std::string scene = kSmallScene;
  const std::string counts = "\"count_u\": 5, \"count_v\": 5";
  scene.replace(scene.find(counts), counts.size(), "\"count_u\": 400, \"count_v\": 400");
  const std::string big_grid = path("big-grid.json");
  write_file(big_grid, scene);
  const RunResult submitted = run({"submit", big_grid, "--target-relative", "0.5", "--wait"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string job = first_line(submitted.out);

  const RunResult json = run({"result", job, "--format", "json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_GT(json.out.size(), size_t{4} << 20);
  const v1::SolveResult result = parse_result(json.out);
  ASSERT_EQ(result.grids_size(), 1);
  EXPECT_EQ(result.grids(0).cells_size(), 400 * 400);
}

}  // namespace
}  // namespace luxbound::client

// End-to-end tests of `luxbound solve`: run the built binary and check its exit status, its
// summary on stdout, its messages on stderr and the result JSON it writes.
#include <gmock/gmock.h>
#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include "cli_run.h"
#include "luxbound/v1/scene.pb.h"
#include "server/api/demo_scene.h"
#include "server/api/scene_json.h"

namespace luxbound::client {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kBinary = LUXBOUND_PATH;
const std::string kCornell = LUXBOUND_SHARED_DIR "/scenes/cornell/scene.json";

using testing::read_file;
using testing::RunResult;
using testing::write_file;

std::string temp_path(const std::string& name) { return testing::temp_path("luxbound_cli", name); }

RunResult run_luxbound(const std::vector<std::string>& args) {
  return testing::run_binary(kBinary, args, "luxbound_cli");
}

TEST(LuxboundSolve, DemoPrintsTheWorkPlaneAndAVerdictAndWritesTheResult) {
  const std::string result_path = temp_path("demo_result.json");
  const RunResult run =
      run_luxbound({"solve", "--demo", "--max-elements", "20000", "--out", result_path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("workplane (12 x 7 points): E_min "));
  EXPECT_THAT(run.out, HasSubstr("floor"));
  EXPECT_THAT(run.out, HasSubstr("worst point: grid "));
  EXPECT_THAT(run.out, HasSubstr("  panel_6    POINT  4000 "));  // the flux override
  EXPECT_THAT(run.out, HasSubstr("maintained values: the luminaires' light is scaled by the "
                                 "maintenance factor 0.8"));
  EXPECT_THAT(run.out, AnyOf(HasSubstr("EN 12464-1:2021 on maintained values: PASS guaranteed"),
                             HasSubstr("EN 12464-1:2021 on maintained values: FAIL guaranteed"),
                             HasSubstr("EN 12464-1:2021 on maintained values: UNDECIDED")));
  for (const char* check : {"task E_avg ", "task U0 ", "surrounding E_avg ", "surrounding U0 ",
                            "walls E_avg ", "walls U0 ", "ceiling E_avg ", "ceiling U0 "}) {
    EXPECT_THAT(run.out, HasSubstr(std::string("\n  ") + check)) << check;
  }
  EXPECT_THAT(run.err, HasSubstr("round 0: "));
  EXPECT_THAT(run.err, HasSubstr("of outputs meet the target"));

  v1::SolveResult result;
  google::protobuf::util::JsonParseOptions strict;
  strict.ignore_unknown_fields = false;
  ASSERT_TRUE(
      google::protobuf::util::JsonStringToMessage(read_file(result_path), &result, strict).ok());
  std::remove(result_path.c_str());
  // The task area and the four strips of its surrounding band; the report in the JSON too.
  ASSERT_EQ(result.grids_size(), 5);
  EXPECT_EQ(result.luminaires_size(), 6);
  EXPECT_EQ(result.maintenance_factor(), 0.8);
  EXPECT_EQ(result.verdict().checks_size(), 8);
  const v1::GridResult& grid = result.grids(0);
  EXPECT_EQ(grid.id(), "workplane");
  ASSERT_EQ(grid.cells_size(), 84);
  for (int k = 0; k < grid.cells_size(); ++k) {
    const v1::Range& cell = grid.cells(k);
    EXPECT_LE(cell.lower(), cell.estimate()) << "cell " << k;
    EXPECT_LE(cell.estimate(), cell.upper()) << "cell " << k;
    EXPECT_GT(cell.upper(), 0) << "cell " << k;
  }
  EXPECT_LE(grid.e_avg_lux().lower(), grid.e_avg_lux().upper());
  EXPECT_EQ(result.surfaces_size(), 8);  // every surface is reported
  EXPECT_GT(result.stats().elements(), 0);
}

TEST(LuxboundSolve, DumpSceneWritesTheDemoSceneWithoutSolving) {
  const std::string scene_path = temp_path("demo_scene.json");
  const RunResult run = run_luxbound({"solve", "--demo", "--dump-scene", scene_path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, Not(HasSubstr("round 0")));
  const absl::StatusOr<v1::Scene> scene = api::scene_from_file(scene_path);
  std::remove(scene_path.c_str());
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(*scene, api::demo_office_scene()));
}

TEST(LuxboundSolve, SolvesTheCornellReferenceScene) {
  const RunResult run = run_luxbound({"solve", kCornell, "--max-elements", "2000"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("scene \"cornell-box-grey\""));
  EXPECT_THAT(run.out, HasSubstr("73 calculation points"));
  EXPECT_THAT(run.out, HasSubstr("worst point: point "));
  EXPECT_THAT(run.out, Not(HasSubstr("EN 12464-1")));  // the scene names no requirements
}

// --no-clusters links sources one by one: other links (the engine's tests check both ways'
// ranges against references).
TEST(LuxboundSolve, NoClustersLinksSourcesOneByOne) {
  const RunResult with = run_luxbound({"solve", kCornell, "--max-elements", "2000"});
  const RunResult without =
      run_luxbound({"solve", kCornell, "--max-elements", "2000", "--no-clusters"});
  ASSERT_EQ(with.exit_code, 0) << with.err;
  ASSERT_EQ(without.exit_code, 0) << without.err;
  auto links = [](const std::string& out) {
    const size_t end = out.find(" links,");
    return out.substr(out.rfind(' ', end - 1) + 1, end - out.rfind(' ', end - 1) - 1);
  };
  EXPECT_NE(links(with.out), links(without.out));
  EXPECT_THAT(without.out, HasSubstr("ranges are guaranteed"));
}

TEST(LuxboundSolve, SaysWhichBudgetEndedTheSolve) {
  const RunResult links = run_luxbound({"solve", kCornell, "--max-links", "20000"});
  ASSERT_EQ(links.exit_code, 0) << links.err;
  EXPECT_THAT(links.out, HasSubstr("NOT all met: the link budget ran out (--max-links)"));
  const RunResult memory = run_luxbound({"solve", kCornell, "--max-memory-mib", "1"});
  ASSERT_EQ(memory.exit_code, 0) << memory.err;
  EXPECT_THAT(memory.out, HasSubstr("NOT all met: the memory budget ran out (--max-memory-mib)"));
}

TEST(LuxboundSolve, BaselineCriterionSaysItsRangesAreEstimates) {
  const RunResult run =
      run_luxbound({"solve", "--demo", "--criterion", "hanrahan", "--max-elements", "2000"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("ranges are ESTIMATES, not guaranteed"));
  EXPECT_THAT(run.out, HasSubstr("(estimated: baseline criterion, not guaranteed)"));
}

TEST(LuxboundSolve, InvalidSceneNamesEachFieldAndExitsWithTwo) {
  const std::string scene_path = temp_path("invalid_scene.json");
  write_file(scene_path, R"({"name": "bad", "surfaces": [
    {"id": "floor", "reflectance": 1.2,
     "polygons": [{"vertices": [{}, {"x": 1}, {"x": 1, "y": 1}, {"y": 1}]}]},
    {"id": "arrow", "reflectance": 0.5,
     "polygons": [{"vertices": [{"z": 1}, {"x": 2, "z": 1}, {"x": 1, "y": 0.2, "z": 1},
                                {"x": 1, "y": 2, "z": 1}]}]}]})");
  const RunResult run = run_luxbound({"solve", scene_path});
  std::remove(scene_path.c_str());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("luxbound: invalid scene: " + scene_path + "\n"));
  EXPECT_THAT(run.err, HasSubstr("\n  surfaces[0].reflectance: 1.2 is outside [0, 1)\n"));
  EXPECT_THAT(run.err, HasSubstr("\n  surfaces[1].polygons[0]: vertex"));
  EXPECT_THAT(run.err, HasSubstr("reflex"));
  EXPECT_EQ(run.out, "");
}

TEST(LuxboundSolve, ManyProblemsPrintTheFirstFiftyThenACount) {
  const std::string scene_path = temp_path("many_problems.json");
  std::string json = R"({"surfaces": [)";
  for (int i = 0; i < 300; ++i) {
    absl::StrAppend(&json, i == 0 ? "" : ",", R"({"id": "s)", i, R"(", "reflectance": 2,
        "polygons": [{"vertices": [{}, {"x": 1}, {"x": 1, "y": 1}]}]})");
  }
  write_file(scene_path, json + "]}");
  const RunResult run = run_luxbound({"solve", scene_path});
  std::remove(scene_path.c_str());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("\n  surfaces[49].reflectance: 2 is outside [0, 1)\n"
                                 "  and 250 more problems not listed\n"));
  EXPECT_THAT(run.err, Not(HasSubstr("surfaces[50]")));
}

// Names and ids are the scene author's free text: the summary prints their control
// characters escaped, never as escape sequences for the terminal.
TEST(LuxboundSolve, SummaryEscapesControlCharactersInNamesAndIds) {
  const std::string scene_path = temp_path("escapes.json");
  write_file(scene_path, R"({"name": "a\u001b[2Jb", "surfaces": [
    {"id": "floor\nforged", "reflectance": 0.3,
     "polygons": [{"vertices": [{}, {"x": 2}, {"x": 2, "y": 2}, {"y": 2}]}]},
    {"id": "lamp", "exitance_lm_per_m2": 1000,
     "polygons": [{"vertices": [{"x": 0.5, "y": 0.5, "z": 2}, {"x": 0.5, "y": 1.5, "z": 2},
                                {"x": 1.5, "y": 1.5, "z": 2}, {"x": 1.5, "y": 0.5, "z": 2}]}]}]})");
  const RunResult run = run_luxbound({"solve", scene_path, "--target-relative", "0.9"});
  std::remove(scene_path.c_str());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("scene \"a\\x1b[2Jb\""));
  EXPECT_THAT(run.out, HasSubstr("floor\\nforged"));
  EXPECT_THAT(run.out, Not(HasSubstr("\x1b")));
  EXPECT_THAT(run.out, Not(HasSubstr("floor\nforged")));
}

TEST(LuxboundSolve, MalformedSceneFileIsInvalidInput) {
  const std::string scene_path = temp_path("malformed_scene.json");
  write_file(scene_path, R"({"surfaces": [{"id": "floor", "bogus": 1}]})");
  const RunResult run = run_luxbound({"solve", scene_path});
  std::remove(scene_path.c_str());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("luxbound: invalid scene: " + scene_path + ": "));
  EXPECT_THAT(run.err, HasSubstr("bogus"));
}

TEST(LuxboundSolve, MissingSceneFileIsAnErrorNamingThePath) {
  const std::string missing = temp_path("no_such_scene.json");
  const RunResult run = run_luxbound({"solve", missing});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("luxbound: " + missing + ": cannot open"));
  EXPECT_THAT(run.err, HasSubstr("No such file or directory"));
}

TEST(LuxboundSolve, UnwritableResultFileIsAnError) {
  const RunResult run = run_luxbound({"solve", kCornell, "--max-elements", "100", "--out",
                                      temp_path("no_such_dir") + "/result.json"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("result.json: cannot write"));
}

TEST(LuxboundSolve, BadCommandLinesExitWithTwo) {
  for (std::initializer_list<std::string> args : {
           std::initializer_list<std::string>{"solve"},
           {"solve", "--demo", "--target-relative", "0"},
           {"solve", "--demo", "--target-relative", "1.5"},
           {"solve", "--demo", "--target-width-lux", "-1"},
           {"solve", "--demo", "--criterion", "bogus"},
           {"solve", "--demo", "--threads", "0"},
           {"solve", "--demo", "--max-seconds", "0"},
           {"solve", "--demo", "--max-links", "0"},
           {"solve", "--demo", "--max-memory-mib", "-5"},
           {"solve", "--demo", kCornell},
           {"solve", kCornell, "--dump-scene", "x.json"},
           {"frobnicate"},
       }) {
    const RunResult run = run_luxbound(args);
    std::string joined;
    for (const std::string& a : args) joined += a + " ";
    EXPECT_EQ(run.exit_code, 2) << joined << "\n" << run.err;
    EXPECT_THAT(run.err, Not(HasSubstr("round 0"))) << joined;
  }
}

TEST(LuxboundSolve, HelpDescribesTheFlags) {
  const RunResult run = run_luxbound({"solve", "--help"});
  EXPECT_EQ(run.exit_code, 0);
  for (const char* flag :
       {"--target-width-lux", "--target-relative", "--criterion", "--threads", "--max-seconds",
        "--max-elements", "--max-links", "--max-memory-mib", "--out", "--demo", "--dump-scene",
        "--no-clusters"}) {
    EXPECT_THAT(run.out, HasSubstr(flag));
  }
  EXPECT_THAT(run.out, HasSubstr("the same for any count"));
}

}  // namespace
}  // namespace luxbound::client

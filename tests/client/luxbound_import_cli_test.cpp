// End-to-end tests of `luxbound import`: run the built binary on OBJ files, check its exit
// status and messages, and solve the scene it writes with `luxbound solve`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "cli_run.h"
#include "luxbound/v1/scene.pb.h"
#include "server/api/scene_json.h"

namespace luxbound::client {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kBinary = LUXBOUND_PATH;
const std::string kOfficeBox = LUXBOUND_SOURCE_DIR "/scenes/office-box.obj";

using testing::read_file;
using testing::RunResult;

std::string temp_path(const std::string& name) {
  return testing::temp_path("luxbound_import_cli", name);
}

RunResult run_luxbound(const std::vector<std::string>& args) {
  return testing::run_binary(kBinary, args, "luxbound_import_cli");
}

TEST(LuxboundImport, ImportedSceneSolves) {
  const std::string scene_path = temp_path("office-box.json");
  const RunResult import = run_luxbound({"import", kOfficeBox, "--out", scene_path});
  ASSERT_EQ(import.exit_code, 0) << import.err;
  EXPECT_THAT(import.err,
              HasSubstr("luxbound: imported " + kOfficeBox + ": 10 surfaces (1 emitting)"));
  EXPECT_THAT(import.err, Not(HasSubstr("warning")));
  EXPECT_EQ(import.out, "");

  const RunResult solve = run_luxbound({"solve", scene_path, "--max-elements", "500"});
  std::remove(scene_path.c_str());
  ASSERT_EQ(solve.exit_code, 0) << solve.err;
  EXPECT_THAT(solve.out, HasSubstr("scene \"office-box\": 10 surfaces"));
  EXPECT_THAT(solve.out, HasSubstr("desk/wood "));
  EXPECT_THAT(solve.out, HasSubstr("ranges are guaranteed"));
}

TEST(LuxboundImport, WritesTheSceneToStdoutWithoutOut) {
  const RunResult run =
      run_luxbound({"import", kOfficeBox, "--scale-exitance", "500", "--unit-scale", "0.5"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const absl::StatusOr<v1::Scene> scene = api::scene_from_json(run.out);
  ASSERT_TRUE(scene.ok()) << scene.status();
  ASSERT_EQ(scene->surfaces_size(), 10);
  EXPECT_EQ(scene->surfaces(7).id(), "panels");
  EXPECT_EQ(scene->surfaces(7).exitance_lm_per_m2(), 5000);
  EXPECT_EQ(scene->surfaces(0).polygons(0).vertices(1).x(), 2.5);  // 5 units of 0.5 m
}

TEST(LuxboundImport, WarningsGoToStderr) {
  const std::string obj = temp_path("no_mtl.obj");
  std::ofstream(obj) << "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 0 0\n"
                        "g floor\nf 1 2 3\nf 1 2 4\n";
  const RunResult run = run_luxbound({"import", obj, "--out", temp_path("no_mtl.json")});
  std::remove(obj.c_str());
  std::remove(temp_path("no_mtl.json").c_str());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("luxbound: warning: surface \"floor\" has no material"));
  EXPECT_THAT(run.err, HasSubstr("luxbound: warning: skipped degenerate face \"f 1 2 4\""));
  EXPECT_THAT(run.err, HasSubstr("(0 triangulated, 1 degenerate skipped)"));
}

TEST(LuxboundImport, WarningsShowControlCharactersOfNamesEscaped) {
  const std::string obj = temp_path("escapes.obj");
  std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 0 0\n"
                        "g evil\x1b[2Jname\nf 1 2 3\nf 1 2 4\n";
  const RunResult run = run_luxbound({"import", obj, "--out", temp_path("escapes.json")});
  std::remove(obj.c_str());
  std::remove(temp_path("escapes.json").c_str());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("skipped degenerate face \"f 1 2 4\" of \"evil\\x1b[2Jname\""));
  EXPECT_THAT(run.err, Not(HasSubstr("\x1b")));
}

TEST(LuxboundImport, ErrorsExitWithOneOrTwo) {
  const RunResult missing = run_luxbound({"import", temp_path("missing.obj")});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.err, HasSubstr("missing.obj: cannot open: No such file or directory"));

  const std::string bad = temp_path("bad.obj");
  std::ofstream(bad) << "v 0 0 0\nf 0 1 2\n";
  const RunResult parse = run_luxbound({"import", bad});
  std::remove(bad.c_str());
  EXPECT_EQ(parse.exit_code, 2);
  EXPECT_THAT(parse.err, HasSubstr("luxbound: invalid OBJ file: " + bad + ": "));
  EXPECT_EQ(parse.out, "");

  const RunResult unwritable =
      run_luxbound({"import", kOfficeBox, "--out", temp_path("no_such_dir") + "/scene.json"});
  EXPECT_EQ(unwritable.exit_code, 1);
  EXPECT_THAT(unwritable.err, HasSubstr("scene.json: cannot write"));

  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"import"},
           {"import", kOfficeBox, "--unit-scale", "0"},
           {"import", kOfficeBox, "--unit-scale", "inf"},
           {"import", kOfficeBox, "--scale-exitance", "-1"},
           {"import", kOfficeBox, "--bogus"},
       }) {
    const RunResult run = run_luxbound(args);
    EXPECT_EQ(run.exit_code, 2) << args.back() << "\n" << run.err;
    EXPECT_EQ(run.out, "") << args.back();
  }
}

TEST(LuxboundImport, HelpDescribesTheFlags) {
  const RunResult run = run_luxbound({"import", "--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.out, HasSubstr("--scale-exitance"));
  EXPECT_THAT(run.out, HasSubstr("--unit-scale"));
  EXPECT_THAT(run.out, HasSubstr("=1000"));
}

}  // namespace
}  // namespace luxbound::client

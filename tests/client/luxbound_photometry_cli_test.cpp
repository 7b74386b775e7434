// `luxbound solve` on scenes with photometric luminaires: the files named by the scene are
// read relative to it and inlined, their summary printed, and a bad file is refused with the
// luminaire's field path and the file's line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "cli_run.h"

namespace luxbound::client {
namespace {

using ::testing::HasSubstr;
using testing::RunResult;

const std::string kOffice = LUXBOUND_SOURCE_DIR "/scenes/photometric-office.json";

RunResult run_luxbound(const std::vector<std::string>& args) {
  return testing::run_binary(LUXBOUND_PATH, args, "photometry_cli");
}

TEST(LuxboundSolvePhotometry, SolvesTheShippedPhotometricOffice) {
  const RunResult run = run_luxbound({"solve", kOffice, "--max-elements", "3000"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("maintenance factor 0.8"));
  // The panel file is absolute photometry; its flux is the bilinear model's integral.
  EXPECT_THAT(run.out, HasSubstr("panel_1"));
  EXPECT_THAT(run.out, HasSubstr("downlight_desk  POINT  1630"));
  EXPECT_THAT(run.out, HasSubstr("ranges are guaranteed"));
}

TEST(LuxboundSolvePhotometry, MissingAndMalformedFilesNameTheLuminaire) {
  const std::string dir = testing::temp_path("photometry_cli", "scene");
  const std::string scene = dir + ".json";
  testing::write_file(scene, R"({"luminaires": [{"id": "a", "ies_file": "nowhere.ies",
                                "position": {"z": 2}}]})");
  RunResult run = run_luxbound({"solve", scene});
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_THAT(run.err, HasSubstr("luminaires[0].ies_file: cannot read \"nowhere.ies\""));
  const std::string ies = dir + "_bad.ies";
  testing::write_file(ies, "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 1\n0 45\n0\n1 2 3\n");
  const std::string name = ies.substr(ies.find_last_of('/') + 1);
  testing::write_file(scene, R"({"luminaires": [{"id": "a", "position": {"z": 2}, "ies_file": ")" +
                                 name + R"("}]})");
  run = run_luxbound({"solve", scene});
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_THAT(run.err, HasSubstr("luminaires[0].ies: line 5: expected 3 vertical angles, found 2"));
  std::remove(scene.c_str());
  std::remove(ies.c_str());
}

}  // namespace
}  // namespace luxbound::client

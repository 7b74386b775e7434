// The kill -9 fault run (kill_restart_faults.h), short: a few kills at random moments while
// clients submit, then 0 lost, 0 duplicated, every result equal to the undisturbed solve, and
// a SIGTERM that drains within the grace. luxbound-fault-run runs the long version.
#include "service/kill_restart_faults.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/temp_dir.h"

namespace luxbound::service {
namespace {

TEST(KillRestartFaults, NoAcknowledgedJobIsLostDuplicatedOrChanged) {
  testing::TempDir dir;
  testing::FaultRunOptions options;
  options.server_binary = LUXBOUND_SERVER_PATH;
  options.dir = dir.str();
  options.kills = 5;
  options.seed = 18;
  const testing::FaultRunReport report = testing::run_kill_restart_faults(options);
  testing::print_fault_report(options, report);
  EXPECT_THAT(report.problems, ::testing::IsEmpty());
  EXPECT_EQ(report.kills, 5);
  EXPECT_GT(report.acknowledged, 0);
  EXPECT_EQ(report.lost, 0);
  EXPECT_EQ(report.duplicated, 0);
  EXPECT_EQ(report.wrong_result, 0);
  EXPECT_EQ(report.sigterm_exit_code, 0);
  // The grace, plus one refinement round and gRPC's own stop (kRpcShutdownGrace).
  EXPECT_LT(report.sigterm_exit_s, options.shutdown_grace_s + 10);
}

}  // namespace
}  // namespace luxbound::service

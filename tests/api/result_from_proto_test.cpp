// from_proto_result: a result from the server reads back as the engine's result it came from.
#include "server/api/result_from_proto.h"

#include <gtest/gtest.h>

#include "sample_result.h"
#include "server/api/result_conversion.h"

namespace luxbound::api {
namespace {

void expect_same(const Range& got, const Range& want) {
  EXPECT_EQ(got.lower, want.lower);
  EXPECT_EQ(got.upper, want.upper);
  EXPECT_EQ(got.estimate, want.estimate);
}

TEST(FromProtoResult, UndoesToProtoResult) {
  const SolveResult in = testing::sample_result();
  const SolveResult out = from_proto_result(to_proto_result(in));
  ASSERT_EQ(out.points.size(), in.points.size());
  for (size_t i = 0; i < in.points.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(out.points[i].id, in.points[i].id);
    expect_same(out.points[i].illuminance_lux, in.points[i].illuminance_lux);
    EXPECT_EQ(out.points[i].target_met, in.points[i].target_met);
    EXPECT_EQ(out.points[i].guaranteed, in.points[i].guaranteed);
  }
  ASSERT_EQ(out.grids.size(), 1u);
  const GridResult &grid = out.grids[0], &want = in.grids[0];
  EXPECT_EQ(grid.id, want.id);
  EXPECT_EQ(grid.count_u, want.count_u);
  EXPECT_EQ(grid.count_v, want.count_v);
  ASSERT_EQ(grid.cells.size(), want.cells.size());
  for (size_t k = 0; k < want.cells.size(); ++k) expect_same(grid.cells[k], want.cells[k]);
  expect_same(grid.e_avg_lux, want.e_avg_lux);
  expect_same(grid.uniformity, want.uniformity);
  EXPECT_EQ(grid.target_met, want.target_met);
  ASSERT_EQ(out.surfaces.size(), 1u);
  EXPECT_EQ(out.surfaces[0].id, "floor");
  EXPECT_EQ(out.surfaces[0].area_m2, 24);
  expect_same(out.surfaces[0].e_max_lux, in.surfaces[0].e_max_lux);
  EXPECT_TRUE(out.surfaces[0].requested);
  EXPECT_EQ(out.stats.links, in.stats.links);
  EXPECT_EQ(out.stats.refinement_rounds, in.stats.refinement_rounds);
  EXPECT_EQ(out.stats.seconds_total, in.stats.seconds_total);
  EXPECT_EQ(out.stats.peak_memory_bytes, in.stats.peak_memory_bytes);
  EXPECT_EQ(out.stats.stop_reason, in.stats.stop_reason);
  EXPECT_EQ(out.all_targets_met, in.all_targets_met);
}

TEST(FromProtoResult, EveryStopReasonSurvivesTheRoundTrip) {
  for (StopReason reason :
       {StopReason::kTargetsMet, StopReason::kMaxSeconds, StopReason::kMaxElements,
        StopReason::kMaxLinks, StopReason::kMaxMemory, StopReason::kNoFurtherRefinement}) {
    SolveResult in;
    in.stats.stop_reason = reason;
    EXPECT_EQ(from_proto_result(to_proto_result(in)).stats.stop_reason, reason);
  }
}

TEST(FromProtoResult, AnUnsaidStopReasonStaysUnset) {
  // A result stored by a server from before stop_reason existed.
  v1::SolveResult old;
  old.mutable_stats()->set_links(10);
  EXPECT_FALSE(from_proto_result(old).stats.stop_reason.has_value());
  EXPECT_EQ(to_proto_result(SolveResult{}).stats().stop_reason(), v1::STOP_REASON_UNSPECIFIED);
}

}  // namespace
}  // namespace luxbound::api

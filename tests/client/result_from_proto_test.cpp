#include "client/result_from_proto.h"

#include <gtest/gtest.h>

#include "client/result_conversion.h"

namespace luxbound::client {
namespace {

SolveResult small_result() {
  SolveResult r;
  r.points.push_back({"desk", {510, 540, 525}, true, true});
  GridResult grid;
  grid.id = "workplane";
  grid.count_u = 2;
  grid.count_v = 1;
  grid.cells = {{1, 2, 1.5}, {3, 4, 3.5}};
  grid.e_avg_lux = {2, 3, 2.5};
  r.grids.push_back(grid);
  SurfaceResult surface;
  surface.id = "floor";
  surface.area_m2 = 24;
  surface.e_avg_lux = {3, 4, 3.5};
  surface.requested = true;
  r.surfaces.push_back(surface);
  r.stats = {.elements = 12,
             .links = 345,
             .form_factor_evaluations = 678,
             .shaft_tests = 9,
             .refinement_rounds = 3,
             .seconds_total = 1.5,
             .seconds_refine = 1.0,
             .seconds_iterate = 0.25,
             .peak_memory_bytes = 1 << 20,
             .stop_reason = StopReason::kMaxLinks};
  return r;
}

TEST(FromProtoResult, UndoesToProtoResult) {
  const SolveResult in = small_result();
  const SolveResult out = from_proto_result(to_proto_result(in));
  ASSERT_EQ(out.points.size(), 1u);
  EXPECT_EQ(out.points[0].id, "desk");
  EXPECT_EQ(out.points[0].illuminance_lux.lower, 510);
  EXPECT_EQ(out.points[0].illuminance_lux.upper, 540);
  ASSERT_EQ(out.grids.size(), 1u);
  ASSERT_EQ(out.grids[0].cells.size(), 2u);
  EXPECT_EQ(out.grids[0].cells[1].upper, 4);
  EXPECT_EQ(out.grids[0].e_avg_lux.estimate, 2.5);
  ASSERT_EQ(out.surfaces.size(), 1u);
  EXPECT_TRUE(out.surfaces[0].requested);
  EXPECT_EQ(out.stats.links, 345);
  EXPECT_EQ(out.stats.refinement_rounds, 3);
  EXPECT_EQ(out.stats.peak_memory_bytes, 1 << 20);
  EXPECT_EQ(out.stats.stop_reason, StopReason::kMaxLinks);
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
}  // namespace luxbound::client

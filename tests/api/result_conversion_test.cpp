// to_proto_result: every field of the engine's result lands in luxbound.v1.SolveResult.
#include "server/api/result_conversion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sample_result.h"

namespace luxbound::api {
namespace {

void expect_range(const v1::Range& got, const Range& want) {
  EXPECT_EQ(got.lower(), want.lower);
  EXPECT_EQ(got.upper(), want.upper);
  EXPECT_EQ(got.estimate(), want.estimate);
}

TEST(ToProtoResult, CarriesOverPoints) {
  const SolveResult in = testing::sample_result();
  const v1::SolveResult out = to_proto_result(in);
  ASSERT_EQ(out.points_size(), 2);
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(out.points(i).id(), in.points[i].id);
    expect_range(out.points(i).illuminance_lux(), in.points[i].illuminance_lux);
    EXPECT_EQ(out.points(i).target_met(), in.points[i].target_met);
    EXPECT_EQ(out.points(i).guaranteed(), in.points[i].guaranteed);
  }
}

TEST(ToProtoResult, CarriesOverGridsCellByCell) {
  const SolveResult in = testing::sample_result();
  const v1::SolveResult out = to_proto_result(in);
  ASSERT_EQ(out.grids_size(), 1);
  const v1::GridResult& grid = out.grids(0);
  EXPECT_EQ(grid.id(), "workplane");
  EXPECT_EQ(grid.count_u(), 3);
  EXPECT_EQ(grid.count_v(), 1);
  ASSERT_EQ(grid.cells_size(), 3);
  for (int k = 0; k < 3; ++k) expect_range(grid.cells(k), in.grids[0].cells[k]);
  expect_range(grid.e_min_lux(), in.grids[0].e_min_lux);
  expect_range(grid.e_avg_lux(), in.grids[0].e_avg_lux);
  expect_range(grid.e_max_lux(), in.grids[0].e_max_lux);
  expect_range(grid.uniformity(), in.grids[0].uniformity);
  EXPECT_TRUE(grid.target_met());
}

TEST(ToProtoResult, CarriesOverSurfaces) {
  const SolveResult in = testing::sample_result();
  const v1::SolveResult out = to_proto_result(in);
  ASSERT_EQ(out.surfaces_size(), 1);
  const v1::SurfaceResult& surface = out.surfaces(0);
  EXPECT_EQ(surface.id(), "floor");
  EXPECT_EQ(surface.area_m2(), 24);
  expect_range(surface.e_min_lux(), in.surfaces[0].e_min_lux);
  expect_range(surface.e_avg_lux(), in.surfaces[0].e_avg_lux);
  expect_range(surface.e_max_lux(), in.surfaces[0].e_max_lux);
  expect_range(surface.uniformity(), in.surfaces[0].uniformity);
  EXPECT_FALSE(surface.target_met());
  EXPECT_TRUE(surface.requested());
}

TEST(ToProtoResult, CarriesOverStatsAndTheOverallVerdict) {
  SolveResult in = testing::sample_result();
  v1::SolveResult out = to_proto_result(in);
  const v1::SolveStats& stats = out.stats();
  EXPECT_EQ(stats.elements(), 1234);
  EXPECT_EQ(stats.links(), 56789);
  EXPECT_EQ(stats.form_factor_evaluations(), 987654);
  EXPECT_EQ(stats.shaft_tests(), 4321);
  EXPECT_EQ(stats.seconds_total(), 1.5);
  EXPECT_EQ(stats.seconds_refine(), 1.0);
  EXPECT_EQ(stats.seconds_iterate(), 0.25);
  EXPECT_EQ(stats.shadow_rays(), 0);  // not counted by the engine
  EXPECT_EQ(stats.peak_memory_bytes(), 1 << 20);
  EXPECT_EQ(stats.refinement_rounds(), 7);
  EXPECT_EQ(stats.stop_reason(), v1::STOP_REASON_MAX_SECONDS);
  EXPECT_FALSE(out.all_targets_met());
  in.all_targets_met = true;
  EXPECT_TRUE(to_proto_result(in).all_targets_met());
}

TEST(ToProtoResult, EmptyResultGivesAnEmptyMessage) {
  const v1::SolveResult out = to_proto_result(SolveResult{});
  EXPECT_EQ(out.points_size(), 0);
  EXPECT_EQ(out.grids_size(), 0);
  EXPECT_EQ(out.surfaces_size(), 0);
  EXPECT_EQ(out.stats().elements(), 0);
}

}  // namespace
}  // namespace luxbound::api

// The lighting report: luminaires as read (flux against closed forms) and the EN 12464-1
// verdict, PASS and FAIL only when the ranges decide it, with areas combined by weight.
#include "server/api/lighting_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "server/api/scene_conversion.h"

namespace luxbound::api {
namespace {

using ::testing::ElementsAre;

// An isotropic point source of 100 cd: flux 4 pi 100 lm.
const char* const kIsotropicIes =
    "IESNA:LM-63-2002\nTILT=NONE\n1 -1 1 3 1 1 2 0 0 0\n1 1 1\n0 90 180\n0\n100 100 100\n";

void set_range(v1::Range* r, double lower, double upper) {
  r->set_lower(lower);
  r->set_upper(upper);
  r->set_estimate((lower + upper) / 2);
}

v1::CalculationGrid* add_grid(v1::Scene& scene, const std::string& id, double du, double dv) {
  v1::CalculationGrid* g = scene.add_grids();
  g->set_id(id);
  g->mutable_edge_u()->set_x(du);
  g->mutable_edge_v()->set_y(dv);
  g->set_count_u(1);
  g->set_count_v(1);
  g->mutable_normal()->set_z(1);
  return g;
}

void add_grid_result(v1::SolveResult& result, const std::string& id, double avg_lo, double avg_hi,
                     double min_lo, double min_hi, double u_lo, double u_hi) {
  v1::GridResult* g = result.add_grids();
  g->set_id(id);
  set_range(g->mutable_e_avg_lux(), avg_lo, avg_hi);
  set_range(g->mutable_e_min_lux(), min_lo, min_hi);
  set_range(g->mutable_uniformity(), u_lo, u_hi);
}

const v1::LightingCheck& check_named(const v1::SolveResult& r, const std::string& name) {
  for (const v1::LightingCheck& c : r.verdict().checks()) {
    if (c.name() == name) return c;
  }
  ADD_FAILURE() << "no check " << name;
  static const v1::LightingCheck none;
  return none;
}

TEST(LightingReport, PassesOnlyWhenEveryLowerBoundMeetsItsRequirement) {
  v1::Scene scene;
  add_grid(scene, "task", 2, 2);
  scene.mutable_requirements()->add_task_grid_ids("task");
  v1::SolveResult result;
  add_grid_result(result, "task", 500, 540, 320, 340, 0.6, 0.68);
  add_lighting_report(scene, Scene{}, /*guaranteed=*/true, result);
  ASSERT_TRUE(result.has_verdict());
  EXPECT_EQ(result.verdict().standard(), "EN 12464-1:2021");
  EXPECT_EQ(result.verdict().outcome(), v1::LightingVerdict::OUTCOME_PASS);
  EXPECT_TRUE(result.verdict().guaranteed());
  ASSERT_EQ(result.verdict().checks_size(), 2);
  EXPECT_EQ(check_named(result, "task E_avg").outcome(), v1::LightingCheck::OUTCOME_MET);
  EXPECT_EQ(check_named(result, "task E_avg").required(), 500);
  EXPECT_THAT(check_named(result, "task U0").area_ids(), ElementsAre("task"));
  EXPECT_EQ(check_named(result, "task U0").required(), 0.6);
}

TEST(LightingReport, FailsWhenAnUpperBoundMissesAndIsUndecidedWhenARangeStraddles) {
  v1::Scene scene;
  add_grid(scene, "task", 2, 2);
  scene.mutable_requirements()->add_task_grid_ids("task");
  v1::SolveResult fail, open;
  add_grid_result(fail, "task", 480, 520, 300, 330, 0.4, 0.59);  // U0 missed, E_avg open
  add_grid_result(open, "task", 480, 520, 300, 330, 0.61, 0.7);  // E_avg open
  add_lighting_report(scene, Scene{}, true, fail);
  add_lighting_report(scene, Scene{}, true, open);
  EXPECT_EQ(fail.verdict().outcome(), v1::LightingVerdict::OUTCOME_FAIL);
  EXPECT_EQ(check_named(fail, "task U0").outcome(), v1::LightingCheck::OUTCOME_MISSED);
  EXPECT_EQ(check_named(fail, "task E_avg").outcome(), v1::LightingCheck::OUTCOME_OPEN);
  EXPECT_EQ(open.verdict().outcome(), v1::LightingVerdict::OUTCOME_UNDECIDED);
}

// A band of two grids of 1 m^2 and 3 m^2: E_avg is their area-weighted mean, E_min their
// least, U0 = E_min / E_avg from the ends. Surrounding requirements: 300 lx, 0.40.
TEST(LightingReport, CombinesSeveralGridsOfOneAreaByArea) {
  v1::Scene scene;
  add_grid(scene, "task", 2, 2);
  add_grid(scene, "band_a", 1, 1);
  add_grid(scene, "band_b", 3, 1);
  v1::LightingRequirements* req = scene.mutable_requirements();
  req->add_task_grid_ids("task");
  req->add_surrounding_grid_ids("band_a");
  req->add_surrounding_grid_ids("band_b");
  req->set_task_lux(750);
  v1::SolveResult result;
  add_grid_result(result, "task", 800, 820, 600, 610, 0.7, 0.75);
  add_grid_result(result, "band_a", 400, 440, 250, 260, 0.6, 0.65);
  add_grid_result(result, "band_b", 600, 640, 300, 320, 0.5, 0.53);
  add_lighting_report(scene, Scene{}, true, result);
  const v1::LightingCheck& avg = check_named(result, "surrounding E_avg");
  EXPECT_NEAR(avg.value().lower(), (400 + 3 * 600) / 4.0, 1e-9);
  EXPECT_NEAR(avg.value().upper(), (440 + 3 * 640) / 4.0, 1e-9);
  EXPECT_LE(avg.value().lower(), (400 + 3 * 600) / 4.0);  // rounded outward
  EXPECT_GE(avg.value().upper(), (440 + 3 * 640) / 4.0);
  EXPECT_EQ(avg.required(), 500);  // one step below 750
  EXPECT_EQ(avg.outcome(), v1::LightingCheck::OUTCOME_MET);
  const v1::LightingCheck& u0 = check_named(result, "surrounding U0");
  EXPECT_NEAR(u0.value().lower(), 250 / 590.0, 1e-9);
  EXPECT_NEAR(u0.value().upper(), 260 / 550.0, 1e-9);
  EXPECT_EQ(u0.required(), 0.4);
  EXPECT_EQ(u0.outcome(), v1::LightingCheck::OUTCOME_MET);
  EXPECT_THAT(u0.area_ids(), ElementsAre("band_a", "band_b"));
  EXPECT_EQ(result.verdict().outcome(), v1::LightingVerdict::OUTCOME_PASS);
}

TEST(LightingReport, WallsAndCeilingUseTheirSurfacesAndTheirOwnRequirements) {
  v1::Scene scene;
  scene.mutable_requirements()->add_wall_surface_ids("wall");
  scene.mutable_requirements()->add_ceiling_surface_ids("ceiling");
  scene.mutable_requirements()->set_ceiling_lux(100);
  v1::SolveResult result;
  v1::SurfaceResult* wall = result.add_surfaces();
  wall->set_id("wall");
  wall->set_area_m2(12);
  set_range(wall->mutable_e_avg_lux(), 80, 90);
  set_range(wall->mutable_uniformity(), 0.2, 0.3);
  v1::SurfaceResult* ceiling = result.add_surfaces();
  ceiling->set_id("ceiling");
  ceiling->set_area_m2(24);
  set_range(ceiling->mutable_e_avg_lux(), 60, 70);
  set_range(ceiling->mutable_uniformity(), 0.05, 0.2);
  add_lighting_report(scene, Scene{}, /*guaranteed=*/false, result);
  EXPECT_EQ(check_named(result, "walls E_avg").required(), 75);
  EXPECT_EQ(check_named(result, "walls E_avg").outcome(), v1::LightingCheck::OUTCOME_MET);
  EXPECT_EQ(check_named(result, "walls U0").required(), 0.1);
  EXPECT_EQ(check_named(result, "walls U0").outcome(), v1::LightingCheck::OUTCOME_MET);
  EXPECT_EQ(check_named(result, "ceiling E_avg").outcome(), v1::LightingCheck::OUTCOME_MISSED);
  EXPECT_EQ(check_named(result, "ceiling U0").outcome(), v1::LightingCheck::OUTCOME_OPEN);
  EXPECT_EQ(result.verdict().outcome(), v1::LightingVerdict::OUTCOME_FAIL);
  EXPECT_FALSE(result.verdict().guaranteed());
}

TEST(LightingReport, AnAreaMissingFromTheResultIsOpenNeverMet) {
  v1::Scene scene;
  add_grid(scene, "task", 2, 2);
  scene.mutable_requirements()->add_task_grid_ids("task");
  v1::SolveResult result;  // no grid results
  add_lighting_report(scene, Scene{}, true, result);
  EXPECT_EQ(check_named(result, "task E_avg").outcome(), v1::LightingCheck::OUTCOME_OPEN);
  EXPECT_EQ(result.verdict().outcome(), v1::LightingVerdict::OUTCOME_UNDECIDED);
}

TEST(LightingReport, NoRequirementsNoVerdict) {
  v1::SolveResult result;
  add_lighting_report(v1::Scene{}, Scene{}, true, result);
  EXPECT_FALSE(result.has_verdict());
  EXPECT_EQ(result.luminaires_size(), 0);
  EXPECT_EQ(result.maintenance_factor(), 0);
}

// The summary's flux against the closed form 4 pi I, and the flux override against its value.
TEST(LightingReport, LuminairesAsReadWithTheFluxOverrideAndMultiplier) {
  v1::Scene scene;
  v1::Luminaire* file = scene.add_luminaires();
  file->set_id("as-filed");
  file->set_ies(kIsotropicIes);
  file->mutable_position()->set_z(2);
  v1::Luminaire* override = scene.add_luminaires();
  override->set_id("override");
  override->set_ies(kIsotropicIes);
  override->mutable_position()->set_z(2);
  override->set_flux_lm(5000);
  override->set_multiplier(2);
  scene.set_maintenance_factor(0.8);
  absl::StatusOr<Scene> engine = to_engine_scene(scene);
  ASSERT_TRUE(engine.ok()) << engine.status();
  v1::SolveResult result;
  add_lighting_report(scene, *engine, true, result);
  ASSERT_EQ(result.luminaires_size(), 2);
  EXPECT_EQ(result.luminaires(0).id(), "as-filed");
  EXPECT_EQ(result.luminaires(0).model(), v1::Luminaire::MODEL_POINT);
  EXPECT_NEAR(result.luminaires(0).flux_lm(), 4 * std::numbers::pi * 100, 1e-9 * 1257);
  EXPECT_NEAR(result.luminaires(0).max_intensity_cd(), 100, 1e-12);
  EXPECT_NEAR(result.luminaires(1).flux_lm(), 2 * 5000, 1e-9 * 10000);
  EXPECT_NEAR(result.luminaires(1).max_intensity_cd(), 2 * 5000 / (4 * std::numbers::pi),
              1e-9 * 800);
  EXPECT_EQ(result.maintenance_factor(), 0.8);
}

}  // namespace
}  // namespace luxbound::api

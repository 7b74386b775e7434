// Scenes and targets for the service tests, and the in-process solve they are compared with.
#pragma once

#include <string>
#include <vector>

#include "luxbound/solve.h"
#include "luxbound/v1/scene.pb.h"
#include "server/api/demo_scene.h"
#include "server/api/lighting_report.h"
#include "server/api/result_conversion.h"
#include "server/api/scene_conversion.h"
#include "server/api/scene_json.h"

namespace luxbound::service::testing {

inline void set_vec3(double x, double y, double z, luxbound::v1::Vec3* v) {
  v->set_x(x);
  v->set_y(y);
  v->set_z(z);
}

// A 2 m x 2 m floor under a 0.5 m square lamp at 2 m, a point and a 3 x 3 grid: solved to the
// loose_targets() in milliseconds.
inline luxbound::v1::Scene tiny_scene() {
  luxbound::v1::Scene scene;
  scene.set_name("tiny");
  luxbound::v1::Surface* floor = scene.add_surfaces();
  floor->set_id("floor");
  floor->set_reflectance(0.3);
  luxbound::v1::Polygon* f = floor->add_polygons();
  set_vec3(0, 0, 0, f->add_vertices());
  set_vec3(2, 0, 0, f->add_vertices());
  set_vec3(2, 2, 0, f->add_vertices());
  set_vec3(0, 2, 0, f->add_vertices());
  luxbound::v1::Surface* lamp = scene.add_surfaces();
  lamp->set_id("lamp");
  lamp->set_exitance_lm_per_m2(10000);
  luxbound::v1::Polygon* l = lamp->add_polygons();  // facing down
  set_vec3(0.75, 0.75, 2, l->add_vertices());
  set_vec3(0.75, 1.25, 2, l->add_vertices());
  set_vec3(1.25, 1.25, 2, l->add_vertices());
  set_vec3(1.25, 0.75, 2, l->add_vertices());
  luxbound::v1::CalculationPoint* p = scene.add_points();
  p->set_id("p");
  set_vec3(1, 1, 0.5, p->mutable_position());
  set_vec3(0, 0, 1, p->mutable_normal());
  luxbound::v1::CalculationGrid* g = scene.add_grids();
  g->set_id("g");
  set_vec3(0, 0, 0.8, g->mutable_origin());
  set_vec3(2, 0, 0, g->mutable_edge_u());
  set_vec3(0, 2, 0, g->mutable_edge_v());
  g->set_count_u(3);
  g->set_count_v(3);
  set_vec3(0, 0, 1, g->mutable_normal());
  return scene;
}

inline luxbound::v1::Targets loose_targets() {
  luxbound::v1::Targets targets;
  targets.set_max_relative_width(0.5);
  targets.mutable_budget()->set_max_seconds(30);
  return targets;
}

// The demo office with an element budget: deterministic (no time budget decides), several
// refinement rounds (2000 elements: 9 rounds in about a second).
inline luxbound::v1::Targets demo_targets(int64_t max_elements) {
  luxbound::v1::Targets targets;
  targets.mutable_budget()->set_max_elements(max_elements);
  targets.mutable_budget()->set_max_seconds(300);
  return targets;
}

// The demo office with a target it cannot meet: the time budget ends it, after `seconds`
// plus at most one refinement round, however fast the engine is.
inline luxbound::v1::Targets slow_targets(double seconds) {
  luxbound::v1::Targets targets;
  targets.set_max_relative_width(0.001);
  targets.mutable_budget()->set_max_seconds(seconds);
  return targets;
}

// Timing and the process's peak memory vary from run to run; everything else must not.
inline void clear_run_dependent_stats(luxbound::v1::SolveResult* result) {
  result->mutable_stats()->clear_seconds_total();
  result->mutable_stats()->clear_seconds_refine();
  result->mutable_stats()->clear_seconds_iterate();
  result->mutable_stats()->clear_peak_memory_bytes();
}

// What `luxbound solve` computes for the scene and targets (client/solve_command.cpp's path),
// without the run-dependent stats; an empty result if the solve fails.
inline luxbound::v1::SolveResult local_result(const luxbound::v1::Scene& scene,
                                              const luxbound::v1::Targets& targets) {
  absl::StatusOr<luxbound::Scene> engine_scene = api::to_engine_scene(scene);
  if (!engine_scene.ok()) return {};
  absl::StatusOr<luxbound::Targets> engine_targets = api::to_engine_targets(targets, scene);
  if (!engine_targets.ok()) return {};
  absl::StatusOr<luxbound::SolveResult> result = luxbound::solve(*engine_scene, *engine_targets);
  if (!result.ok()) return {};
  luxbound::v1::SolveResult proto = api::to_proto_result(*result);
  api::add_lighting_report(scene, *engine_scene, criterion_is_guaranteed(engine_targets->criterion),
                           proto);
  clear_run_dependent_stats(&proto);
  return proto;
}

}  // namespace luxbound::service::testing

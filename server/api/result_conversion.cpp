#include "server/api/result_conversion.h"

namespace luxbound::api {
namespace {

void set_range(const Range& in, v1::Range* out) {
  out->set_lower(in.lower);
  out->set_upper(in.upper);
  out->set_estimate(in.estimate);
}

v1::StopReason to_proto(std::optional<StopReason> reason) {
  if (!reason) return v1::STOP_REASON_UNSPECIFIED;
  switch (*reason) {
    case StopReason::kTargetsMet:
      return v1::STOP_REASON_TARGETS_MET;
    case StopReason::kMaxSeconds:
      return v1::STOP_REASON_MAX_SECONDS;
    case StopReason::kMaxElements:
      return v1::STOP_REASON_MAX_ELEMENTS;
    case StopReason::kMaxLinks:
      return v1::STOP_REASON_MAX_LINKS;
    case StopReason::kMaxMemory:
      return v1::STOP_REASON_MAX_MEMORY;
    case StopReason::kNoFurtherRefinement:
      return v1::STOP_REASON_NO_FURTHER_REFINEMENT;
  }
  return v1::STOP_REASON_UNSPECIFIED;
}

}  // namespace

v1::SolveResult to_proto_result(const SolveResult& result) {
  v1::SolveResult out;
  out.mutable_points()->Reserve(static_cast<int>(result.points.size()));
  for (const PointResult& point : result.points) {
    v1::PointResult* p = out.add_points();
    p->set_id(point.id);
    set_range(point.illuminance_lux, p->mutable_illuminance_lux());
    p->set_target_met(point.target_met);
    p->set_guaranteed(point.guaranteed);
  }
  out.mutable_grids()->Reserve(static_cast<int>(result.grids.size()));
  for (const GridResult& grid : result.grids) {
    v1::GridResult* g = out.add_grids();
    g->set_id(grid.id);
    g->set_count_u(grid.count_u);
    g->set_count_v(grid.count_v);
    g->mutable_cells()->Reserve(static_cast<int>(grid.cells.size()));
    for (const Range& cell : grid.cells) set_range(cell, g->add_cells());
    set_range(grid.e_min_lux, g->mutable_e_min_lux());
    set_range(grid.e_avg_lux, g->mutable_e_avg_lux());
    set_range(grid.e_max_lux, g->mutable_e_max_lux());
    set_range(grid.uniformity, g->mutable_uniformity());
    g->set_target_met(grid.target_met);
  }
  out.mutable_surfaces()->Reserve(static_cast<int>(result.surfaces.size()));
  for (const SurfaceResult& surface : result.surfaces) {
    v1::SurfaceResult* s = out.add_surfaces();
    s->set_id(surface.id);
    s->set_area_m2(surface.area_m2);
    set_range(surface.e_min_lux, s->mutable_e_min_lux());
    set_range(surface.e_avg_lux, s->mutable_e_avg_lux());
    set_range(surface.e_max_lux, s->mutable_e_max_lux());
    set_range(surface.uniformity, s->mutable_uniformity());
    s->set_target_met(surface.target_met);
    s->set_requested(surface.requested);
  }
  v1::SolveStats* stats = out.mutable_stats();
  stats->set_elements(result.stats.elements);
  stats->set_links(result.stats.links);
  stats->set_form_factor_evaluations(result.stats.form_factor_evaluations);
  stats->set_shaft_tests(result.stats.shaft_tests);
  stats->set_seconds_total(result.stats.seconds_total);
  stats->set_seconds_refine(result.stats.seconds_refine);
  stats->set_seconds_iterate(result.stats.seconds_iterate);
  stats->set_peak_memory_bytes(result.stats.peak_memory_bytes);
  stats->set_refinement_rounds(result.stats.refinement_rounds);
  stats->set_stop_reason(to_proto(result.stats.stop_reason));
  out.set_all_targets_met(result.all_targets_met);
  return out;
}

}  // namespace luxbound::api

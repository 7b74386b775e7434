#include "server/api/result_from_proto.h"

namespace luxbound::api {
namespace {

Range range_of(const v1::Range& r) { return {r.lower(), r.upper(), r.estimate()}; }

std::optional<StopReason> from_proto(v1::StopReason reason) {
  switch (reason) {
    case v1::STOP_REASON_TARGETS_MET:
      return StopReason::kTargetsMet;
    case v1::STOP_REASON_MAX_SECONDS:
      return StopReason::kMaxSeconds;
    case v1::STOP_REASON_MAX_ELEMENTS:
      return StopReason::kMaxElements;
    case v1::STOP_REASON_MAX_LINKS:
      return StopReason::kMaxLinks;
    case v1::STOP_REASON_MAX_MEMORY:
      return StopReason::kMaxMemory;
    case v1::STOP_REASON_NO_FURTHER_REFINEMENT:
      return StopReason::kNoFurtherRefinement;
    default:  // unspecified, or a reason newer than this client
      return std::nullopt;
  }
}

}  // namespace

SolveResult from_proto_result(const v1::SolveResult& result) {
  SolveResult out;
  out.points.reserve(static_cast<size_t>(result.points_size()));
  for (const v1::PointResult& p : result.points()) {
    out.points.push_back({p.id(), range_of(p.illuminance_lux()), p.target_met(), p.guaranteed()});
  }
  out.grids.reserve(static_cast<size_t>(result.grids_size()));
  for (const v1::GridResult& g : result.grids()) {
    GridResult& grid = out.grids.emplace_back();
    grid.id = g.id();
    grid.count_u = g.count_u();
    grid.count_v = g.count_v();
    grid.cells.reserve(static_cast<size_t>(g.cells_size()));
    for (const v1::Range& cell : g.cells()) grid.cells.push_back(range_of(cell));
    grid.e_min_lux = range_of(g.e_min_lux());
    grid.e_avg_lux = range_of(g.e_avg_lux());
    grid.e_max_lux = range_of(g.e_max_lux());
    grid.uniformity = range_of(g.uniformity());
    grid.target_met = g.target_met();
  }
  out.surfaces.reserve(static_cast<size_t>(result.surfaces_size()));
  for (const v1::SurfaceResult& s : result.surfaces()) {
    SurfaceResult& surface = out.surfaces.emplace_back();
    surface.id = s.id();
    surface.area_m2 = s.area_m2();
    surface.e_min_lux = range_of(s.e_min_lux());
    surface.e_avg_lux = range_of(s.e_avg_lux());
    surface.e_max_lux = range_of(s.e_max_lux());
    surface.uniformity = range_of(s.uniformity());
    surface.target_met = s.target_met();
    surface.requested = s.requested();
  }
  const v1::SolveStats& st = result.stats();
  out.stats.elements = st.elements();
  out.stats.links = st.links();
  out.stats.form_factor_evaluations = st.form_factor_evaluations();
  out.stats.shaft_tests = st.shaft_tests();
  out.stats.seconds_total = st.seconds_total();
  out.stats.seconds_refine = st.seconds_refine();
  out.stats.seconds_iterate = st.seconds_iterate();
  out.stats.peak_memory_bytes = st.peak_memory_bytes();
  out.stats.refinement_rounds = st.refinement_rounds();
  out.stats.stop_reason = from_proto(st.stop_reason());
  out.all_targets_met = result.all_targets_met();
  return out;
}

}  // namespace luxbound::api

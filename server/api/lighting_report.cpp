#include "server/api/lighting_report.h"

#include <algorithm>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "luxbound/photometry/photometry.h"
#include "luxbound/vec3.h"
#include "server/api/lighting_requirements.h"

namespace luxbound::api {
namespace {

// Relative outward widening of ranges combined here: covers the rounding of a few sums.
constexpr double kRoundingSlack = 1e-12;

// The part of one area (a grid or a surface) a check needs.
struct AreaRanges {
  double area_m2 = 0;
  const v1::Range* e_min = nullptr;
  const v1::Range* e_avg = nullptr;
  const v1::Range* uniformity = nullptr;
};

// E_avg and U0 of a set of areas taken as one.
struct Combined {
  v1::Range e_avg, uniformity;
  bool complete = false;  // every area was in the result
};

v1::Range make_range(double lower, double upper, double estimate) {
  v1::Range r;
  r.set_lower(lower);
  r.set_upper(upper);
  r.set_estimate(estimate);
  return r;
}

// One area: its own ranges. Several: E_avg weighted by area (each term's range scaled by a
// fixed weight, so the sum of ranges holds), E_min the least, U0 = E_min / E_avg from the
// ranges' ends (which loses their correlation: wider, still valid), at most 1.
Combined combine(const std::vector<AreaRanges>& areas, bool complete) {
  Combined out;
  out.complete = complete && !areas.empty();
  if (!out.complete) {
    out.e_avg = make_range(0, std::numeric_limits<double>::infinity(), 0);
    out.uniformity = make_range(0, 1, 0);
    return out;
  }
  if (areas.size() == 1) {
    out.e_avg = *areas[0].e_avg;
    out.uniformity = *areas[0].uniformity;
    return out;
  }
  double total_area = 0;
  for (const AreaRanges& a : areas) total_area += a.area_m2;
  double lo = 0, hi = 0, est = 0;
  double min_lo = std::numeric_limits<double>::infinity(), min_hi = min_lo, min_est = min_lo;
  for (const AreaRanges& a : areas) {
    const double w = total_area > 0 ? a.area_m2 / total_area : 1.0 / areas.size();
    lo += w * a.e_avg->lower();
    hi += w * a.e_avg->upper();
    est += w * a.e_avg->estimate();
    min_lo = std::min(min_lo, a.e_min->lower());
    min_hi = std::min(min_hi, a.e_min->upper());
    min_est = std::min(min_est, a.e_min->estimate());
  }
  lo = std::max(0.0, lo * (1 - kRoundingSlack));
  hi *= 1 + kRoundingSlack;
  out.e_avg = make_range(lo, hi, est);
  const double u_lo = hi > 0 ? min_lo / hi * (1 - kRoundingSlack) : 0;
  const double u_hi = lo > 0 ? std::min(1.0, min_hi / lo * (1 + kRoundingSlack)) : 1;
  out.uniformity =
      make_range(std::max(0.0, u_lo), u_hi, est > 0 ? std::clamp(min_est / est, u_lo, u_hi) : 0);
  return out;
}

double grid_area(const v1::CalculationGrid& g) {
  const Vec3 u{g.edge_u().x(), g.edge_u().y(), g.edge_u().z()};
  const Vec3 v{g.edge_v().x(), g.edge_v().y(), g.edge_v().z()};
  return norm(cross(u, v));
}

// Adds the E_avg and U0 checks of one area kind.
class VerdictBuilder {
 public:
  explicit VerdictBuilder(v1::LightingVerdict& verdict) : verdict_(verdict) {}

  void add(const std::string& name, const std::vector<std::string>& ids,
           const std::vector<AreaRanges>& areas, bool complete, double lux, double uniformity) {
    if (ids.empty()) return;
    const Combined c = combine(areas, complete);
    add_check(name + " E_avg", ids, c.e_avg, lux);
    add_check(name + " U0", ids, c.uniformity, uniformity);
  }

 private:
  void add_check(const std::string& name, const std::vector<std::string>& ids,
                 const v1::Range& value, double required) {
    v1::LightingCheck* check = verdict_.add_checks();
    check->set_name(name);
    for (const std::string& id : ids) check->add_area_ids(id);
    *check->mutable_value() = value;
    check->set_required(required);
    check->set_outcome(value.lower() >= required  ? v1::LightingCheck::OUTCOME_MET
                       : value.upper() < required ? v1::LightingCheck::OUTCOME_MISSED
                                                  : v1::LightingCheck::OUTCOME_OPEN);
  }

  v1::LightingVerdict& verdict_;
};

v1::LightingVerdict lighting_verdict(const v1::Scene& scene, bool guaranteed,
                                     const v1::SolveResult& result) {
  const Requirements req = resolve_requirements(scene.requirements());
  std::unordered_map<std::string, double> grid_areas;
  for (const v1::CalculationGrid& g : scene.grids()) grid_areas[g.id()] = grid_area(g);
  std::unordered_map<std::string, AreaRanges> grids, surfaces;
  for (const v1::GridResult& g : result.grids()) {
    grids[g.id()] = {grid_areas[g.id()], &g.e_min_lux(), &g.e_avg_lux(), &g.uniformity()};
  }
  for (const v1::SurfaceResult& s : result.surfaces()) {
    surfaces[s.id()] = {s.area_m2(), &s.e_min_lux(), &s.e_avg_lux(), &s.uniformity()};
  }
  auto gather = [](const std::vector<std::string>& ids,
                   const std::unordered_map<std::string, AreaRanges>& found,
                   std::vector<AreaRanges>& areas) {
    bool complete = true;
    for (const std::string& id : ids) {
      const auto it = found.find(id);
      if (it == found.end()) {
        complete = false;
      } else {
        areas.push_back(it->second);
      }
    }
    return complete;
  };

  v1::LightingVerdict verdict;
  verdict.set_standard("EN 12464-1:2021");
  verdict.set_guaranteed(guaranteed);
  VerdictBuilder builder(verdict);
  struct Kind {
    const char* name;
    const std::vector<std::string>& ids;
    const std::unordered_map<std::string, AreaRanges>& found;
    double lux, uniformity;
  };
  const Kind kinds[] = {
      {"task", req.task_grids, grids, req.task_lux, req.task_uniformity},
      {"surrounding", req.surrounding_grids, grids, req.surrounding_lux, kSurroundingUniformity},
      {"walls", req.wall_surfaces, surfaces, req.wall_lux, kWallCeilingUniformity},
      {"ceiling", req.ceiling_surfaces, surfaces, req.ceiling_lux, kWallCeilingUniformity},
  };
  for (const Kind& kind : kinds) {
    std::vector<AreaRanges> areas;
    const bool complete = gather(kind.ids, kind.found, areas);
    builder.add(kind.name, kind.ids, areas, complete, kind.lux, kind.uniformity);
  }
  bool missed = false, open = false;
  for (const v1::LightingCheck& c : verdict.checks()) {
    missed |= c.outcome() == v1::LightingCheck::OUTCOME_MISSED;
    open |= c.outcome() == v1::LightingCheck::OUTCOME_OPEN;
  }
  verdict.set_outcome(missed ? v1::LightingVerdict::OUTCOME_FAIL
                      : open ? v1::LightingVerdict::OUTCOME_UNDECIDED
                             : v1::LightingVerdict::OUTCOME_PASS);
  return verdict;
}

}  // namespace

void add_lighting_report(const v1::Scene& scene, const Scene& engine_scene, bool guaranteed,
                         v1::SolveResult& result) {
  result.clear_luminaires();
  for (const Luminaire& l : engine_scene.luminaires) {
    const photometry::PhotometricSummary p = photometry::summarize(*l.distribution);
    v1::LuminaireSummary* out = result.add_luminaires();
    out->set_id(l.id);
    out->set_model(l.model == LuminaireModel::kArea ? v1::Luminaire::MODEL_AREA
                                                    : v1::Luminaire::MODEL_POINT);
    out->set_flux_lm(p.flux_lm * l.multiplier);
    out->set_max_intensity_cd(p.max_intensity_cd * l.multiplier);
    out->set_beam_angle_c0_deg(p.beam_angle_deg);
    out->set_beam_angle_c90_deg(p.beam_angle_90_deg);
  }
  result.set_maintenance_factor(engine_scene.luminaires.empty() ? 0
                                                                : engine_scene.maintenance_factor);
  if (scene.has_requirements()) {
    *result.mutable_verdict() = lighting_verdict(scene, guaranteed, result);
  } else {
    result.clear_verdict();
  }
}

}  // namespace luxbound::api

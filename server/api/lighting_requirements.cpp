#include "server/api/lighting_requirements.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_set>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace luxbound::api {
namespace {

using google::protobuf::RepeatedPtrField;

template <class T>
T or_default(T value, T fallback) {
  return value == 0 ? fallback : value;
}

// Each id names one of `items` and appears once in `ids` (and in no other list of the same
// kind: `seen` collects them across lists).
template <class Items>
void check_ids(std::vector<FieldViolation>& out, const std::string& field,
               const RepeatedPtrField<std::string>& ids, const Items& items, const char* what,
               std::unordered_set<std::string>& seen) {
  std::unordered_set<std::string_view> known;
  for (const auto& item : items) known.insert(item.id());
  for (int k = 0; k < ids.size(); ++k) {
    const std::string path = absl::StrCat(field, "[", k, "]");
    const std::string quoted = absl::StrCat("\"", absl::Utf8SafeCEscape(ids[k]), "\"");
    if (!known.contains(ids[k])) {
      out.push_back({path, absl::StrCat(quoted, " is not the id of a ", what, " of the scene")});
    } else if (!seen.insert(ids[k]).second) {
      out.push_back({path, absl::StrCat(quoted, " is named twice in the requirements")});
    }
  }
}

void check_lux(std::vector<FieldViolation>& out, const std::string& field, double v) {
  if (!std::isfinite(v) || v < 0 || v > 1e9) {
    out.push_back(
        {field, absl::StrCat(json_number(v), " is outside [0, 1e9] lx (0 means the default)")});
  }
}

void add_missing(std::vector<std::string>& list, const RepeatedPtrField<std::string>& ids) {
  for (const std::string& id : ids) {
    if (std::find(list.begin(), list.end(), id) == list.end()) list.push_back(id);
  }
}

}  // namespace

double surrounding_lux(double task_lux) {
  double below = kIlluminanceScale[0];
  for (double step : kIlluminanceScale) {
    if (step < task_lux) below = step;
  }
  return below;
}

std::vector<FieldViolation> validate_requirements(const v1::Scene& scene) {
  std::vector<FieldViolation> out;
  if (!scene.has_requirements()) return out;
  const v1::LightingRequirements& r = scene.requirements();
  std::unordered_set<std::string> grids_seen, surfaces_seen;
  check_ids(out, "requirements.task_grid_ids", r.task_grid_ids(), scene.grids(), "grid",
            grids_seen);
  check_ids(out, "requirements.surrounding_grid_ids", r.surrounding_grid_ids(), scene.grids(),
            "grid", grids_seen);
  check_ids(out, "requirements.wall_surface_ids", r.wall_surface_ids(), scene.surfaces(), "surface",
            surfaces_seen);
  check_ids(out, "requirements.ceiling_surface_ids", r.ceiling_surface_ids(), scene.surfaces(),
            "surface", surfaces_seen);
  const double task = r.task_lux();
  if (task != 0 && std::find(std::begin(kIlluminanceScale), std::end(kIlluminanceScale), task) ==
                       std::end(kIlluminanceScale)) {
    out.push_back({"requirements.task_lux",
                   absl::StrCat(json_number(task), " is not on the EN 12464-1 scale (",
                                absl::StrJoin(kIlluminanceScale, ", "), " lx; 0 means 500)")});
  }
  const double u0 = r.task_uniformity();
  if (!(u0 >= 0 && u0 <= 1)) {  // NaN fails too
    out.push_back({"requirements.task_uniformity",
                   absl::StrCat(json_number(u0), " is outside (0, 1] (0 means 0.6)")});
  }
  check_lux(out, "requirements.wall_lux", r.wall_lux());
  check_lux(out, "requirements.ceiling_lux", r.ceiling_lux());
  const bool any = r.task_grid_ids_size() + r.surrounding_grid_ids_size() +
                       r.wall_surface_ids_size() + r.ceiling_surface_ids_size() >
                   0;
  if (!any) {
    out.push_back({"requirements",
                   "names no area: give task_grid_ids, surrounding_grid_ids, wall_surface_ids "
                   "or ceiling_surface_ids (or leave requirements out)"});
  }
  return out;
}

Requirements resolve_requirements(const v1::LightingRequirements& r) {
  Requirements out;
  out.task_grids.assign(r.task_grid_ids().begin(), r.task_grid_ids().end());
  out.surrounding_grids.assign(r.surrounding_grid_ids().begin(), r.surrounding_grid_ids().end());
  out.wall_surfaces.assign(r.wall_surface_ids().begin(), r.wall_surface_ids().end());
  out.ceiling_surfaces.assign(r.ceiling_surface_ids().begin(), r.ceiling_surface_ids().end());
  out.task_lux = or_default(r.task_lux(), kDefaultTaskLux);
  out.task_uniformity = or_default(r.task_uniformity(), kDefaultTaskUniformity);
  out.surrounding_lux = surrounding_lux(out.task_lux);
  out.wall_lux = or_default(r.wall_lux(), kDefaultWallLux);
  out.ceiling_lux = or_default(r.ceiling_lux(), kDefaultCeilingLux);
  return out;
}

Outputs with_requirement_outputs(Outputs outputs, const v1::Scene& scene) {
  if (!scene.has_requirements()) return outputs;
  const v1::LightingRequirements& r = scene.requirements();
  if (outputs.surfaces.empty() && outputs.points.empty() && outputs.grids.empty()) {
    for (const v1::CalculationPoint& p : scene.points()) outputs.points.push_back(p.id());
    for (const v1::CalculationGrid& g : scene.grids()) outputs.grids.push_back(g.id());
    if (scene.points_size() == 0 && scene.grids_size() == 0) {
      for (const v1::Surface& s : scene.surfaces()) outputs.surfaces.push_back(s.id());
    }
  }
  add_missing(outputs.grids, r.task_grid_ids());
  add_missing(outputs.grids, r.surrounding_grid_ids());
  add_missing(outputs.surfaces, r.wall_surface_ids());
  add_missing(outputs.surfaces, r.ceiling_surface_ids());
  return outputs;
}

}  // namespace luxbound::api

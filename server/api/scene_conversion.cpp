#include "server/api/scene_conversion.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "luxbound/photometry/photometry.h"
#include "luxbound/polygon.h"
#include "luxbound/vec3.h"
#include "server/api/lighting_requirements.h"
#include "server/api/scene_validation.h"

namespace luxbound::api {
namespace {

Vec3 to_vec3(const v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

// `v` is finite and nonzero (validated).
Vec3 unit(const v1::Vec3& v) {
  const Vec3 scaled = to_vec3(v) / max_abs(to_vec3(v));  // no overflow or underflow in the norm
  return scaled / norm(scaled);
}

// Validated vertices cannot fail; if they do, it is a bug between here and validate_scene.
absl::Status add_polygon(std::vector<Vec3> vertices, const std::string& field,
                         std::vector<ConvexPolygon>& polygons) {
  absl::StatusOr<ConvexPolygon> polygon = make_convex_polygon(vertices, field);
  if (!polygon.ok()) {
    return absl::InternalError(absl::StrCat("validated scene failed to convert: ",
                                            std::string(polygon.status().message())));
  }
  polygons.push_back(*std::move(polygon));
  return absl::OkStatus();
}

absl::StatusOr<Surface> to_engine_surface(const v1::Surface& in, const std::string& path) {
  Surface out;
  out.id = in.id();
  for (int j = 0; j < in.polygons_size(); ++j) {
    std::vector<Vec3> vertices;
    for (const v1::Vec3& v : in.polygons(j).vertices()) vertices.push_back(to_vec3(v));
    absl::Status status =
        add_polygon(std::move(vertices), absl::StrCat(path, ".polygons[", j, "]"), out.polygons);
    if (!status.ok()) return status;
  }
  const v1::Mesh& mesh = in.mesh();
  const int size = mesh.face_size() == 0 ? 3 : static_cast<int>(mesh.face_size());
  for (int first = 0; first + size <= mesh.indices_size(); first += size) {
    std::vector<Vec3> vertices;
    for (int k = first; k < first + size; ++k) {
      vertices.push_back(to_vec3(mesh.vertices(static_cast<int>(mesh.indices(k)))));
    }
    absl::Status status = add_polygon(
        std::move(vertices), absl::StrCat(path, ".mesh face ", first / size), out.polygons);
    if (!status.ok()) return status;
  }
  out.reflectance = in.reflectance();
  out.exitance_lm_per_m2 = in.exitance_lm_per_m2();
  out.role =
      in.role() == v1::Surface::ROLE_CALCULATION ? SurfaceRole::kCalculation : SurfaceRole::kNormal;
  return out;
}

template <class T>
T or_default(T value, T fallback) {
  return value == 0 ? fallback : value;
}

constexpr double kDegree = 3.14159265358979323846 / 180;

absl::StatusOr<Luminaire> to_engine_luminaire(const v1::Luminaire& in, const std::string& path) {
  const bool ies = in.photometry_case() == v1::Luminaire::kIes;
  const auto file = ies ? photometry::parse_ies(in.ies()) : photometry::parse_ldt(in.ldt());
  if (!file.ok()) {
    return absl::InternalError(absl::StrCat("validated scene failed to convert: ", path, ": ",
                                            std::string(file.status().message())));
  }
  Luminaire out;
  out.id = in.id();
  out.distribution = file->distribution;
  out.position = to_vec3(in.position());
  if (in.has_aim()) out.aim = unit(in.aim());
  if (in.has_c0()) out.c0 = unit(in.c0());
  // TILT=INCLUDE: the lamp output at the luminaire's tilt from its measured (nadir down)
  // orientation.
  const double tilt = std::acos(std::clamp(-out.aim.z, -1.0, 1.0)) / kDegree;
  out.multiplier = or_default(in.multiplier(), 1.0) * photometry::tilt_factor(*file, tilt);
  // Validation made sure the file emits when a flux is asked for.
  if (in.flux_lm() > 0)
    out.multiplier *= in.flux_lm() / photometry::summarize(*file->distribution).flux_lm;
  out.model = in.model() == v1::Luminaire::MODEL_AREA ? LuminaireModel::kArea
                                                      : LuminaireModel::kPoint;
  // AREA's opening (validation refused the shapes it cannot use).
  const photometry::LuminousOpening& o = file->opening;
  if (o.shape == photometry::OpeningShape::kRectangle) out.opening = {o.length_m, o.width_m, false};
  if (o.shape == photometry::OpeningShape::kDisk) out.opening = {o.length_m, o.length_m, true};
  return out;
}

}  // namespace

absl::StatusOr<Scene> to_engine_scene(const v1::Scene& scene,
                                      std::vector<FieldViolation>* violations) {
  std::vector<FieldViolation> found = validate_scene(scene);
  if (violations != nullptr) *violations = found;
  if (!found.empty()) return invalid_argument_error(found);
  Scene out;
  out.name = scene.name();
  out.surfaces.reserve(scene.surfaces_size());
  for (int i = 0; i < scene.surfaces_size(); ++i) {
    absl::StatusOr<Surface> surface =
        to_engine_surface(scene.surfaces(i), absl::StrCat("surfaces[", i, "]"));
    if (!surface.ok()) return surface.status();
    out.surfaces.push_back(*std::move(surface));
  }
  out.points.reserve(scene.points_size());
  for (const v1::CalculationPoint& point : scene.points()) {
    out.points.push_back({point.id(), to_vec3(point.position()), unit(point.normal())});
  }
  out.grids.reserve(scene.grids_size());
  for (const v1::CalculationGrid& grid : scene.grids()) {
    // Counts fit in int: validation limits their product to kMaxGridPoints.
    out.grids.push_back({grid.id(), to_vec3(grid.origin()), to_vec3(grid.edge_u()),
                         to_vec3(grid.edge_v()), static_cast<int>(grid.count_u()),
                         static_cast<int>(grid.count_v()), unit(grid.normal())});
  }
  for (int i = 0; i < scene.luminaires_size(); ++i) {
    absl::StatusOr<Luminaire> l =
        to_engine_luminaire(scene.luminaires(i), absl::StrCat("luminaires[", i, "]"));
    if (!l.ok()) return l.status();
    out.luminaires.push_back(*std::move(l));
  }
  out.maintenance_factor = or_default(scene.maintenance_factor(), 1.0);
  return out;
}

absl::StatusOr<Targets> to_engine_targets(const v1::Targets& targets, const v1::Scene& scene,
                                          std::vector<FieldViolation>* violations) {
  std::vector<FieldViolation> found = validate_targets(targets, scene);
  if (violations != nullptr) *violations = found;
  if (!found.empty()) return invalid_argument_error(found);
  Targets out;
  if (targets.has_max_width_lux()) out.max_width_lux = targets.max_width_lux();
  if (targets.has_max_relative_width()) out.max_relative_width = targets.max_relative_width();
  out.criterion = to_engine_criterion(targets.criterion());
  out.scheme = targets.scheme() == v1::SCHEME_RESIDUAL ? Scheme::kResidual : Scheme::kConstant;
  const Budget defaults;
  const v1::Budget& budget = targets.budget();
  out.budget.max_elements = or_default(budget.max_elements(), defaults.max_elements);
  out.budget.max_links = or_default(budget.max_links(), defaults.max_links);
  out.budget.max_seconds = or_default(budget.max_seconds(), defaults.max_seconds);
  out.budget.max_memory_bytes = or_default(budget.max_memory_bytes(), defaults.max_memory_bytes);
  const v1::Outputs& outputs = targets.outputs();
  out.outputs.surfaces.assign(outputs.surfaces().begin(), outputs.surfaces().end());
  out.outputs.points.assign(outputs.points().begin(), outputs.points().end());
  out.outputs.grids.assign(outputs.grids().begin(), outputs.grids().end());
  out.outputs = with_requirement_outputs(std::move(out.outputs), scene);
  return out;
}

Criterion to_engine_criterion(v1::Criterion criterion) {
  switch (criterion) {
    case v1::CRITERION_HANRAHAN:
      return Criterion::kHanrahan;
    case v1::CRITERION_LISCHINSKI_SAMPLED:
      return Criterion::kLischinskiSampled;
    case v1::CRITERION_SIMPLE:
      return Criterion::kSimple;
    case v1::CRITERION_EXHAUSTIVE_LINEAR:
      return Criterion::kExhaustiveLinear;
    case v1::CRITERION_CERTIFIED:
      return Criterion::kCertified;
    default:  // CRITERION_UNSPECIFIED, CRITERION_EXHAUSTIVE
      return Criterion::kExhaustive;
  }
}

}  // namespace luxbound::api

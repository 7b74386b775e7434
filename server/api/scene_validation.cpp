#include "server/api/scene_validation.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"
#include "luxbound/photometry/photometry.h"
#include "luxbound/polygon.h"
#include "luxbound/vec3.h"
#include "server/api/area_model_check.h"
#include "server/api/lighting_requirements.h"
#include "server/api/scene_limits.h"

namespace luxbound::api {
namespace {

// Sine of the angle below which a grid's two edges count as parallel.
constexpr double kParallelSine = 1e-9;

// Collects violations, at most kMaxViolations of them, and counts the rest.
class Violations {
 public:
  void add(std::string field, std::string description) {
    if (static_cast<int64_t>(list_.size()) < kMaxViolations) {
      list_.push_back({std::move(field), std::move(description)});
    } else {
      ++omitted_;
    }
  }

  std::vector<FieldViolation> take() && {
    if (omitted_ > 0) list_.push_back(omitted_violations(omitted_));
    return std::move(list_);
  }

 private:
  std::vector<FieldViolation> list_;
  int64_t omitted_ = 0;
};

std::string quoted(const std::string& s) {
  return absl::StrCat("\"", absl::Utf8SafeCEscape(s), "\"");
}

Vec3 to_vec3(const v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

Vec3 unit(const Vec3& v) {
  const Vec3 scaled = v / max_abs(v);  // no overflow or underflow in the norm
  return scaled / norm(scaled);
}

bool check_finite(Violations& out, const std::string& field, double v) {
  if (std::isfinite(v)) return true;
  out.add(field, absl::StrCat(json_number(v), " is not a finite number"));
  return false;
}

bool check_finite(Violations& out, const std::string& field, const v1::Vec3& v) {
  const bool x = check_finite(out, field + ".x", v.x());
  const bool y = check_finite(out, field + ".y", v.y());
  const bool z = check_finite(out, field + ".z", v.z());
  return x && y && z;
}

bool check_magnitude(Violations& out, const std::string& field, const v1::Vec3& v) {
  const double m = max_abs(to_vec3(v));
  if (m <= kMaxCoordinate) return true;
  out.add(field, absl::StrCat("has a coordinate of magnitude ", json_number(m),
                              " m, over the limit of ", json_number(kMaxCoordinate), " m"));
  return false;
}

// A finite position within kMaxCoordinate of the origin.
bool check_position(Violations& out, const std::string& field, const v1::Vec3& v) {
  return check_finite(out, field, v) && check_magnitude(out, field, v);
}

// A finite nonzero direction.
bool check_direction(Violations& out, const std::string& field, const v1::Vec3& v) {
  if (!check_finite(out, field, v)) return false;
  if (max_abs(to_vec3(v)) > 0) return true;
  out.add(field, "is zero (or missing), must be a nonzero vector");
  return false;
}

int64_t utf8_length(std::string_view s) {
  int64_t n = 0;
  for (const char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

bool check_id(Violations& out, const std::string& field, const std::string& id) {
  if (id.empty()) {
    out.add(field, "is empty, an id is required");
    return false;
  }
  const int64_t length = utf8_length(id);
  if (length > kMaxIdLength) {
    out.add(field, absl::StrCat("has ", length, " characters, the limit is ", kMaxIdLength));
    return false;
  }
  return true;
}

// The ids seen so far in one namespace, each with the element that used it first.
class IdRegistry {
 public:
  void check(Violations& out, const std::string& field, const std::string& id,
             const char* collection, int index) {
    if (!check_id(out, field, id)) return;
    const auto [it, inserted] = first_.try_emplace(id, Use{collection, index});
    if (!inserted) {
      out.add(field, absl::StrCat(quoted(id), " is also the id of ", it->second.collection, "[",
                                  it->second.index, "]"));
    }
  }

 private:
  struct Use {
    const char* collection;
    int index;
  };
  std::unordered_map<std::string_view, Use> first_;  // views into the validated scene
};

// make_convex_polygon's objection to `vertices`, if any, without its "what: " prefix.
std::optional<std::string> polygon_problem(std::span<const Vec3> vertices, std::string_view what) {
  const absl::StatusOr<ConvexPolygon> polygon = make_convex_polygon(vertices, what);
  if (polygon.ok()) return std::nullopt;
  const std::string message(polygon.status().message());
  absl::string_view description(message);
  absl::ConsumePrefix(&description, absl::StrCat(std::string(what), ": "));
  return std::string(description);
}

void check_polygon(Violations& out, const std::string& field, const v1::Polygon& polygon) {
  std::vector<Vec3> vertices;
  vertices.reserve(polygon.vertices_size());
  bool finite = true;
  for (int k = 0; k < polygon.vertices_size(); ++k) {
    finite &= check_finite(out, absl::StrCat(field, ".vertices[", k, "]"), polygon.vertices(k));
    vertices.push_back(to_vec3(polygon.vertices(k)));
  }
  if (!finite) return;
  if (auto problem = polygon_problem(vertices, field)) out.add(field, *std::move(problem));
}

// 3 or 4 when valid, else 0.
uint32_t face_size(const v1::Mesh& mesh) {
  const uint32_t size = mesh.face_size() == 0 ? 3 : mesh.face_size();
  return size == 3 || size == 4 ? size : 0;
}

int64_t face_count(const v1::Mesh& mesh) {
  const uint32_t size = face_size(mesh);
  return size == 0 ? 0 : mesh.indices_size() / size;
}

void check_mesh(Violations& out, const std::string& field, const v1::Mesh& mesh) {
  bool vertices_ok = true;
  for (int k = 0; k < mesh.vertices_size(); ++k) {
    vertices_ok &= check_position(out, absl::StrCat(field, ".vertices[", k, "]"), mesh.vertices(k));
  }
  const uint32_t size = face_size(mesh);
  if (size == 0) {
    out.add(field + ".face_size", absl::StrCat(mesh.face_size(), " is not 3 or 4 (0 means 3)"));
  } else if (mesh.indices_size() % size != 0) {
    out.add(field + ".indices", absl::StrCat("has ", mesh.indices_size(),
                                             " entries, not a multiple of the face size ", size));
  }
  const auto vertex_count = static_cast<uint32_t>(mesh.vertices_size());
  for (int k = 0; k < mesh.indices_size(); ++k) {
    if (mesh.indices(k) >= vertex_count) {
      out.add(absl::StrCat(field, ".indices[", k, "]"),
              absl::StrCat(mesh.indices(k), " is out of range: the mesh has ", vertex_count,
                           " vertices"));
    }
  }
  if (!vertices_ok || size == 0) return;
  std::vector<Vec3> face;
  for (int64_t f = 0; f < face_count(mesh); ++f) {
    const int first = static_cast<int>(f * size);
    face.clear();
    for (int k = first; k < first + static_cast<int>(size); ++k) {
      if (mesh.indices(k) >= vertex_count) break;
      face.push_back(to_vec3(mesh.vertices(static_cast<int>(mesh.indices(k)))));
    }
    if (face.size() != size) continue;  // reported above
    if (auto problem = polygon_problem(face, "face")) {
      out.add(field, absl::StrCat("face ", f, " (indices[", first, "..", first + size - 1,
                                  "]): ", *problem));
    }
  }
}

void check_surface(Violations& out, const std::string& path, const v1::Surface& surface) {
  for (int j = 0; j < surface.polygons_size(); ++j) {
    check_polygon(out, absl::StrCat(path, ".polygons[", j, "]"), surface.polygons(j));
  }
  if (surface.has_mesh()) check_mesh(out, path + ".mesh", surface.mesh());
  if (surface.polygons_size() == 0 && surface.mesh().indices_size() == 0) {
    out.add(path, "has no geometry: neither polygons nor mesh faces");
  }
  const double reflectance = surface.reflectance();
  if (check_finite(out, path + ".reflectance", reflectance) &&
      !(reflectance >= 0 && reflectance < 1)) {
    out.add(path + ".reflectance", absl::StrCat(json_number(reflectance), " is outside [0, 1)"));
  }
  const double exitance = surface.exitance_lm_per_m2();
  if (check_finite(out, path + ".exitance_lm_per_m2", exitance)) {
    if (exitance < 0) {
      out.add(path + ".exitance_lm_per_m2",
              absl::StrCat(json_number(exitance), " is negative, must be >= 0"));
    } else if (exitance > kMaxExitance) {
      out.add(path + ".exitance_lm_per_m2",
              absl::StrCat(json_number(exitance), " lm/m^2 is over the limit of ",
                           json_number(kMaxExitance), " lm/m^2"));
    }
  }
  if (!v1::Surface::Role_IsValid(surface.role())) {
    out.add(path + ".role", absl::StrCat(surface.role(), " is not a valid role"));
  } else if (surface.role() == v1::Surface::ROLE_CALCULATION && exitance > 0) {
    out.add(path + ".exitance_lm_per_m2",
            absl::StrCat(json_number(exitance),
                         " on a calculation surface, which cannot emit: must be 0"));
  }
}

void check_surfaces(Violations& out, const v1::Scene& scene) {
  if (scene.surfaces_size() > kMaxSurfaces) {
    out.add("surfaces",
            absl::StrCat("has ", scene.surfaces_size(), " surfaces, the limit is ", kMaxSurfaces));
  }
  int64_t faces = 0;
  for (const v1::Surface& surface : scene.surfaces()) {
    faces += surface.polygons_size() + face_count(surface.mesh());
  }
  if (faces > kMaxFaces) {
    out.add("surfaces", absl::StrCat("have ", faces, " faces in all (polygons and mesh faces), ",
                                     "the limit is ", kMaxFaces));
  }
  IdRegistry ids;
  for (int i = 0; i < scene.surfaces_size(); ++i) {
    const std::string path = absl::StrCat("surfaces[", i, "]");
    ids.check(out, path + ".id", scene.surfaces(i).id(), "surfaces", i);
    check_surface(out, path, scene.surfaces(i));
  }
}

// Edges: finite, nonzero, within the coordinate limit.
bool check_edge(Violations& out, const std::string& field, const v1::Vec3& edge) {
  return check_direction(out, field, edge) && check_magnitude(out, field, edge);
}

void check_grid(Violations& out, const std::string& path, const v1::CalculationGrid& grid) {
  check_position(out, path + ".origin", grid.origin());
  const bool u_ok = check_edge(out, path + ".edge_u", grid.edge_u());
  const bool v_ok = check_edge(out, path + ".edge_v", grid.edge_v());
  if (u_ok && v_ok &&
      norm(cross(unit(to_vec3(grid.edge_u())), unit(to_vec3(grid.edge_v())))) <= kParallelSine) {
    out.add(path + ".edge_v", "is parallel to edge_u, the grid has no area");
  }
  if (grid.count_u() == 0) out.add(path + ".count_u", "is 0, must be >= 1");
  if (grid.count_v() == 0) out.add(path + ".count_v", "is 0, must be >= 1");
  check_direction(out, path + ".normal", grid.normal());
}

void check_points_and_grids(Violations& out, const v1::Scene& scene) {
  if (scene.points_size() > kMaxPoints) {
    out.add("points",
            absl::StrCat("has ", scene.points_size(), " points, the limit is ", kMaxPoints));
  }
  IdRegistry ids;  // points and grids share one namespace
  for (int i = 0; i < scene.points_size(); ++i) {
    const v1::CalculationPoint& point = scene.points(i);
    const std::string path = absl::StrCat("points[", i, "]");
    ids.check(out, path + ".id", point.id(), "points", i);
    check_position(out, path + ".position", point.position());
    check_direction(out, path + ".normal", point.normal());
  }
  uint64_t grid_points = 0;  // saturating
  for (int i = 0; i < scene.grids_size(); ++i) {
    const v1::CalculationGrid& grid = scene.grids(i);
    const std::string path = absl::StrCat("grids[", i, "]");
    ids.check(out, path + ".id", grid.id(), "grids", i);
    check_grid(out, path, grid);
    const uint64_t count = uint64_t{grid.count_u()} * grid.count_v();
    const uint64_t room = std::numeric_limits<uint64_t>::max() - grid_points;
    grid_points = count > room ? std::numeric_limits<uint64_t>::max() : grid_points + count;
  }
  if (grid_points > static_cast<uint64_t>(kMaxGridPoints)) {
    out.add("grids",
            absl::StrCat("have ", grid_points, " points in all, the limit is ", kMaxGridPoints));
  }
}

// The luminaire's photometry parses (field ies or ldt), or why not.
void check_photometry(Violations& out, const std::string& path, const v1::Luminaire& l) {
  switch (l.photometry_case()) {
    case v1::Luminaire::kIes:
    case v1::Luminaire::kLdt: {
      const bool ies = l.photometry_case() == v1::Luminaire::kIes;
      const auto parsed = ies ? photometry::parse_ies(l.ies()) : photometry::parse_ldt(l.ldt());
      if (!parsed.ok()) {
        out.add(path + (ies ? ".ies" : ".ldt"), std::string(parsed.status().message()));
      } else if (l.flux_lm() > 0 && !(photometry::summarize(*parsed->distribution).flux_lm > 0)) {
        out.add(path + ".flux_lm", "the file emits no flux, so it cannot be scaled to a flux");
      }
      return;
    }
    case v1::Luminaire::kIesFile:
    case v1::Luminaire::kLdtFile: {
      const bool ies = l.photometry_case() == v1::Luminaire::kIesFile;
      out.add(path + (ies ? ".ies_file" : ".ldt_file"),
              absl::StrCat("is a file path, which only the luxbound command line reads: send the "
                           "file's text in ",
                           ies ? "ies" : "ldt"));
      return;
    }
    case v1::Luminaire::PHOTOMETRY_NOT_SET:
      out.add(path, "has no photometry: set ies or ldt (in scene files also ies_file or ldt_file)");
      return;
  }
}

void check_luminaires(Violations& out, const v1::Scene& scene) {
  if (scene.luminaires_size() > kMaxLuminaires) {
    out.add("luminaires", absl::StrCat("has ", scene.luminaires_size(),
                                       " luminaires, the limit is ", kMaxLuminaires));
    return;
  }
  int64_t bytes = 0;
  for (const v1::Luminaire& l : scene.luminaires())
    bytes += static_cast<int64_t>(l.ies().size() + l.ldt().size());
  if (bytes > kMaxPhotometryBytes) {
    out.add("luminaires", absl::StrCat("have ", bytes,
                                       " bytes of photometric files in all, the "
                                       "limit is ",
                                       kMaxPhotometryBytes));
    return;
  }
  IdRegistry ids;
  for (int i = 0; i < scene.luminaires_size(); ++i) {
    const v1::Luminaire& l = scene.luminaires(i);
    const std::string path = absl::StrCat("luminaires[", i, "]");
    ids.check(out, path + ".id", l.id(), "luminaires", i);
    check_photometry(out, path, l);
    check_position(out, path + ".position", l.position());
    const bool aim_ok = !l.has_aim() || check_direction(out, path + ".aim", l.aim());
    const bool c0_ok = !l.has_c0() || check_direction(out, path + ".c0", l.c0());
    if (aim_ok && c0_ok) {
      const Vec3 aim = l.has_aim() ? unit(to_vec3(l.aim())) : Vec3{0, 0, -1};
      const Vec3 c0 = l.has_c0() ? unit(to_vec3(l.c0())) : Vec3{1, 0, 0};
      if (norm(cross(aim, c0)) <= 1e-6) {
        out.add(path + ".c0", "is parallel to aim: the C0 plane must be off the nadir axis");
      }
    }
    if (check_finite(out, path + ".multiplier", l.multiplier()) && l.multiplier() < 0) {
      out.add(path + ".multiplier",
              absl::StrCat(json_number(l.multiplier()), " is negative, must be > 0 (0 means 1)"));
    }
    if (check_finite(out, path + ".flux_lm", l.flux_lm()) &&
        !(l.flux_lm() >= 0 && l.flux_lm() <= kMaxLuminaireFluxLm)) {
      out.add(path + ".flux_lm",
              absl::StrCat(json_number(l.flux_lm()), " is outside [0, ",
                           json_number(kMaxLuminaireFluxLm), "] (0 keeps the file's)"));
    }
    if (!v1::Luminaire::Model_IsValid(l.model())) {
      out.add(path + ".model", absl::StrCat(l.model(), " is not a valid model"));
    } else if (l.model() == v1::Luminaire::MODEL_AREA) {
      if (auto problem = area_model_problem(l)) out.add(path + ".model", *problem);
    }
  }
  const double m = scene.maintenance_factor();
  if (check_finite(out, "maintenance_factor", m) && !(m >= 0 && m <= 1)) {
    out.add("maintenance_factor", absl::StrCat(json_number(m), " is outside (0, 1] (0 means 1)"));
  }
}

void check_budget_count(Violations& out, const std::string& field, int64_t value) {
  if (value < 0) {
    out.add(field, absl::StrCat(value, " is negative, must be >= 0 (0 means the default)"));
  }
}

template <class Items>
void check_output_ids(Violations& out, const std::string& field,
                      const google::protobuf::RepeatedPtrField<std::string>& wanted,
                      const Items& items, std::string_view what) {
  std::unordered_set<std::string_view> ids;
  for (const auto& item : items) ids.insert(item.id());
  for (int k = 0; k < wanted.size(); ++k) {
    if (!ids.contains(wanted[k])) {
      out.add(absl::StrCat(field, "[", k, "]"),
              absl::StrCat(quoted(wanted[k]), " is not the id of a ", std::string(what),
                           " of the scene"));
    }
  }
}

}  // namespace

std::vector<FieldViolation> validate_scene(const v1::Scene& scene) {
  Violations out;
  check_surfaces(out, scene);
  check_points_and_grids(out, scene);
  check_luminaires(out, scene);
  for (FieldViolation& v : validate_requirements(scene)) {
    out.add(std::move(v.field), std::move(v.description));
  }
  return std::move(out).take();
}

std::vector<FieldViolation> validate_targets(const v1::Targets& targets, const v1::Scene& scene) {
  Violations out;
  if (targets.has_max_width_lux()) {
    const double width = targets.max_width_lux();
    if (check_finite(out, "max_width_lux", width) && !(width > 0)) {
      out.add("max_width_lux", absl::StrCat(json_number(width), " is not positive, must be > 0"));
    }
  }
  if (targets.has_max_relative_width()) {
    const double width = targets.max_relative_width();
    if (check_finite(out, "max_relative_width", width) && !(width > 0 && width <= 1)) {
      out.add("max_relative_width", absl::StrCat(json_number(width), " is outside (0, 1]"));
    }
  }
  if (!v1::Criterion_IsValid(targets.criterion())) {
    out.add("criterion", absl::StrCat(targets.criterion(), " is not a valid criterion"));
  }
  if (!v1::Scheme_IsValid(targets.scheme())) {
    out.add("scheme", absl::StrCat(targets.scheme(), " is not a valid scheme"));
  }
  const v1::Budget& budget = targets.budget();
  check_budget_count(out, "budget.max_elements", budget.max_elements());
  check_budget_count(out, "budget.max_links", budget.max_links());
  if (check_finite(out, "budget.max_seconds", budget.max_seconds()) && budget.max_seconds() < 0) {
    out.add("budget.max_seconds", absl::StrCat(json_number(budget.max_seconds()),
                                               " is negative, must be >= 0 (0 means the default)"));
  }
  check_budget_count(out, "budget.max_memory_bytes", budget.max_memory_bytes());
  const v1::Outputs& outputs = targets.outputs();
  check_output_ids(out, "outputs.surfaces", outputs.surfaces(), scene.surfaces(), "surface");
  check_output_ids(out, "outputs.points", outputs.points(), scene.points(), "calculation point");
  check_output_ids(out, "outputs.grids", outputs.grids(), scene.grids(), "calculation grid");
  return std::move(out).take();
}

}  // namespace luxbound::api

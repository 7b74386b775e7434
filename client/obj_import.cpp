#include "client/obj_import.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "client/obj_text_check.h"
#include "luxbound/polygon.h"
#include "server/api/field_violation.h"
#include "server/api/scene_limits.h"
#include "server/api/scene_validation.h"
#include "server/api/text_escape.h"
#include "tiny_obj_loader.h"

namespace luxbound::client {
namespace {

// The double-precision build of the reader (target tinyobjloader::tinyobjloader_double).
static_assert(std::is_same_v<tinyobj::real_t, double>);

// Tolerances of convex_pieces, relative to the face's diameter d: vertices closer than
// kSameVertex x d are one vertex; a corner whose edges span less than kCollinear x d^2 (twice
// a triangle's area) is straight. Both sit above make_convex_polygon's own limits, so that
// what passes here passes there.
constexpr double kSameVertex = 1e-12;
constexpr double kCollinear = 1e-10;
// Degenerate faces named one by one in the warnings; the rest are counted.
constexpr int kMaxListedFaces = 20;
// Vertex indices shown when naming a face.
constexpr size_t kMaxLabelIndices = 8;

// `x` to 15 significant digits: removes the last-bit noise of a product, so that the scene
// file says 0.82 rather than 0.82000000000000006 (a change of at most about one ulp).
double tidy(double x) {
  if (!std::isfinite(x)) return x;
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", x);
  return std::strtod(text, nullptr);
}

// Rec. 709 luminance weights: the Y of linear RGB.
double luminance(const tinyobj::real_t rgb[3]) {
  return tidy(0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]);
}

double diameter_of(std::span<const Vec3> v) {
  double d = 0;
  for (size_t i = 0; i < v.size(); ++i)
    for (size_t j = i + 1; j < v.size(); ++j) d = std::max(d, norm(v[j] - v[i]));
  return d;
}

// Drops repeated vertices and straight corners until none is left.
std::vector<Vec3> without_redundant_vertices(std::span<const Vec3> face, double diameter) {
  std::vector<Vec3> v(face.begin(), face.end());
  bool changed = true;
  while (changed && v.size() >= 3) {
    changed = false;
    for (size_t i = 0; i < v.size() && v.size() >= 3;) {
      const Vec3& prev = v[(i + v.size() - 1) % v.size()];
      const Vec3& next = v[(i + 1) % v.size()];
      const bool repeated = norm(v[i] - prev) <= kSameVertex * diameter;
      const bool straight =
          norm(cross(v[i] - prev, next - v[i])) <= kCollinear * diameter * diameter;
      if (repeated || straight) {
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      } else {
        ++i;
      }
    }
  }
  return v;
}

struct Point2 {
  double x, y;
};

double orient(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// `v` projected on the plane through v[0] with unit normal `n`, in a right-handed frame, so
// that a polygon counter-clockwise about n is counter-clockwise in 2-D.
std::vector<Point2> project(std::span<const Vec3> v, const Vec3& n) {
  const Vec3 axis = std::fabs(n.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = cross(n, axis) / norm(cross(n, axis));
  const Vec3 w = cross(n, u);
  std::vector<Point2> q;
  q.reserve(v.size());
  for (const Vec3& p : v) q.push_back({dot(p - v[0], u), dot(p - v[0], w)});
  return q;
}

// Ear clipping of the counter-clockwise simple polygon `q`: triangles as index triples.
// Straight corners are dropped without a triangle. Empty if no ear can be found, which
// happens only for self-intersecting input.
std::vector<std::array<size_t, 3>> ear_clip(const std::vector<Point2>& q, double tolerance) {
  std::vector<size_t> ring(q.size());
  for (size_t i = 0; i < ring.size(); ++i) ring[i] = i;
  std::vector<std::array<size_t, 3>> triangles;
  while (ring.size() >= 3) {
    bool clipped = false;
    const size_t m = ring.size();
    for (size_t k = 0; k < m && !clipped; ++k) {
      const size_t a = ring[(k + m - 1) % m], b = ring[k], c = ring[(k + 1) % m];
      const double turn = orient(q[a], q[b], q[c]);
      if (std::fabs(turn) <= tolerance) {  // straight (or a zero-width spike): no area lost
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
        clipped = true;
        break;
      }
      if (turn < 0) continue;  // reflex
      bool blocked = false;
      for (const size_t j : ring) {
        if (j == a || j == b || j == c) continue;
        if (orient(q[a], q[b], q[j]) >= 0 && orient(q[b], q[c], q[j]) >= 0 &&
            orient(q[c], q[a], q[j]) >= 0) {
          blocked = true;
          break;
        }
      }
      if (blocked) continue;
      triangles.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) return {};
  }
  return triangles;
}

absl::Status degenerate(absl::string_view why) { return absl::InvalidArgumentError(why); }

// Deterministic reading of a whole file: the errno of a failure (a directory gives EISDIR).
absl::StatusOr<std::string> read_text_file(const std::filesystem::path& path) {
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  const std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "rb"));
  if (file == nullptr) {
    return absl::ErrnoToStatus(errno, absl::StrCat(path.string(), ": cannot open"));
  }
  std::string text;
  char buffer[1 << 16];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, n);
  if (std::ferror(file.get())) {
    return absl::ErrnoToStatus(errno, absl::StrCat(path.string(), ": cannot read"));
  }
  return text;
}

// `raw` made fit for an id: trimmed, invalid UTF-8 and control characters as '_', at most
// `max_chars` code points.
std::string clean_name(std::string_view raw, int64_t max_chars = api::kMaxIdLength) {
  const absl::string_view trimmed =
      absl::StripAsciiWhitespace(absl::string_view(raw.data(), raw.size()));
  const std::string_view s(trimmed.data(), trimmed.size());
  std::string out;
  int64_t chars = 0;
  for (size_t i = 0; i < s.size() && chars < max_chars; ++chars) {
    const size_t length = api::utf8_sequence_length(s, i);
    const bool control = length == 1 && (static_cast<unsigned char>(s[i]) < 0x20 || s[i] == 0x7F);
    if (length == 0 || control) {
      out += '_';
      ++i;
    } else {
      out.append(s.substr(i, length));
      i += length;
    }
  }
  return out;
}

// `base`, or `base` with the first free "_2", "_3", ... suffix; never longer than an id may be.
std::string unique_id(const std::string& base, std::set<std::string>& used) {
  std::string id = base;
  for (int k = 2; !used.insert(id).second; ++k) {
    const std::string suffix = absl::StrCat("_", k);
    id = clean_name(base, api::kMaxIdLength - static_cast<int64_t>(suffix.size())) + suffix;
  }
  return id;
}

// "f 1 2 3": the face as OBJ writes it, with 1-based vertex numbers.
std::string face_label(std::span<const tinyobj::index_t> indices) {
  std::string label = "f";
  for (size_t k = 0; k < indices.size() && k < kMaxLabelIndices; ++k) {
    absl::StrAppend(&label, " ", indices[k].vertex_index + 1);
  }
  if (indices.size() > kMaxLabelIndices) absl::StrAppend(&label, " ...");
  return label;
}

// The OBJ reader's messages, one per line, without repeats or punctuation-only lines.
void add_reader_messages(const std::string& text, std::vector<std::string>& warnings) {
  std::set<std::string> seen;
  for (const absl::string_view line : absl::StrSplit(text, '\n')) {
    const absl::string_view trimmed = absl::StripAsciiWhitespace(line);
    if (std::none_of(trimmed.begin(), trimmed.end(), absl::ascii_isalnum)) continue;
    if (trimmed == "Degenerated face found") continue;  // check_obj_text names each line
    if (seen.insert(std::string(trimmed)).second) {
      warnings.push_back(absl::StrCat("OBJ reader: ", trimmed));
    }
  }
}

// Reads the MTL files that `mtllib` names for the OBJ reader, after checking that each lies
// in the OBJ file's folder and that its text passes check_mtl_text. The first problem stops
// the reading and is kept in error(), its message starting with the path of the file at fault.
class CheckedMtlReader final : public tinyobj::MaterialReader {
 public:
  CheckedMtlReader(std::filesystem::path dir, std::string obj_path)
      : dir_(std::move(dir)), obj_path_(std::move(obj_path)) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* material_map, std::string* warn,
                  std::string* err) override {
    if (!error_.ok()) return false;
    if (absl::Status s = check_mtl_name(name); !s.ok()) {
      error_ = absl::InvalidArgumentError(absl::StrCat(obj_path_, ": ", s.message()));
      return false;
    }
    const std::filesystem::path file = dir_ / name;
    const absl::StatusOr<std::string> text = read_text_file(file);
    if (!text.ok()) {
      absl::StrAppend(warn, text.status().message(), "\n");
      return false;
    }
    if (absl::Status s = check_mtl_text(*text, file.string()); !s.ok()) {
      error_ = s;
      return false;
    }
    std::istringstream stream(*text);
    tinyobj::LoadMtl(material_map, materials, &stream, warn, err);
    return true;
  }

  const absl::Status& error() const { return error_; }

 private:
  const std::filesystem::path dir_;
  const std::string obj_path_;
  absl::Status error_;
};

// The faces of one future surface.
struct Draft {
  std::string name;  // object or group name, trimmed; may be empty
  int material;      // index into the materials, -1 for none
  std::vector<std::vector<Vec3>> polygons;
};

// Reflectance and exitance of one material, or of the default (material -1).
struct Optics {
  double reflectance = kDefaultReflectance;
  double exitance = 0;
};

class Importer {
 public:
  Importer(const std::filesystem::path& path, const ObjImportOptions& options)
      : path_(path.string()), options_(options) {}

  absl::StatusOr<ObjImport> run() {
    absl::StatusOr<std::string> text = read_text_file(path_);
    if (!text.ok()) return text.status();
    absl::StatusOr<ObjTextCheck> check = check_obj_text(*text, path_);
    if (!check.ok()) return check.status();
    result_.warnings = std::move(check->warnings);
    result_.stats.short_faces = check->short_faces;
    // Each stage frees what the next no longer needs: the file's text, then the reader's
    // arrays, then each surface's faces as the scene takes them (a 10^6-face file).
    if (absl::Status s = load(std::move(*text)); !s.ok()) return s;
    if (absl::Status s = collect_faces(); !s.ok()) return s;
    attrib_ = {};
    shapes_ = {};
    if (result_.stats.polygons == 0) {
      return invalid(result_.stats.faces_read == 0
                         ? "no faces to import"
                         : absl::StrCat("no faces to import: all ", result_.stats.faces_read,
                                        " faces are degenerate"));
    }
    if (absl::Status s = build_scene(); !s.ok()) return s;
    const std::vector<api::FieldViolation> violations = api::validate_scene(result_.scene);
    if (!violations.empty()) {
      return invalid(absl::StrCat("the imported scene is invalid: ",
                                  api::invalid_argument_error(violations).message()));
    }
    return std::move(result_);
  }

 private:
  absl::Status invalid(absl::string_view why) const {
    return absl::InvalidArgumentError(absl::StrCat(path_, ": ", why));
  }

  absl::Status load(std::string text) {
    std::istringstream stream(std::move(text));
    // MTL files are looked up beside the OBJ file, as other tools do.
    const std::filesystem::path dir = std::filesystem::path(path_).parent_path();
    CheckedMtlReader mtl_reader(dir.empty() ? "." : dir, path_);
    std::string warn, err;
    const bool ok = tinyobj::LoadObj(&attrib_, &shapes_, &materials_, &warn, &err, &stream,
                                     &mtl_reader, /*triangulate=*/false,
                                     /*default_vcols_fallback=*/false);
    if (!mtl_reader.error().ok()) return mtl_reader.error();
    if (!ok) {
      const absl::string_view message = absl::StripAsciiWhitespace(err);
      return invalid(message.empty() ? "cannot be read as OBJ" : message);
    }
    add_reader_messages(warn + err, result_.warnings);
    return absl::OkStatus();
  }

  absl::StatusOr<Vec3> vertex(int index, std::span<const tinyobj::index_t> face) const {
    const int count = static_cast<int>(attrib_.vertices.size() / 3);
    if (index < 0 || index >= count) {
      return invalid(absl::StrCat("face \"", face_label(face), "\" refers to vertex ", index + 1,
                                  ", but the file has ", count, " vertices"));
    }
    const double* v = &attrib_.vertices[3 * static_cast<size_t>(index)];
    const double s = options_.unit_scale;
    const Vec3 p =
        s == 1 ? Vec3{v[0], v[1], v[2]} : Vec3{tidy(v[0] * s), tidy(v[1] * s), tidy(v[2] * s)};
    if (!is_finite(p) || max_abs(p) > kMaxCoordinate) {
      const std::string scaled = s == 1 ? "" : absl::StrCat(" times the unit scale ", s);
      return invalid(absl::StrCat("vertex ", index + 1, " (", v[0], ", ", v[1], ", ", v[2], ")",
                                  scaled, " is not finite or lies beyond ", kMaxCoordinate,
                                  " m of the origin"));
    }
    return p;
  }

  absl::Status collect_faces() {
    std::map<std::pair<std::string, int>, size_t> draft_of;
    int lines = 0, points = 0;
    for (const tinyobj::shape_t& shape : shapes_) {
      const tinyobj::mesh_t& mesh = shape.mesh;
      lines += static_cast<int>(shape.lines.num_line_vertices.size());
      points += static_cast<int>(shape.points.indices.size());
      size_t total = 0;
      for (const unsigned char n : mesh.num_face_vertices) total += n;
      if (total != mesh.indices.size()) {  // the reader counts face vertices in a byte
        return invalid("a face has more than 255 vertices, which the OBJ reader cannot hold");
      }
      const std::string name(
          absl::StripAsciiWhitespace(absl::string_view(shape.name.data(), shape.name.size())));
      size_t first = 0;
      for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
        const std::span<const tinyobj::index_t> face(&mesh.indices[first],
                                                     mesh.num_face_vertices[f]);
        first += mesh.num_face_vertices[f];
        int material = mesh.material_ids[f];
        if (material < 0 || material >= static_cast<int>(materials_.size())) material = -1;
        const auto [it, inserted] = draft_of.try_emplace({name, material}, drafts_.size());
        if (inserted) drafts_.push_back({name, material, {}});
        if (absl::Status s = add_face(face, drafts_[it->second]); !s.ok()) return s;
      }
    }
    if (result_.stats.faces_skipped > kMaxListedFaces) {
      result_.warnings.push_back(absl::StrCat(
          "skipped ", result_.stats.faces_skipped - kMaxListedFaces, " more degenerate faces"));
    }
    if (lines + points > 0) {
      result_.warnings.push_back(absl::StrCat("ignored ", lines, " lines (l) and ", points,
                                              " points (p): only faces are imported"));
    }
    return absl::OkStatus();
  }

  absl::Status add_face(std::span<const tinyobj::index_t> face, Draft& draft) {
    ++result_.stats.faces_read;
    std::vector<Vec3> vertices;
    vertices.reserve(face.size());
    for (const tinyobj::index_t& index : face) {
      absl::StatusOr<Vec3> p = vertex(index.vertex_index, face);
      if (!p.ok()) return p.status();
      vertices.push_back(*p);
    }
    absl::StatusOr<std::vector<std::vector<Vec3>>> pieces = convex_pieces(vertices);
    if (!pieces.ok()) {
      if (++result_.stats.faces_skipped <= kMaxListedFaces) {
        result_.warnings.push_back(absl::StrCat("skipped degenerate face \"", face_label(face),
                                                "\" of ", surface_label(draft), ": ",
                                                pieces.status().message()));
      }
      return absl::OkStatus();
    }
    if (pieces->size() > 1) ++result_.stats.faces_triangulated;
    result_.stats.polygons += static_cast<int>(pieces->size());
    for (std::vector<Vec3>& polygon : *pieces) draft.polygons.push_back(std::move(polygon));
    return absl::OkStatus();
  }

  std::string material_name(int material) const {
    return material < 0 ? "" : clean_name(materials_[static_cast<size_t>(material)].name);
  }

  // For warnings: the group and material a face came from.
  std::string surface_label(const Draft& draft) const {
    std::string label =
        draft.name.empty() ? "the unnamed group" : absl::StrCat("\"", draft.name, "\"");
    if (draft.material >= 0) {
      absl::StrAppend(&label, " (material \"", material_name(draft.material), "\")");
    }
    return label;
  }

  absl::StatusOr<Optics> optics(int material) {
    if (material < 0) return Optics{};
    const tinyobj::material_t& m = materials_[static_cast<size_t>(material)];
    const std::string name = absl::StrCat("material \"", material_name(material), "\"");
    const double kd = luminance(m.diffuse), ke = luminance(m.emission);
    if (!std::isfinite(kd) || !std::isfinite(ke)) {
      return invalid(absl::StrCat(name, ": Kd or Ke is not finite"));
    }
    Optics optics;
    optics.reflectance = std::clamp(kd, 0.0, kMaxImportedReflectance);
    if (optics.reflectance != kd) {
      result_.warnings.push_back(absl::StrCat(name, ": Kd luminance ", kd,
                                              " clamped to the reflectance ", optics.reflectance));
    }
    if (ke < 0) {
      result_.warnings.push_back(
          absl::StrCat(name, ": Ke luminance ", ke, " is negative, the exitance is set to 0"));
    }
    optics.exitance = tidy(std::max(ke, 0.0) * options_.exitance_per_ke);
    return optics;
  }

  // Names with several materials split into "name/material" surfaces.
  std::vector<std::string> base_ids() const {
    std::map<std::string, int> materials_per_name;
    for (const Draft& d : drafts_) ++materials_per_name[d.name];
    std::vector<std::string> ids;
    for (const Draft& d : drafts_) {
      const std::string material = d.material < 0 ? "" : material_name(d.material);
      std::string id;
      if (d.name.empty()) {
        id = material.empty() ? "surface" : material;
      } else if (materials_per_name[d.name] > 1) {
        id = absl::StrCat(d.name, "/", material.empty() ? "default" : material);
      } else {
        id = d.name;
      }
      id = clean_name(id);
      ids.push_back(id.empty() ? "surface" : id);
    }
    return ids;
  }

  absl::Status build_scene() {
    v1::Scene& scene = result_.scene;
    scene.set_name(clean_name(std::filesystem::path(path_).stem().string()));
    const std::vector<std::string> ids = base_ids();
    std::set<std::string> used;
    std::map<int, Optics> optics_of;
    for (size_t i = 0; i < drafts_.size(); ++i) {
      Draft& draft = drafts_[i];
      if (draft.polygons.empty()) continue;  // every face was degenerate
      auto it = optics_of.find(draft.material);
      if (it == optics_of.end()) {
        absl::StatusOr<Optics> o = optics(draft.material);
        if (!o.ok()) return o.status();
        it = optics_of.emplace(draft.material, *o).first;
      }
      v1::Surface* surface = scene.add_surfaces();
      surface->set_id(unique_id(ids[i], used));
      surface->set_reflectance(it->second.reflectance);
      surface->set_exitance_lm_per_m2(it->second.exitance);
      surface->set_role(v1::Surface::ROLE_NORMAL);
      for (const std::vector<Vec3>& polygon : draft.polygons) {
        v1::Polygon* out = surface->add_polygons();
        for (const Vec3& p : polygon) {
          v1::Vec3* v = out->add_vertices();
          v->set_x(p.x);
          v->set_y(p.y);
          v->set_z(p.z);
        }
      }
      draft.polygons = {};
      if (it->second.exitance > 0) ++result_.stats.emitting_surfaces;
      if (draft.material < 0) {
        result_.warnings.push_back(absl::StrCat("surface \"", surface->id(),
                                                "\" has no material: reflectance ",
                                                kDefaultReflectance, " (the default)"));
      }
    }
    return absl::OkStatus();
  }

  const std::string path_;
  const ObjImportOptions options_;
  tinyobj::attrib_t attrib_;
  std::vector<tinyobj::shape_t> shapes_;
  std::vector<tinyobj::material_t> materials_;
  std::vector<Draft> drafts_;
  ObjImport result_;
};

}  // namespace

absl::StatusOr<std::vector<std::vector<Vec3>>> convex_pieces(std::span<const Vec3> face) {
  const double diameter = diameter_of(face);
  if (!(diameter > 0)) return degenerate("all its vertices coincide");
  const std::vector<Vec3> v = without_redundant_vertices(face, diameter);
  const double tolerance = kCollinear * diameter * diameter;
  if (v.size() < 3) return degenerate("zero area (repeated or collinear vertices)");
  const Vec3 normal = newell_normal(v);
  const double twice_area = norm(normal);
  if (!(twice_area > tolerance)) {
    // Straight corners are gone: a zero signed area with a corner left is a crossed outline
    // whose halves cancel, such as a bow tie.
    double widest_corner = 0;
    for (size_t i = 1; i + 1 < v.size(); ++i) {
      widest_corner = std::max(widest_corner, norm(cross(v[i] - v[0], v[i + 1] - v[0])));
    }
    return degenerate(widest_corner > tolerance
                          ? "self-intersecting outline (its halves cancel to zero area)"
                          : "zero area (collinear vertices)");
  }
  if (v.size() <= static_cast<size_t>(kMaxPolygonVertices) && make_convex_polygon(v).ok()) {
    return std::vector<std::vector<Vec3>>{v};
  }
  const std::vector<Point2> q = project(v, normal / twice_area);
  const std::vector<std::array<size_t, 3>> triangles = ear_clip(q, tolerance);
  // The ears of a simple outline tile it: their areas add up to its area. Anything else
  // means the outline crosses itself.
  double twice_area_2d = 0;
  for (const auto& [a, b, c] : triangles) twice_area_2d += orient(q[a], q[b], q[c]);
  if (triangles.empty() || std::fabs(twice_area_2d - twice_area) >
                               1e-9 * twice_area + tolerance * static_cast<double>(q.size())) {
    return degenerate("self-intersecting outline, cannot be triangulated");
  }
  std::vector<std::vector<Vec3>> pieces;
  for (const auto& [a, b, c] : triangles) {
    std::vector<Vec3> triangle = {v[a], v[b], v[c]};
    const absl::StatusOr<ConvexPolygon> check = make_convex_polygon(triangle, "a triangle");
    if (!check.ok()) return degenerate(check.status().message());
    pieces.push_back(std::move(triangle));
  }
  return pieces;
}

absl::StatusOr<ObjImport> import_obj_file(const std::filesystem::path& path,
                                          const ObjImportOptions& options) {
  return Importer(path, options).run();
}

}  // namespace luxbound::client

// OBJ+MTL files to scenes (`luxbound import`). Each OBJ object or group becomes a Surface (one
// per material when a group uses several), its faces become convex polygons, the MTL diffuse
// colour Kd becomes the reflectance and the emission Ke the luminous exitance.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "luxbound/v1/scene.pb.h"
#include "luxbound/vec3.h"

namespace luxbound::client {

// Luminous exitance per unit of Ke luminance, lm/m^2. MTL has no photometric unit; with this
// scale Ke = 1 1 1 emits 1000 lm/m^2 (a luminance of about 320 cd/m^2) and Ke = 10 10 10 is a
// typical LED panel (10000 lm/m^2, 3600 lm from 0.6 m x 0.6 m).
inline constexpr double kDefaultExitancePerKe = 1000;
// Reflectance of faces without a material: no MTL file, no `usemtl`, or an unknown name.
inline constexpr double kDefaultReflectance = 0.5;
// Reflectances are clamped to [0, kMaxImportedReflectance]: the scene needs < 1, and white Kd
// (1 1 1) is an idealisation that no real surface reaches.
inline constexpr double kMaxImportedReflectance = 0.99;

struct ObjImportOptions {
  double unit_scale = 1;                           // metres per OBJ unit, > 0 (0.001 for mm)
  double exitance_per_ke = kDefaultExitancePerKe;  // lm/m^2 per unit of Ke luminance, >= 0
};

struct ObjImportStats {
  int faces_read = 0;          // OBJ faces with 3 or more vertices
  int faces_triangulated = 0;  // faces that were not planar and convex, cut into triangles
  int faces_skipped = 0;       // degenerate faces, each named in a warning
  int short_faces = 0;         // faces of 1 or 2 vertices, skipped, each line in a warning
  int polygons = 0;            // polygons in the scene
  int emitting_surfaces = 0;   // surfaces with exitance > 0
};

struct ObjImport {
  luxbound::v1::Scene scene;  // valid: api::validate_scene finds nothing in it
  // For people, one line each in the order found, e.g. skipped degenerate faces, clamped
  // reflectances, a missing MTL file.
  std::vector<std::string> warnings;
  ObjImportStats stats;
};

// Reads an OBJ file and the MTL files it names (`mtllib`, looked up beside the OBJ file;
// a name outside the OBJ file's folder is an error).
//
// Surfaces: one per object or group name (faces of repeated `g` lines with the same name are
// merged), split by material when a name uses several: "name/material" ("name/default" for
// faces without a material). Ids are those names made valid (invalid UTF-8 and control
// characters become '_', at most 128 characters) and unique (a "_2", "_3" suffix).
// Faces without any name take their material's name, else "surface".
//
// Faces: see convex_pieces. Each surface's reflectance is the luminance-weighted mean of Kd,
// 0.2126 R + 0.7152 G + 0.0722 B, clamped to [0, 0.99] (with a warning when clamped); its
// exitance is exitance_per_ke x the same mean of Ke. Coordinates are multiplied by unit_scale;
// the front of a face is the side from which its vertices wind counter-clockwise, as in OBJ.
//
// Errors, each message starting with the path: a file that cannot be read has the status of
// its errno (NOT_FOUND, ...); INVALID_ARGUMENT for what the OBJ reader rejects, what
// check_obj_text and check_mtl_text reject (a vertex line without 3 finite numbers, a face
// reference out of range, a Kd or Ke line without 3 finite numbers: "{path}: line {n}: ..."),
// an `mtllib` outside the OBJ file's folder, a coordinate beyond 1e9 m, no face that could be
// imported, or a scene over the limits of client/scene_limits.h. Faces of 1 or 2 vertices are
// skipped with a warning naming their line.
absl::StatusOr<ObjImport> import_obj_file(const std::filesystem::path& path,
                                          const ObjImportOptions& options = {});

// A face (vertices in OBJ order, m) as scene polygons. Duplicate consecutive vertices and
// vertices on a straight line between their neighbours are dropped first. A face that is then
// planar (luxbound::kPlanarityTolerance) and convex with at most 32 vertices stays one polygon;
// any other is cut into triangles by ear clipping in its mean plane (Newell's normal), which
// keeps its front. Every polygon returned passes make_convex_polygon. INVALID_ARGUMENT for a
// degenerate face, saying why: all vertices coinciding, zero area (repeated or collinear
// vertices), or a self-intersecting outline.
absl::StatusOr<std::vector<std::vector<Vec3>>> convex_pieces(std::span<const Vec3> face);

}  // namespace luxbound::client

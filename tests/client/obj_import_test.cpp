// Tests of client/obj_import: OBJ+MTL files written to a temporary directory, imported, and
// the scene's surfaces, polygons, reflectances, exitances, warnings and errors checked.
#include "client/obj_import.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "luxbound/polygon.h"
#include "server/api/scene_validation.h"

namespace luxbound::client {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::StartsWith;

namespace fs = std::filesystem;

// A fresh directory for the running test, holding `files` (name -> text).
fs::path write_files(const std::map<std::string, std::string>& files) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("obj_import_" + std::to_string(getpid()) + "_" + test->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, text] : files) std::ofstream(dir / name, std::ios::binary) << text;
  return dir;
}

// A 4 m x 3 m x 2.5 m room seen from inside, its ceiling with an emissive panel 1 cm below.
constexpr const char* kRoomObj = R"(mtllib room.mtl
v 0 0 0
v 4 0 0
v 4 3 0
v 0 3 0
v 0 0 2.5
v 4 0 2.5
v 4 3 2.5
v 0 3 2.5
o floor
usemtl grey
f 1 2 3 4
o ceiling
usemtl white
f 5 8 7 6
o walls
usemtl paint
f 1 5 6 2
f 2 6 7 3
f 3 7 8 4
f 4 8 5 1
o panel
usemtl led
v 1.5 1 2.49
v 1.5 2 2.49
v 2.5 2 2.49
v 2.5 1 2.49
f -4 -3 -2 -1
)";

constexpr const char* kRoomMtl = R"(newmtl grey
Kd 0.2 0.2 0.2
newmtl white
Kd 0.8 0.8 0.8
newmtl paint
Kd 0.6 0.5 0.4
newmtl led
Kd 0.5 0.5 0.5
Ke 4 3 2
)";

double luminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

std::vector<Vec3> vertices_of(const v1::Polygon& polygon) {
  std::vector<Vec3> out;
  for (const v1::Vec3& v : polygon.vertices()) out.push_back({v.x(), v.y(), v.z()});
  return out;
}

double area_of(const v1::Surface& surface) {
  double area = 0;
  for (const v1::Polygon& p : surface.polygons()) area += 0.5 * norm(newell_normal(vertices_of(p)));
  return area;
}

const v1::Surface* find_surface(const v1::Scene& scene, const std::string& id) {
  for (const v1::Surface& s : scene.surfaces()) {
    if (s.id() == id) return &s;
  }
  return nullptr;
}

std::vector<std::string> ids_of(const v1::Scene& scene) {
  std::vector<std::string> ids;
  for (const v1::Surface& s : scene.surfaces()) ids.push_back(s.id());
  return ids;
}

TEST(ImportObjFile, QuadRoomWithAnEmissiveCeilingPanel) {
  const fs::path dir = write_files({{"room.obj", kRoomObj}, {"room.mtl", kRoomMtl}});
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "room.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  const v1::Scene& scene = imported->scene;
  EXPECT_EQ(scene.name(), "room");
  EXPECT_THAT(imported->warnings, IsEmpty());
  EXPECT_THAT(api::validate_scene(scene), IsEmpty());
  EXPECT_THAT(ids_of(scene), ElementsAre("floor", "ceiling", "walls", "panel"));

  const v1::Surface& floor = scene.surfaces(0);
  ASSERT_EQ(floor.polygons_size(), 1);
  EXPECT_THAT(vertices_of(floor.polygons(0)),
              ElementsAre(Vec3{0, 0, 0}, Vec3{4, 0, 0}, Vec3{4, 3, 0}, Vec3{0, 3, 0}));
  EXPECT_DOUBLE_EQ(floor.reflectance(), 0.2);
  EXPECT_EQ(floor.exitance_lm_per_m2(), 0);
  EXPECT_EQ(floor.role(), v1::Surface::ROLE_NORMAL);
  EXPECT_DOUBLE_EQ(scene.surfaces(1).reflectance(), 0.8);

  const v1::Surface& walls = scene.surfaces(2);
  EXPECT_EQ(walls.polygons_size(), 4);  // convex planar quads stay quads
  EXPECT_DOUBLE_EQ(area_of(walls), 2 * (4 + 3) * 2.5);
  EXPECT_DOUBLE_EQ(walls.reflectance(), luminance(0.6, 0.5, 0.4));

  const v1::Surface& panel = scene.surfaces(3);
  ASSERT_EQ(panel.polygons_size(), 1);
  EXPECT_DOUBLE_EQ(panel.reflectance(), 0.5);
  EXPECT_DOUBLE_EQ(panel.exitance_lm_per_m2(), kDefaultExitancePerKe * luminance(4, 3, 2));
  // Relative indices found the panel's own vertices; it faces down, into the room.
  const absl::StatusOr<ConvexPolygon> p = make_convex_polygon(vertices_of(panel.polygons(0)));
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_DOUBLE_EQ(p->normal.z, -1);
  EXPECT_DOUBLE_EQ(p->area, 1);

  EXPECT_EQ(imported->stats.faces_read, 7);
  EXPECT_EQ(imported->stats.polygons, 7);
  EXPECT_EQ(imported->stats.faces_triangulated, 0);
  EXPECT_EQ(imported->stats.faces_skipped, 0);
  EXPECT_EQ(imported->stats.emitting_surfaces, 1);
}

TEST(ImportObjFile, UnitAndExitanceScales) {
  const fs::path dir = write_files({{"room.obj", kRoomObj}, {"room.mtl", kRoomMtl}});
  ObjImportOptions options;
  options.unit_scale = 0.001;  // as if the file were in mm
  options.exitance_per_ke = 250;
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "room.obj", options);
  ASSERT_TRUE(imported.ok()) << imported.status();
  const v1::Scene& scene = imported->scene;
  EXPECT_THAT(vertices_of(scene.surfaces(0).polygons(0)),
              ElementsAre(Vec3{0, 0, 0}, Vec3{0.004, 0, 0}, Vec3{0.004, 0.003, 0},
                          Vec3{0, 0.003, 0}));  // 4 x 0.001 printed as 0.004, not 0.0040000001
  EXPECT_DOUBLE_EQ(scene.surfaces(3).exitance_lm_per_m2(), 250 * luminance(4, 3, 2));
}

TEST(ImportObjFile, NonConvexFaceIsTriangulatedKeepingItsFront) {
  // An L-shaped floor tile (6 vertices, one reflex) and a convex pentagon, both facing up.
  const fs::path dir = write_files({{"l.obj", R"(
v 0 0 0
v 2 0 0
v 2 1 0
v 1 1 0
v 1 2 0
v 0 2 0
v 5 0 0
v 6 0 0
v 6.5 1 0
v 5.5 2 0
v 4.5 1 0
g tile
f 1 2 3 4 5 6
g pentagon
f 7 8 9 10 11
)"}});
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "l.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  const v1::Surface& tile = imported->scene.surfaces(0);
  EXPECT_EQ(tile.id(), "tile");
  EXPECT_EQ(tile.polygons_size(), 4);
  EXPECT_DOUBLE_EQ(area_of(tile), 3);
  for (const v1::Polygon& triangle : tile.polygons()) {
    const absl::StatusOr<ConvexPolygon> p = make_convex_polygon(vertices_of(triangle));
    ASSERT_TRUE(p.ok()) << p.status();
    EXPECT_EQ(p->vertices.size(), 3u);
    EXPECT_DOUBLE_EQ(p->normal.z, 1);
  }
  EXPECT_EQ(imported->scene.surfaces(1).polygons_size(), 1);
  EXPECT_EQ(imported->scene.surfaces(1).polygons(0).vertices_size(), 5);
  EXPECT_EQ(imported->stats.faces_triangulated, 1);
  EXPECT_EQ(imported->stats.polygons, 5);
}

TEST(ConvexPieces, DropsRepeatedVerticesAndStraightCorners) {
  // A unit square with a repeated corner and a vertex in the middle of an edge.
  const std::vector<Vec3> face = {{0, 0, 0},   {1, 0, 0}, {1, 0, 0},
                                  {1, 0.5, 0}, {1, 1, 0}, {0, 1, 0}};
  const auto pieces = convex_pieces(face);
  ASSERT_TRUE(pieces.ok()) << pieces.status();
  ASSERT_EQ(pieces->size(), 1u);
  EXPECT_THAT((*pieces)[0],
              ElementsAre(Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}));
}

TEST(ConvexPieces, NonPlanarQuadBecomesTwoTriangles) {
  const std::vector<Vec3> face = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.1}, {0, 1, 0}};
  const auto pieces = convex_pieces(face);
  ASSERT_TRUE(pieces.ok()) << pieces.status();
  ASSERT_EQ(pieces->size(), 2u);
  for (const std::vector<Vec3>& triangle : *pieces) {
    const absl::StatusOr<ConvexPolygon> p = make_convex_polygon(triangle);
    ASSERT_TRUE(p.ok()) << p.status();
    EXPECT_GT(p->normal.z, 0.9);
  }
}

TEST(ConvexPieces, LargeConvexFaceIsTriangulated) {
  std::vector<Vec3> circle;  // more vertices than a scene polygon may have
  for (int k = 0; k < 40; ++k) {
    const double a = 2 * M_PI * k / 40;
    circle.push_back({std::cos(a), std::sin(a), 0});
  }
  const auto pieces = convex_pieces(circle);
  ASSERT_TRUE(pieces.ok()) << pieces.status();
  EXPECT_EQ(pieces->size(), 38u);
}

TEST(ConvexPieces, DegenerateFacesSayWhy) {
  const std::vector<Vec3> point = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
  EXPECT_THAT(convex_pieces(point).status().message(), HasSubstr("coincide"));
  const std::vector<Vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_THAT(convex_pieces(line).status().message(), HasSubstr("zero area"));
  // A bow tie whose two halves cancel, and one whose halves do not.
  const std::vector<Vec3> bow_tie = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(convex_pieces(bow_tie).status().message(),
            "self-intersecting outline (its halves cancel to zero area)");
  const std::vector<Vec3> uneven = {{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 1, 0}};
  EXPECT_THAT(convex_pieces(uneven).status().message(), HasSubstr("self-intersecting"));
}

TEST(ImportObjFile, DegenerateFacesAreSkippedWithAWarningNamingThem) {
  const fs::path dir = write_files({{"d.obj", R"(
v 0 0 0
v 1 0 0
v 1 1 0
v 2 0 0
g floor
f 1 2 3
f 1 2 4
f 1 1 2
)"}});
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "d.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  EXPECT_EQ(imported->stats.faces_read, 3);
  EXPECT_EQ(imported->stats.faces_skipped, 2);
  EXPECT_EQ(imported->scene.surfaces(0).polygons_size(), 1);
  EXPECT_THAT(imported->warnings,
              testing::Contains(AllOf(HasSubstr("skipped degenerate face \"f 1 2 4\" of \"floor\""),
                                      HasSubstr("zero area"))));
  EXPECT_THAT(imported->warnings,
              testing::Contains(HasSubstr("skipped degenerate face \"f 1 1 2\"")));
}

TEST(ImportObjFile, ReflectanceIsClampedWithAWarning) {
  const fs::path dir = write_files({{"c.obj", R"(mtllib c.mtl
v 0 0 0
v 1 0 0
v 1 1 0
usemtl snow
g bright
f 1 2 3
usemtl tar
g dark
f 1 2 3
)"},
                                    {"c.mtl",
                                     "newmtl snow\nKd 1 1 1\nnewmtl tar\nKd -0.1 0 0\n"
                                     "Ke -1 0 0\n"}});
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "c.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  EXPECT_DOUBLE_EQ(imported->scene.surfaces(0).reflectance(), kMaxImportedReflectance);
  EXPECT_EQ(imported->scene.surfaces(1).reflectance(), 0);
  EXPECT_EQ(imported->scene.surfaces(1).exitance_lm_per_m2(), 0);
  EXPECT_THAT(imported->warnings,
              testing::Contains(AllOf(HasSubstr("material \"snow\""), HasSubstr("clamped"))));
  EXPECT_THAT(imported->warnings,
              testing::Contains(AllOf(HasSubstr("material \"tar\""), HasSubstr("clamped"))));
  EXPECT_THAT(imported->warnings,
              testing::Contains(AllOf(HasSubstr("material \"tar\""), HasSubstr("negative"))));
}

TEST(ImportObjFile, MissingMtlGivesTheDefaultReflectanceWithAWarning) {
  const fs::path dir = write_files({{"m.obj", R"(mtllib nowhere.mtl
v 0 0 0
v 1 0 0
v 1 1 0
g floor
usemtl wood
f 1 2 3
)"}});
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "m.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  EXPECT_EQ(imported->scene.surfaces(0).reflectance(), kDefaultReflectance);
  EXPECT_THAT(imported->warnings, testing::Contains(HasSubstr("nowhere.mtl")));
  EXPECT_THAT(imported->warnings,
              testing::Contains(HasSubstr("surface \"floor\" has no material: reflectance 0.5")));
}

TEST(ImportObjFile, SurfaceIdsFromGroupsAndMaterials) {
  const std::string long_name(200, 'x');
  const fs::path dir = write_files({{"ids.obj",
                                     "mtllib ids.mtl\n"
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\n"
                                     "usemtl red\nf 1 2 3\n"  // no group: the material
                                     "g desk\nusemtl red\nf 1 2 3\n"
                                     "usemtl blue\nf 1 2 3\n"
                                     "g desk/red\nusemtl red\nf 1 2 3\n"
                                     "g wall\nusemtl blue\nf 1 2 3\n"
                                     "g desk\nusemtl blue\nf 1 2 3\n"  // merged
                                     "g caf\xe9\nf 1 2 3\n"            // Latin-1
                                     "g " +
                                         long_name + "\nf 1 2 3\n"},
                                    {"ids.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n"}});
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "ids.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  const v1::Scene& scene = imported->scene;
  EXPECT_THAT(ids_of(scene), ElementsAre("red", "desk/red", "desk/blue", "desk/red_2", "wall",
                                         "caf_", std::string(128, 'x')));
  EXPECT_EQ(find_surface(scene, "desk/blue")->polygons_size(), 2);
  EXPECT_DOUBLE_EQ(find_surface(scene, "wall")->reflectance(), 0.0722);
  EXPECT_DOUBLE_EQ(find_surface(scene, "caf_")->reflectance(), 0.0722);  // usemtl carries over
  EXPECT_THAT(api::validate_scene(scene), IsEmpty());
}

TEST(ImportObjFile, LinesAndPointsAreIgnoredWithAWarning) {
  const fs::path dir =
      write_files({{"lp.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nl 1 2\np 3\n"}});
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "lp.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  EXPECT_THAT(imported->scene.surfaces(0).id(), "surface");
  EXPECT_THAT(imported->warnings, testing::Contains(HasSubstr("ignored 1 lines (l) and 1 points")));
}

TEST(ImportObjFile, ErrorsNameTheFileAndTheProblem) {
  const fs::path dir = write_files({
      {"zero.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n"},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n"},
      {"vertices.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\n"},
      {"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"},
      {"far.obj", "v 0 0 0\nv 1e4 0 0\nv 1e4 1e4 0\nf 1 2 3\n"},
  });
  const auto error = [&](const std::string& name, const ObjImportOptions& options = {}) {
    return import_obj_file(dir / name, options).status();
  };
  const absl::Status missing = error("missing.obj");
  EXPECT_EQ(missing.code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(missing.message()),
              StartsWith((dir / "missing.obj").string() + ": cannot open"));
  EXPECT_EQ(error(".").code(), absl::StatusCode::kFailedPrecondition);  // EISDIR

  const absl::Status zero = error("zero.obj");
  EXPECT_EQ(zero.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(zero.message()), StartsWith((dir / "zero.obj").string() + ": "));
  EXPECT_THAT(zero.message(), HasSubstr("line 4"));

  EXPECT_THAT(error("range.obj").message(),
              HasSubstr("line 4: \"f 1 2 9\": refers to vertex 9, but the file has 3 vertices"));
  EXPECT_THAT(error("vertices.obj").message(), HasSubstr("no faces to import"));
  EXPECT_THAT(error("flat.obj").message(), HasSubstr("all 1 faces are degenerate"));
  ObjImportOptions huge;
  huge.unit_scale = 1e6;
  EXPECT_THAT(error("far.obj", huge).message(), HasSubstr("beyond"));
  EXPECT_EQ(error("far.obj", huge).code(), absl::StatusCode::kInvalidArgument);
}

TEST(ImportObjFile, TheExampleOfficeBox) {
  const absl::StatusOr<ObjImport> imported =
      import_obj_file(fs::path(LUXBOUND_SOURCE_DIR) / "scenes/office-box.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  EXPECT_THAT(imported->warnings, IsEmpty());
  const v1::Scene& scene = imported->scene;
  EXPECT_THAT(ids_of(scene),
              ElementsAre("floor", "ceiling", "wall_south", "door", "wall_north", "wall_west",
                          "wall_east", "panels", "desk/wood", "desk/wood_dark"));
  EXPECT_NEAR(area_of(*find_surface(scene, "wall_south")), 5 * 3 - 0.9 * 2.1, 1e-12);
  EXPECT_EQ(find_surface(scene, "panels")->polygons_size(), 4);
  EXPECT_EQ(find_surface(scene, "panels")->exitance_lm_per_m2(), 10000);
  EXPECT_EQ(imported->stats.faces_triangulated, 1);
  EXPECT_THAT(api::validate_scene(scene), IsEmpty());
}

// Numbers that the OBJ reader would silently read as 0 (or keep as NaN or Infinity): each is
// an error naming the file, the line and the token.
TEST(ImportObjFile, BadVertexNumbersAreErrorsNamingTheLine) {
  const std::string tail = "v 1 0 0\nv 1 1 0\nf 1 2 3\n";
  const fs::path dir =
      write_files({{"nan.obj", "# a comment\nv nan 0 0\n" + tail},
                   {"inf.obj", "v 0 inf 0\n" + tail},
                   {"abc.obj", "v 0 0 abc\n" + tail},
                   {"short.obj", "v 0 0\n" + tail},
                   {"suffix.obj", "v 0 0 1.5x\n" + tail},
                   {"crlf.obj", "v 0 0 0\r\nv 1 0 0\r\nv 1 1 -inf\r\nf 1 2 3\r\n"}});
  const auto message = [&](const std::string& name) {
    const absl::Status status = import_obj_file(dir / name).status();
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << name;
    return std::string(status.message());
  };
  EXPECT_EQ(message("nan.obj"), (dir / "nan.obj").string() +
                                    ": line 2: \"v nan 0 0\": number 1 (\"nan\") is not a finite "
                                    "number");
  EXPECT_THAT(message("inf.obj"), HasSubstr("inf.obj: line 1: \"v 0 inf 0\": number 2 (\"inf\")"));
  EXPECT_THAT(message("abc.obj"), HasSubstr("line 1: \"v 0 0 abc\": number 3 (\"abc\") is not"));
  EXPECT_THAT(message("short.obj"),
              HasSubstr("line 1: \"v 0 0\": a vertex needs 3 coordinates (x y z), this one has 2"));
  EXPECT_THAT(message("suffix.obj"), HasSubstr("(\"1.5x\") is not a finite number"));
  EXPECT_THAT(message("crlf.obj"), HasSubstr("line 3: \"v 1 1 -inf\": number 3"));
}

TEST(ImportObjFile, AcceptsSignedExponentAndTinyNumbers) {
  const fs::path dir = write_files(
      {{"ok.obj", "v +0 -0.0 0e0\nv 1E0 .0 1e-400\nv 1. +1 0 # trailing comment\nf 1 2 3\n"}});
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "ok.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  EXPECT_EQ(imported->scene.surfaces(0).polygons(0).vertices(2).y(), 1);
}

TEST(ImportObjFile, BadMaterialNumbersAreErrorsNamingTheMtlLine) {
  const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl a\nf 1 2 3\n";
  const fs::path kd = write_files({{"a.obj", obj}, {"m.mtl", "newmtl a\nKd nan 0.5 0.5\n"}});
  const absl::Status kd_error = import_obj_file(kd / "a.obj").status();
  EXPECT_EQ(kd_error.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(kd_error.message(), (kd / "m.mtl").string() +
                                    ": line 2: \"Kd nan 0.5 0.5\": number 1 (\"nan\") is not a "
                                    "finite number");
}

TEST(ImportObjFile, InfiniteEmissionIsAnErrorNotADarkLuminaire) {
  const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl a\nf 1 2 3\n";
  const fs::path dir =
      write_files({{"a.obj", obj}, {"m.mtl", "newmtl a\nKd 0.5 0.5 0.5\nKe inf 1 1\n"}});
  EXPECT_THAT(import_obj_file(dir / "a.obj").status().message(),
              HasSubstr("m.mtl: line 3: \"Ke inf 1 1\": number 1 (\"inf\") is not a finite"));
  const fs::path one = write_files({{"a.obj", obj}, {"m.mtl", "newmtl a\nKd 0.8\n"}});
  EXPECT_THAT(import_obj_file(one / "a.obj").status().message(),
              HasSubstr("line 2: \"Kd 0.8\": Kd needs 3 numbers (r g b), this one has 1"));
}

TEST(ImportObjFile, MtllibOutsideTheObjFolderIsRefused) {
  const std::string geometry = "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n";
  const fs::path dir = write_files({{"up.obj", "mtllib ../../x.mtl\n" + geometry},
                                    {"abs.obj", "mtllib /etc/passwd\n" + geometry},
                                    {"down.obj", "mtllib sub/../m.mtl\n" + geometry},
                                    {"m.mtl", "newmtl a\nKd 0.5 0.5 0.5\n"}});
  const absl::Status up = import_obj_file(dir / "up.obj").status();
  EXPECT_EQ(up.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(up.message(), (dir / "up.obj").string() +
                              ": mtllib \"../../x.mtl\" is outside the OBJ file's folder: MTL "
                              "files must be in that folder or below it");
  EXPECT_THAT(import_obj_file(dir / "abs.obj").status().message(),
              HasSubstr("mtllib \"/etc/passwd\" is outside"));
  EXPECT_TRUE(import_obj_file(dir / "down.obj").ok());  // stays inside the folder
}

TEST(ImportObjFile, HugeFaceIndicesAreShownAsWritten) {
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\n";
  const fs::path dir = write_files({{"big.obj", vertices + "f 1 2 2147483648\n"},
                                    {"bigger.obj", vertices + "f 1 2 4294967297/1/1\n"},
                                    {"huge.obj", vertices + "f 1 2 99999999999999999999\n"},
                                    {"back.obj", vertices + "f -1 -2 -4\n"},
                                    {"word.obj", vertices + "f 1 2 x\n"}});
  const auto message = [&](const std::string& name) {
    return std::string(import_obj_file(dir / name).status().message());
  };
  EXPECT_THAT(message("big.obj"),
              HasSubstr("line 4: \"f 1 2 2147483648\": refers to vertex 2147483648, but the file "
                        "has 3 vertices"));
  EXPECT_THAT(message("bigger.obj"), HasSubstr("refers to vertex 4294967297, but"));
  EXPECT_THAT(message("huge.obj"),
              HasSubstr("vertex reference \"99999999999999999999\" is out of range"));
  EXPECT_THAT(message("back.obj"),
              HasSubstr("refers to vertex -4, but only 3 vertices precede the face"));
  EXPECT_THAT(message("word.obj"), HasSubstr("vertex reference \"x\" is not an integer"));
}

// Choice: a face of 1 or 2 vertices is skipped with a warning (as degenerate faces are), not
// an error, so that the rest of a large model still imports.
TEST(ImportObjFile, TwoVertexFaceIsSkippedWithAWarningNamingItsLine) {
  const fs::path dir = write_files({{"two.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2\nf 1 2 3\n"}});
  const absl::StatusOr<ObjImport> imported = import_obj_file(dir / "two.obj");
  ASSERT_TRUE(imported.ok()) << imported.status();
  EXPECT_EQ(imported->stats.short_faces, 1);
  EXPECT_EQ(imported->stats.polygons, 1);
  EXPECT_THAT(imported->warnings,
              testing::Contains("line 4: skipped face \"f 1 2\": 2 vertices, a face needs at "
                                "least 3"));
  EXPECT_THAT(imported->warnings, testing::Not(testing::Contains(HasSubstr("Degenerated"))));
}

}  // namespace
}  // namespace luxbound::client

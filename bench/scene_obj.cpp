#include "bench/scene_obj.h"

#include <cstdint>
#include <fstream>

namespace luxbound::bench {
namespace {

void write_vertex(std::ofstream& obj, const v1::Vec3& v) {
  obj << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
}

}  // namespace

bool write_scene_obj(const v1::Scene& scene, const std::filesystem::path& obj_path,
                     double exitance_per_ke) {
  std::filesystem::path mtl_path = obj_path;
  mtl_path.replace_extension(".mtl");
  std::ofstream obj(obj_path), mtl(mtl_path);
  obj.precision(17);
  mtl.precision(17);
  obj << "mtllib " << mtl_path.filename().string() << '\n';
  int64_t vertices = 0;  // written so far: OBJ indices count from 1 over the whole file
  for (const v1::Surface& s : scene.surfaces()) {
    const double ke = s.exitance_lm_per_m2() / exitance_per_ke;
    mtl << "newmtl " << s.id() << "\nKd " << s.reflectance() << ' ' << s.reflectance() << ' '
        << s.reflectance() << "\nKe " << ke << ' ' << ke << ' ' << ke << '\n';
    obj << "g " << s.id() << "\nusemtl " << s.id() << '\n';
    for (const v1::Polygon& p : s.polygons()) {
      for (const v1::Vec3& v : p.vertices()) write_vertex(obj, v);
      obj << 'f';
      for (int i = 0; i < p.vertices_size(); ++i) obj << ' ' << vertices + 1 + i;
      obj << '\n';
      vertices += p.vertices_size();
    }
    const v1::Mesh& mesh = s.mesh();
    for (const v1::Vec3& v : mesh.vertices()) write_vertex(obj, v);
    const int face_size = mesh.face_size() == 0 ? 3 : static_cast<int>(mesh.face_size());
    for (int f = 0; f + face_size <= mesh.indices_size(); f += face_size) {
      obj << 'f';
      for (int i = 0; i < face_size; ++i) obj << ' ' << vertices + 1 + mesh.indices(f + i);
      obj << '\n';
    }
    vertices += mesh.vertices_size();
  }
  return static_cast<bool>(obj) && static_cast<bool>(mtl);
}

}  // namespace luxbound::bench

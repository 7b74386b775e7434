# Illuminance maps (issue 5): plan and camera views of a solution with legend and isolux
# lines, encoded as PNG or EXR with OpenImageIO; camera rays with Embree. No gRPC or
# protobuf: the service and the CLI call render_map().
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)  # not OIIO's broken CMake config
find_package(embree 3 REQUIRED)

add_library(luxbound_render
  src/map_request.cpp
  src/names.cpp
  src/render_map.cpp
  src/colour_map_tables.cpp
  src/colour_scale.cpp
  src/nice_numbers.cpp
  src/quantity.cpp
  src/plane_frame.cpp
  src/plan_raster.cpp
  src/polygon_index.cpp
  src/smooth_field.cpp
  src/solution_lookup.cpp
  src/plan_view.cpp
  src/primary_rays.cpp
  src/camera_view.cpp
  src/luminaire_outline.cpp
  src/isolux.cpp
  src/canvas.cpp
  src/text.cpp
  src/map_colours.cpp
  src/isolux_drawing.cpp
  src/legend.cpp
  src/png_map.cpp
  src/encode.cpp
)
# Public headers as "luxbound/render/<name>.h"; internal ones as "render/src/<name>.h".
target_include_directories(luxbound_render PUBLIC include PRIVATE ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(luxbound_render
  PUBLIC luxbound_engine absl::status absl::statusor absl::strings
  PRIVATE PkgConfig::OIIO embree absl::str_format luxbound_flags)
luxbound_unity_build(luxbound_render SEPARATE src/camera_view.cpp)

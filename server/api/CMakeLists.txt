# The API's model, shared by the server and the command line: scene files (proto3 JSON), their
# validation with field paths and limits, the conversion of scenes and targets to the engine's
# model and of results back (with the luminaires as read and the EN 12464-1 verdict), control-character escaping and the built-in demo scene.
add_library(luxbound_api STATIC
  field_violation.cpp
  scene_json.cpp
  json_stream.cpp
  json_shape.cpp
  scene_validation.cpp
  area_model_check.cpp
  scene_conversion.cpp
  result_conversion.cpp
  lighting_requirements.cpp
  lighting_report.cpp
  result_from_proto.cpp
  demo_scene.cpp
  text_escape.cpp
)
# The demo office's photometric file, compiled in from its one source as a C++ string literal
# of \xHH escapes (read as hex: CMake's text read drops CR); a change to the file re-runs
# CMake.
set(demo_ies ${PROJECT_SOURCE_DIR}/scenes/luminaires/recessed-panel.ies)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${demo_ies})
file(READ ${demo_ies} LUXBOUND_RECESSED_PANEL_IES HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "\\\\x\\1" LUXBOUND_RECESSED_PANEL_IES
       "${LUXBOUND_RECESSED_PANEL_IES}")
configure_file(demo_photometry.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/server/api/demo_photometry.h @ONLY)

# Headers are included as "server/api/<name>.h".
target_include_directories(luxbound_api PUBLIC ${PROJECT_SOURCE_DIR}
                                               ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(luxbound_api
  PUBLIC luxbound_engine luxbound_proto absl::status absl::statusor absl::strings
  PRIVATE nlohmann_json::nlohmann_json luxbound_flags)
luxbound_unity_build(luxbound_api SEPARATE scene_validation.cpp lighting_requirements.cpp)

# The API's model, shared by the server and the command line: scene files (proto3 JSON), their
# validation with field paths and limits, the conversion of scenes and targets to the engine's
# model and of results back, control-character escaping and the built-in demo scene.
add_library(luxbound_api STATIC
  field_violation.cpp
  scene_json.cpp
  json_shape.cpp
  scene_validation.cpp
  area_model_check.cpp
  scene_conversion.cpp
  result_conversion.cpp
  result_from_proto.cpp
  demo_scene.cpp
  text_escape.cpp
)
# Headers are included as "server/api/<name>.h".
target_include_directories(luxbound_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(luxbound_api
  PUBLIC luxbound_engine luxbound_proto absl::status absl::statusor absl::strings
  PRIVATE nlohmann_json::nlohmann_json luxbound_flags)

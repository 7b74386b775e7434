# The client's core: scene files (proto3 JSON), their validation with field paths, and the
# conversion of scenes and targets to the engine's model. The luxbound CLI will build on it.
add_library(luxbound_client_core STATIC
  field_violation.cpp
  scene_json.cpp
  scene_validation.cpp
  scene_conversion.cpp
)
# Headers are included as "client/<name>.h".
target_include_directories(luxbound_client_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(luxbound_client_core
  PUBLIC luxbound_engine luxbound_proto absl::status absl::statusor absl::strings
  PRIVATE luxbound_flags)

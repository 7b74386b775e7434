# OBJ+MTL import (`luxbound import`), kept apart so that only the CLI links tinyobjloader.
# The _double build of the reader: coordinates are read as doubles, as the scene holds them.
find_package(tinyobjloader CONFIG REQUIRED)
add_library(luxbound_obj_import STATIC obj_import.cpp obj_text_check.cpp)
target_link_libraries(luxbound_obj_import
  PUBLIC luxbound_api luxbound_engine luxbound_proto absl::status absl::statusor
  PRIVATE tinyobjloader::tinyobjloader_double absl::strings luxbound_flags)
if(LUXBOUND_FUZZ)  # obj_import_fuzzer's code (cmake/sanitizers.cmake)
  target_compile_options(luxbound_obj_import PRIVATE -fsanitize=fuzzer-no-link)
endif()

# The luxbound command line: `luxbound solve` runs the engine in-process.
find_package(CLI11 CONFIG REQUIRED)
add_library(luxbound_cli STATIC
  criterion_names.cpp
  range_format.cpp
  text_table.cpp
  solve_summary.cpp
  lighting_report_text.cpp
  target_flags.cpp
  scene_source.cpp
  photometry_files.cpp
  solve_command.cpp
  import_command.cpp
  text_file.cpp
)
target_link_libraries(luxbound_cli
  PUBLIC luxbound_api luxbound_obj_import luxbound_engine luxbound_proto absl::status
         absl::strings absl::str_format
  PRIVATE CLI11::CLI11 luxbound_flags)
luxbound_unity_build(luxbound_cli)

# The service commands (submit, watch, result, cancel, delete, list, health): gRPC clients of
# luxbound-server.
find_package(gRPC CONFIG REQUIRED)
add_library(luxbound_service_cli STATIC
  service_channel.cpp
  job_format.cpp
  watch_command.cpp
  submit_command.cpp
  result_csv.cpp
  result_command.cpp
  job_commands.cpp
  health_command.cpp
  map_command.cpp
)
target_link_libraries(luxbound_service_cli
  PUBLIC luxbound_cli luxbound_service_proto luxbound_health_proto gRPC::grpc++ absl::status
         absl::strings absl::str_format absl::time
  PRIVATE CLI11::CLI11 luxbound_flags)
luxbound_unity_build(luxbound_service_cli)

add_executable(luxbound luxbound_main.cpp)
target_link_libraries(luxbound PRIVATE luxbound_service_cli luxbound_cli CLI11::CLI11
                                       luxbound_flags)

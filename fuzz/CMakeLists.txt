# libFuzzer targets (fuzz/README.md). Every target's code is compiled once (<name>_code) and
# linked twice:
# - <name>_replay, in every tree: the target's code with replay_main.cpp, run by ctest on its
#   seed corpus (fuzz/corpus/<name>) and the inputs of every crash found (tests/fuzz/<name>);
# - <name>, with LUXBOUND_FUZZ only: the libFuzzer binary that `make fuzz` runs.
# SOURCES: more sources to compile in; LIBS: the libraries to link.
luxbound_fuzz_coverage()
function(luxbound_fuzz_target name src)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "" "SOURCES;LIBS")
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/${name})
    list(APPEND inputs ${PROJECT_SOURCE_DIR}/tests/fuzz/${name})
  endif()
  # The target's code, compiled once for both binaries (they differ only in how they link).
  add_library(${name}_code OBJECT ${src} ${ARG_SOURCES})
  target_link_libraries(${name}_code PUBLIC ${ARG_LIBS} PRIVATE luxbound_flags)
  target_include_directories(${name}_code PRIVATE ${PROJECT_SOURCE_DIR}
                                                  ${PROJECT_SOURCE_DIR}/tests)
  add_executable(${name}_replay replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${name}_code luxbound_flags)
  add_test(NAME fuzz_replay_${name} COMMAND ${name}_replay ${inputs})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz)
  if(LUXBOUND_FUZZ)
    add_executable(${name} $<TARGET_OBJECTS:${name}_code>)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

luxbound_fuzz_target(scene_json_fuzzer scene_json_fuzzer.cpp LIBS luxbound_api)
luxbound_fuzz_target(obj_import_fuzzer obj_import_fuzzer.cpp LIBS luxbound_obj_import)
luxbound_fuzz_target(ff_request_fuzzer ff_request_fuzzer.cpp
                     SOURCES ${PROJECT_SOURCE_DIR}/server/tools/ff_request.cpp
                             ${PROJECT_SOURCE_DIR}/server/tools/ff_evaluate.cpp
                             ${PROJECT_SOURCE_DIR}/server/tools/line_reader.cpp
                     LIBS luxbound_engine nlohmann_json::nlohmann_json absl::status
                          absl::statusor absl::strings)
luxbound_fuzz_target(photometry_fuzzer photometry_fuzzer.cpp LIBS luxbound_photometry)
luxbound_fuzz_target(service_request_fuzzer service_request_fuzzer.cpp LIBS luxbound_service)

# Tests of client/ (scene files, validation, conversion): one binary per source.
function(luxbound_client_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE luxbound_client_core luxbound_proto luxbound_engine
                                        luxbound_flags GTest::gmock GTest::gtest_main)
  # The shared reference scenes (../shared beside the clone, in CI too).
  target_compile_definitions(${name} PRIVATE LUXBOUND_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

luxbound_client_test(scene_json_test scene_json_test.cpp)
luxbound_client_test(scene_validation_test scene_validation_test.cpp)
luxbound_client_test(scene_conversion_test scene_conversion_test.cpp)

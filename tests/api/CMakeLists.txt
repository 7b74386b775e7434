# Tests of server/api/ (scene files, validation, conversion, escaping, the demo scene): one
# binary per source.
function(luxbound_api_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE luxbound_api luxbound_proto luxbound_engine
                                        luxbound_flags GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # The shared reference scenes (../shared beside the clone, in CI too) and this tree's.
  target_compile_definitions(${name} PRIVATE LUXBOUND_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                                             LUXBOUND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  luxbound_test_pch(${name} proto_gtest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

luxbound_api_test(scene_json_test scene_json_test.cpp)
luxbound_api_test(json_stream_test json_stream_test.cpp)
luxbound_api_test(json_shape_test json_shape_test.cpp)
luxbound_api_test(scene_validation_test scene_validation_test.cpp)
luxbound_api_test(scene_conversion_test scene_conversion_test.cpp)
luxbound_api_test(result_conversion_test result_conversion_test.cpp)
luxbound_api_test(result_from_proto_test result_from_proto_test.cpp)
luxbound_api_test(lighting_requirements_test lighting_requirements_test.cpp)
luxbound_api_test(lighting_report_test lighting_report_test.cpp)
luxbound_api_test(demo_scene_test demo_scene_test.cpp)
luxbound_api_test(text_escape_test text_escape_test.cpp)

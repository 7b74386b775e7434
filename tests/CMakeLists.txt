find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per source under test, mirroring server/engine/src.
function(luxbound_test name src)
  add_executable(${name} ${src} ${ARGN})
  target_link_libraries(${name} PRIVATE luxbound_engine luxbound_flags GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/server/engine
                                             ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

luxbound_test(polygon_test engine/math/polygon_test.cpp)
luxbound_test(point_form_factor_test engine/formfactor/point_form_factor_test.cpp)
luxbound_test(form_factor_bounds_test engine/bounds/form_factor_bounds_test.cpp)
luxbound_test(bound_validity_sweep_test engine/bounds/bound_validity_sweep_test.cpp)
luxbound_test(concavity_counterexample_test engine/bounds/concavity_counterexample_test.cpp)

add_subdirectory(tools)

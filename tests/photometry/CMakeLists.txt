# Tests of server/photometry/: one binary per source, against evaluations written here.
function(luxbound_photometry_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE luxbound_photometry luxbound_flags GTest::gmock
                                        GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/server/photometry
                                             ${PROJECT_SOURCE_DIR}/tests)
  luxbound_test_pch(${name} gtest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

luxbound_photometry_test(intensity_distribution_test intensity_distribution_test.cpp)
luxbound_photometry_test(ies_parser_test ies_parser_test.cpp)
luxbound_photometry_test(ldt_parser_test ldt_parser_test.cpp)
luxbound_photometry_test(photometric_summary_test photometric_summary_test.cpp)
luxbound_photometry_test(luminous_opening_test luminous_opening_test.cpp)

# luxbound-ff end-to-end tests (owned by the CLI work): run the built binary on fixed input.
add_executable(luxbound_ff_test luxbound_ff_test.cpp)
target_link_libraries(luxbound_ff_test
  PRIVATE luxbound_engine luxbound_flags nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(luxbound_ff_test PRIVATE LUXBOUND_FF_PATH="$<TARGET_FILE:luxbound-ff>")
add_dependencies(luxbound_ff_test luxbound-ff)
luxbound_test_pch(luxbound_ff_test gtest)
gtest_discover_tests(luxbound_ff_test DISCOVERY_TIMEOUT 60)

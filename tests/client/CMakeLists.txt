# Tests of client/ (the luxbound command line): one binary per source.
# Extra arguments are more libraries to link (luxbound_cli for the command's parts).
function(luxbound_client_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${ARGN} luxbound_api luxbound_proto
                                        luxbound_engine luxbound_flags GTest::gmock
                                        GTest::gtest_main)
  # The shared reference scenes (../shared beside the clone, in CI too) and this tree's.
  target_compile_definitions(${name} PRIVATE LUXBOUND_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                                             LUXBOUND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  luxbound_test_pch(${name} proto_gtest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

luxbound_client_test(range_format_test range_format_test.cpp luxbound_cli)


# End-to-end: runs the built luxbound binary (the demo solve takes a few seconds).
add_executable(luxbound_cli_test luxbound_cli_test.cpp)
target_link_libraries(luxbound_cli_test PRIVATE luxbound_api luxbound_proto luxbound_flags
                                                GTest::gmock GTest::gtest_main)
target_compile_definitions(luxbound_cli_test
                           PRIVATE LUXBOUND_PATH="$<TARGET_FILE:luxbound>"
                                   LUXBOUND_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
add_dependencies(luxbound_cli_test luxbound)
luxbound_test_pch(luxbound_cli_test proto_gtest)
gtest_discover_tests(luxbound_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# OBJ+MTL import: the library on files in a temporary directory, then the binary end to end
# (import, then solve what it wrote). Neither reads ../shared.
luxbound_client_test(obj_import_test obj_import_test.cpp luxbound_obj_import)
add_executable(luxbound_import_cli_test luxbound_import_cli_test.cpp)
target_link_libraries(luxbound_import_cli_test PRIVATE luxbound_api luxbound_proto
                                                       luxbound_flags GTest::gmock
                                                       GTest::gtest_main)
target_compile_definitions(luxbound_import_cli_test
                           PRIVATE LUXBOUND_PATH="$<TARGET_FILE:luxbound>"
                                   LUXBOUND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(luxbound_import_cli_test luxbound)
luxbound_test_pch(luxbound_import_cli_test proto_gtest)
gtest_discover_tests(luxbound_import_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# End-to-end: the service commands (submit, watch, result, cancel, delete, list, health)
# against the built luxbound-server on loopback, one server per test.
add_executable(luxbound_service_cli_test luxbound_service_cli_test.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)  # decoding `luxbound map` output
target_link_libraries(luxbound_service_cli_test PRIVATE luxbound_proto luxbound_flags GTest::gmock
                                                        GTest::gtest_main PkgConfig::OIIO)
target_include_directories(luxbound_service_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(luxbound_service_cli_test
                           PRIVATE LUXBOUND_PATH="$<TARGET_FILE:luxbound>"
                                   LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
add_dependencies(luxbound_service_cli_test luxbound luxbound-server)
luxbound_test_pch(luxbound_service_cli_test proto_gtest)
gtest_discover_tests(luxbound_service_cli_test DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120 LABELS service)

# End-to-end: TLS, mutual TLS, bearer tokens, tenants and quotas with the real binaries
# (throwaway certificates from the openssl command).
add_executable(luxbound_secure_cli_test luxbound_secure_cli_test.cpp)
target_link_libraries(luxbound_secure_cli_test PRIVATE luxbound_flags GTest::gmock
                                                       GTest::gtest_main absl::strings)
target_include_directories(luxbound_secure_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(luxbound_secure_cli_test
                           PRIVATE LUXBOUND_PATH="$<TARGET_FILE:luxbound>"
                                   LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
add_dependencies(luxbound_secure_cli_test luxbound luxbound-server)
luxbound_test_pch(luxbound_secure_cli_test gtest)
gtest_discover_tests(luxbound_secure_cli_test DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 180 LABELS service)

# Photometric luminaires through the command line (issue 15).
add_executable(luxbound_photometry_cli_test luxbound_photometry_cli_test.cpp)
target_link_libraries(luxbound_photometry_cli_test PRIVATE luxbound_flags GTest::gmock
                                                           GTest::gtest_main absl::strings)
target_include_directories(luxbound_photometry_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(luxbound_photometry_cli_test
                           PRIVATE LUXBOUND_PATH="$<TARGET_FILE:luxbound>"
                                   LUXBOUND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(luxbound_photometry_cli_test luxbound)
luxbound_test_pch(luxbound_photometry_cli_test gtest)
gtest_discover_tests(luxbound_photometry_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

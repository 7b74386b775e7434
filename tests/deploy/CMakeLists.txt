# The deployment files (deploy/) checked against the luxbound-server they deploy.
find_package(yaml-cpp REQUIRED)
add_executable(deploy_manifests_test deploy_manifests_test.cpp)
target_link_libraries(deploy_manifests_test PRIVATE yaml-cpp luxbound_flags GTest::gmock
                                                    GTest::gtest_main)
target_compile_definitions(deploy_manifests_test
                           PRIVATE LUXBOUND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                   LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
add_dependencies(deploy_manifests_test luxbound-server)
luxbound_test_pch(deploy_manifests_test gtest)
gtest_discover_tests(deploy_manifests_test DISCOVERY_TIMEOUT 60)

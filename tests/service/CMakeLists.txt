# Tests of server/service/: unit tests of its parts, in-process tests of the gRPC service, and
# end-to-end tests of the luxbound-server binary. All carry the ctest label "service".
function(luxbound_service_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE luxbound_service luxbound_flags GTest::gmock
                                        GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  luxbound_test_pch(${name} grpc_gtest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS service ${ARGN})
endfunction()

luxbound_service_test(sqlite_job_store_test sqlite_job_store_test.cpp)
luxbound_service_test(database_url_test database_url_test.cpp)

# The store behaviour suite against SQLite and PostgreSQL. Each test process starts its own
# PostgreSQL (postgres_test_server.h, about 1 s), so the PostgreSQL cases run in one process
# each binary rather than one process per case.
function(luxbound_postgres_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE luxbound_service luxbound_flags GTest::gmock
                                        GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  luxbound_test_pch(${name} grpc_gtest)
endfunction()
luxbound_postgres_test(job_store_test job_store_test.cpp)
gtest_discover_tests(job_store_test DISCOVERY_TIMEOUT 60 TEST_FILTER "*/sqlite"
                     PROPERTIES LABELS service)
add_test(NAME job_store_test.postgresql COMMAND job_store_test --gtest_filter=*/postgresql)
luxbound_postgres_test(postgres_job_store_test postgres_job_store_test.cpp)
add_test(NAME postgres_job_store_test COMMAND postgres_job_store_test)
# End to end: three luxbound-server replicas over one PostgreSQL, one killed mid-job.
luxbound_postgres_test(replicas_e2e_test replicas_e2e_test.cpp)
target_compile_definitions(replicas_e2e_test
                           PRIVATE LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
add_dependencies(replicas_e2e_test luxbound-server)
add_test(NAME replicas_e2e_test COMMAND replicas_e2e_test)
set_tests_properties(job_store_test.postgresql postgres_job_store_test replicas_e2e_test
                     PROPERTIES LABELS "service;postgresql" TIMEOUT 120
                                SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
# 10 s in the gcc tree, 43 s under the sanitizers, and declared near the end: a high COST
# makes ctest start it first rather than run it alone at the end of a clean run.
set_tests_properties(replicas_e2e_test PROPERTIES COST 1000)
luxbound_service_test(store_integrity_test store_integrity_test.cpp)
luxbound_service_test(store_write_monitor_test store_write_monitor_test.cpp)
luxbound_service_test(stream_result_rpc_test stream_result_rpc_test.cpp)
luxbound_service_test(page_token_test page_token_test.cpp)
luxbound_service_test(eta_test eta_test.cpp)
luxbound_service_test(job_events_test job_events_test.cpp)
luxbound_service_test(job_id_test job_id_test.cpp)
luxbound_service_test(logging_test logging_test.cpp)
luxbound_service_test(lighting_analysis_service_test lighting_analysis_service_test.cpp)
luxbound_service_test(lighting_analysis_service_tenants_test
                      lighting_analysis_service_tenants_test.cpp)
luxbound_service_test(tenant_tokens_test tenant_tokens_test.cpp)
luxbound_service_test(token_hash_test token_hash_test.cpp)
luxbound_service_test(bearer_auth_test bearer_auth_test.cpp)
luxbound_service_test(tenant_quotas_test tenant_quotas_test.cpp)
luxbound_service_test(server_credentials_test server_credentials_test.cpp)
# GCC 12 reports a false -Warray-bounds (memcpy in char_traits.h) on std::string(n, c) + a
# literal in these two when the standard headers come through the PCH: outside a PCH the
# warning is silenced as a system header's. They compile without it.
set_target_properties(token_hash_test tenant_tokens_test PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)

# End-to-end: runs the built luxbound-server (each test takes a few seconds).
luxbound_service_test(luxbound_server_e2e_test luxbound_server_e2e_test.cpp TIMEOUT 120)
target_compile_definitions(luxbound_server_e2e_test
                           PRIVATE LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
add_dependencies(luxbound_server_e2e_test luxbound-server)

# A measuring program against the real server binary (no test runs these: CI leaves them out,
# LUXBOUND_TOOLS=OFF).
function(luxbound_service_tool name src)
  if(NOT LUXBOUND_TOOLS)
    return()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE luxbound_service luxbound_flags)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
  add_dependencies(${name} luxbound-server)
endfunction()

# Not a test: measures throughput, submit latency and restart recovery for
# server/service/README.md (`build/bin/luxbound-service-measure [RUNS]`). No test runs it,
# nor luxbound-fault-run below: CI leaves both out (LUXBOUND_TOOLS=OFF).
luxbound_service_tool(luxbound-service-measure service_measure.cpp)

# RenderMap: decodes the streamed maps back with OpenImageIO.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
luxbound_service_test(render_map_rpc_test render_map_rpc_test.cpp)
target_link_libraries(render_map_rpc_test PRIVATE PkgConfig::OIIO)

# End-to-end: a full disk (RLIMIT_FSIZE lowered and raised with prlimit, no root needed).
luxbound_service_test(luxbound_server_disk_full_e2e_test luxbound_server_disk_full_e2e_test.cpp
                      TIMEOUT 120)
target_compile_definitions(luxbound_server_disk_full_e2e_test
                           PRIVATE LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
add_dependencies(luxbound_server_disk_full_e2e_test luxbound-server)

# End-to-end: kill -9 at random moments with restarts (kill_restart_faults.h); a short run
# here, the long one by hand: `build/bin/luxbound-fault-run --kills 20`.
luxbound_service_test(kill_restart_faults_test kill_restart_faults_test.cpp TIMEOUT 180)
target_compile_definitions(kill_restart_faults_test
                           PRIVATE LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
add_dependencies(kill_restart_faults_test luxbound-server)
luxbound_service_tool(luxbound-fault-run fault_run.cpp)

# WatchJob on the callback API: in-process (a job held QUEUED, changed by the test) and end to
# end (hundreds of streams on the real server, its threads read from /proc).
luxbound_service_test(watch_job_reactor_test watch_job_reactor_test.cpp)
luxbound_service_test(watch_job_e2e_test watch_job_e2e_test.cpp TIMEOUT 120)
target_compile_definitions(watch_job_e2e_test
                           PRIVATE LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
add_dependencies(watch_job_e2e_test luxbound-server)

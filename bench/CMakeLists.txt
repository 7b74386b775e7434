# Benchmarks: two Google Benchmark programs and the speed-against-error harness. `make bench`
# runs all three; see bench/README.md.
find_package(benchmark REQUIRED)

function(luxbound_bench name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE luxbound_engine luxbound_flags benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endfunction()

luxbound_bench(luxbound-bench-formfactor form_factor_bench.cpp)
luxbound_bench(luxbound-bench-bounds bounds_bench.cpp)

# Speed against error of the solver: a plain program, not Google Benchmark (README.md).
add_executable(luxbound-bench-speed-vs-error speed_vs_error.cpp)
target_link_libraries(luxbound-bench-speed-vs-error
  PRIVATE luxbound_api luxbound_engine luxbound_flags)
target_compile_definitions(luxbound-bench-speed-vs-error PRIVATE
  LUXBOUND_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  LUXBOUND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LUXBOUND_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Scaling with the number of polygons on generated furnished offices (README.md).
add_executable(luxbound-bench-scaling scaling.cpp furnished_office.cpp scene_obj.cpp)
target_link_libraries(luxbound-bench-scaling
  PRIVATE luxbound_api luxbound_engine luxbound_flags)

# Load and WatchJob stream capacity of the real luxbound-server (bench/README.md, `make load`).
find_package(CLI11 CONFIG REQUIRED)
add_executable(luxbound-load load/load_generator.cpp load/proc_status.cpp
                             load/server_sampler.cpp load/stream_hold.cpp)
target_link_libraries(luxbound-load PRIVATE luxbound_service CLI11::CLI11 luxbound_flags)
target_include_directories(luxbound-load PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(luxbound-load
                           PRIVATE LUXBOUND_SERVER_PATH="$<TARGET_FILE:luxbound-server>")
add_dependencies(luxbound-load luxbound-server)

# Initial links the cluster tree would leave on the furnished offices (README.md, issue 14).
add_executable(luxbound-bench-cluster-links cluster_links.cpp furnished_office.cpp)
target_link_libraries(luxbound-bench-cluster-links
  PRIVATE luxbound_api luxbound_engine luxbound_flags)
target_include_directories(luxbound-bench-cluster-links PRIVATE ${PROJECT_SOURCE_DIR}/server/engine)

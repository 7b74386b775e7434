# Microbenchmarks (Google Benchmark). `make bench` runs both binaries; see bench/README.md.
find_package(benchmark REQUIRED)

function(luxbound_bench name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE luxbound_engine luxbound_flags benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endfunction()

luxbound_bench(luxbound-bench-formfactor form_factor_bench.cpp)
luxbound_bench(luxbound-bench-bounds bounds_bench.cpp)

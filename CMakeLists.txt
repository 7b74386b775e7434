cmake_minimum_required(VERSION 3.25)
project(luxbound VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Our own warnings and floating-point rules. Never -ffast-math: the bounds depend on
# IEEE semantics. -ffp-contract=off keeps FMA contraction from changing results between
# builds and machines.
add_library(luxbound_flags INTERFACE)
target_compile_options(luxbound_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                -ffp-contract=off -fno-fast-math)

include(cmake/sanitizers.cmake)
include(cmake/build_speed.cmake)

find_package(absl CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

enable_testing()

add_subdirectory(proto)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(tests)
add_subdirectory(fuzz)
option(LUXBOUND_BENCH "Build the Google Benchmark programs" ON)
if(LUXBOUND_BENCH)
  add_subdirectory(bench)
endif()
include(cmake/sanitize_tests.cmake)

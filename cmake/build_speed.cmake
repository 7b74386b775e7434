# Build time. CI builds two full trees (gcc, and clang with the sanitizers) on 2 cores; most
# of their compile time is gRPC, protobuf and gtest headers parsed and their inline code
# generated again in every translation unit (fuzz/README.md, "Time", has the measurements).
# Each lever has an option, so a build can be compared without it.

# The programs no test runs (luxbound-service-measure, luxbound-fault-run; the benchmarks
# have LUXBOUND_BENCH): CI builds neither.
option(LUXBOUND_TOOLS "Build the measuring programs that no test runs" ON)

# lld links a test binary in about an eighth of ld.bfd's time (gold: a fifth, but it warns
# about ASan's local symbols). Debian's `lld` is lld 14, clang-14's own
# (deploy/debian-build-packages.txt); without it, gold (binutils). Empty: the compiler's
# default linker.
find_program(LUXBOUND_LD_LLD ld.lld)
if(LUXBOUND_LD_LLD)
  set(luxbound_default_linker lld)
else()
  set(luxbound_default_linker gold)
endif()
set(LUXBOUND_LINKER ${luxbound_default_linker}
    CACHE STRING "Linker for -fuse-ld= (empty: the compiler's default)")
if(LUXBOUND_LINKER)
  add_link_options(-fuse-ld=${LUXBOUND_LINKER})
endif()

# Unity builds of the libraries whose sources share heavy headers: each batch of 8 sources is
# one translation unit, so those headers are parsed and their inline code generated once a
# batch. luxbound_unity_build(<target> [SEPARATE <source>...]): the SEPARATE sources define
# file-local names (unnamed namespace) that another source of the target defines too, so
# they stay translation units of their own. A clash not listed is a compile error, never a
# silent change. The engine stays out: its numerical code is compiled as written, one file
# at a time.
option(LUXBOUND_UNITY "Unity builds of the libraries with many sources" ON)
function(luxbound_unity_build target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SEPARATE")
  if(LUXBOUND_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    if(ARG_SEPARATE)
      set_source_files_properties(${ARG_SEPARATE} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endif()
endfunction()

# Precompiled headers shared by test executables (one source each, so a PCH of their own
# would not pay): one PCH per family, built once by a donor target with the family's usage
# requirements, and reused (REUSE_FROM) by every test of the family.
# - gtest: gtest, gmock and the standard headers the tests use;
# - proto_gtest: those and the scene and solution protos (the API model's tests);
# - grpc_gtest: those, gRPC and the service's protos (the service's tests).
option(LUXBOUND_PCH "Precompiled gtest, protobuf and gRPC headers for the tests" ON)
set(luxbound_pch_gtest_headers
    <gmock/gmock.h> <gtest/gtest.h> <algorithm> <array> <cmath> <cstdint> <functional>
    <limits> <map> <memory> <optional> <random> <sstream> <string> <vector>)
set(luxbound_pch_gtest_libs)
set(luxbound_pch_proto_gtest_headers ${luxbound_pch_gtest_headers} <luxbound/v1/scene.pb.h>
    <luxbound/v1/solution.pb.h>)
set(luxbound_pch_proto_gtest_libs luxbound_proto)
set(luxbound_pch_grpc_gtest_headers ${luxbound_pch_proto_gtest_headers} <grpcpp/grpcpp.h>
    <luxbound/v1/service.grpc.pb.h>)
set(luxbound_pch_grpc_gtest_libs luxbound_service_proto)

# luxbound_test_pch(<target> <family>): <target> uses the family's PCH. Its compile flags
# must be the donor's (gcc ignores the PCH with a -Winvalid-pch warning, clang refuses it);
# more -D macros are fine as long as the headers do not use them.
function(luxbound_test_pch target family)
  if(NOT LUXBOUND_PCH)
    return()
  endif()
  set(donor luxbound_pch_${family})
  if(NOT TARGET ${donor})
    add_library(${donor} OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_donor.cpp)
    target_link_libraries(${donor} PRIVATE luxbound_flags GTest::gmock GTest::gtest_main
                                           ${luxbound_pch_${family}_libs})
    target_precompile_headers(${donor} PRIVATE ${luxbound_pch_${family}_headers})
  endif()
  target_precompile_headers(${target} REUSE_FROM ${donor})
endfunction()

# ccache caches a PCH user only with this sloppiness (ccache's manual, "Precompiled headers";
# without it every test compile is uncacheable): a ccache launcher gets it here.
if(LUXBOUND_PCH AND CMAKE_CXX_COMPILER_LAUNCHER MATCHES "(^|/)ccache$")
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()

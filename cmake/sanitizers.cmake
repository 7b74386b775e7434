# Sanitizer and fuzzing builds (a separate clang tree; see fuzz/README.md).
# LUXBOUND_SANITIZE: everything built here runs under AddressSanitizer and
# UndefinedBehaviorSanitizer; any report aborts the process, so it fails its test.
# LUXBOUND_FUZZ: also the libFuzzer targets of fuzz/ (clang only), with our code instrumented
# for coverage; it implies LUXBOUND_SANITIZE, so one tree serves both.
option(LUXBOUND_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LUXBOUND_FUZZ "Build the libFuzzer targets (clang; implies LUXBOUND_SANITIZE)" OFF)

if(LUXBOUND_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LUXBOUND_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(LUXBOUND_SANITIZE ON)
endif()

# luxbound_fuzz_coverage(): in a LUXBOUND_FUZZ tree, the code of the calling directory (and
# the directories it adds after) is instrumented for libFuzzer's coverage: the code the fuzz
# targets reach (proto/, server/, fuzz/; the OBJ import of client/ per target). The tests and
# the command line are not fuzzed, and compile about 15% faster without it.
macro(luxbound_fuzz_coverage)
  if(LUXBOUND_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endmacro()

if(LUXBOUND_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

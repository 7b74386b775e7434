// Invariant checks inside fuzz targets: a broken promise of the code under test aborts, which
// libFuzzer reports as a crash and saves the input, and which fails the corpus replay test.
#pragma once

#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(condition, what)                                                 \
  do {                                                                              \
    if (!(condition)) {                                                             \
      std::fprintf(stderr, "%s:%d: fuzz check failed: %s (%s)\n", __FILE__, __LINE__, \
                   #condition, what);                                               \
      std::abort();                                                                 \
    }                                                                               \
  } while (false)

// A private folder for the files a fuzz target writes (tmpfs when there is one), made once
// per process and reused by every input.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <string>

namespace luxbound::fuzz {

inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const std::string base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
    std::string pattern = base + "/luxbound-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) abort();
    return std::filesystem::path(pattern);
  }();
  return dir;
}

}  // namespace luxbound::fuzz

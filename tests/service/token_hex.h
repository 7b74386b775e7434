// Tests write tokens files: a hash as the 64 lowercase hexadecimal digits the file holds.
#pragma once

#include <string>

#include "server/service/token_hash.h"

namespace luxbound::service {

inline std::string hex(const TokenHash& hash) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (uint8_t b : hash) {
    out.push_back(kDigits[b >> 4]);
    out.push_back(kDigits[b & 15]);
  }
  return out;
}

}  // namespace luxbound::service

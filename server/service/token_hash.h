// SHA-256 of bearer tokens (OpenSSL's EVP API) and their constant-time comparison: the tokens
// file stores only hashes, so a leaked file does not leak a usable token.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace luxbound::service {

using TokenHash = std::array<uint8_t, 32>;

// SHA-256 of `token`'s bytes.
TokenHash sha256(std::string_view token);

// The 64 hexadecimal digits (either case) as a hash; nullopt if `hex` is anything else.
std::optional<TokenHash> parse_token_hash(std::string_view hex);

// Equal or not, in time independent of where the hashes differ (CRYPTO_memcmp).
bool same_hash(const TokenHash& a, const TokenHash& b);

}  // namespace luxbound::service

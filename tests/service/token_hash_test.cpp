#include "server/service/token_hash.h"

#include <gtest/gtest.h>

namespace luxbound::service {
namespace {

TEST(TokenHash, Sha256MatchesTheStandardTestVector) {
  // FIPS 180-2, appendix B.1: SHA-256("abc").
  const std::optional<TokenHash> expected =
      parse_token_hash("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  ASSERT_TRUE(expected.has_value());
  EXPECT_EQ(sha256("abc"), *expected);
  EXPECT_NE(sha256("abd"), *expected);
}

TEST(TokenHash, ParsesEitherCaseAndRefusesAnythingElse) {
  const std::string lower(64, 'a'), upper(64, 'A');
  EXPECT_EQ(parse_token_hash(lower), parse_token_hash(upper));
  EXPECT_FALSE(parse_token_hash(std::string(63, 'a')).has_value());
  EXPECT_FALSE(parse_token_hash(std::string(65, 'a')).has_value());
  EXPECT_FALSE(parse_token_hash(std::string(63, 'a') + "g").has_value());
  EXPECT_FALSE(parse_token_hash("").has_value());
}

TEST(TokenHash, SameHashComparesEveryByte) {
  TokenHash a = sha256("x"), b = a;
  EXPECT_TRUE(same_hash(a, b));
  b.back() ^= 1;
  EXPECT_FALSE(same_hash(a, b));
  b = a;
  b.front() ^= 0x80;
  EXPECT_FALSE(same_hash(a, b));
}

}  // namespace
}  // namespace luxbound::service

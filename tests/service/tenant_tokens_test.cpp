#include "server/service/tenant_tokens.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "temp_dir.h"
#include "token_hex.h"

namespace luxbound::service {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string line(const std::string& tenant, const std::string& token) {
  return tenant + " " + hex(sha256(token)) + "\n";
}

TEST(ParseTokens, ReadsTenantsAndHashesSkippingCommentsAndBlankLines) {
  const std::string text =
      "# comment\n\n" + line("acme", "t1") + "  \t" + line("acme", "t2") + line("globex", "t3");
  absl::StatusOr<std::vector<TenantToken>> tokens = parse_tokens(text, "tokens");
  ASSERT_TRUE(tokens.ok()) << tokens.status();
  ASSERT_EQ(tokens->size(), 3u);
  EXPECT_EQ((*tokens)[0].tenant, "acme");
  EXPECT_EQ((*tokens)[2].tenant, "globex");
  EXPECT_EQ((*tokens)[2].hash, sha256("t3"));
}

TEST(ParseTokens, ABadLineNamesFileAndLineButNeverEchoesIt) {
  const std::string secret = "my-secret-token-pasted-by-mistake";
  absl::StatusOr<std::vector<TenantToken>> tokens =
      parse_tokens(line("acme", "t1") + "acme " + secret + "\n", "/etc/tokens");
  ASSERT_FALSE(tokens.ok());
  EXPECT_EQ(tokens.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(tokens.status().message(), HasSubstr("/etc/tokens line 2"));
  EXPECT_THAT(tokens.status().message(), HasSubstr("SHA-256"));
  EXPECT_THAT(tokens.status().message(), Not(HasSubstr(secret)));

  for (const std::string& bad :
       {std::string("only-one-field\n"), "acme " + hex(sha256("a")) + " extra\n",
        "bad/tenant " + hex(sha256("a")) + "\n", std::string(65, 'x') + " " + hex(sha256("a")),
        line("a", "same") + line("b", "same"), "zero " + std::string(64, '0')}) {
    EXPECT_FALSE(parse_tokens(bad, "f").ok()) << bad;
  }
}

class TenantTokensTest : public ::testing::Test {
 protected:
  void write(const std::string& text) {
    // A new file renamed into place, as an editor or a Kubernetes secret update does.
    const std::string tmp = path_ + ".tmp";
    std::ofstream(tmp) << text;
    std::filesystem::rename(tmp, path_);
  }

  testing::TempDir dir_;
  std::string path_ = (dir_.path() / "tokens").string();
};

TEST_F(TenantTokensTest, MapsTokensToTenants) {
  write(line("acme", "a-token") + line("globex", "g-token"));
  absl::StatusOr<std::unique_ptr<TenantTokens>> tokens = TenantTokens::load(path_);
  ASSERT_TRUE(tokens.ok()) << tokens.status();
  EXPECT_EQ((*tokens)->tenant_of("a-token"), "acme");
  EXPECT_EQ((*tokens)->tenant_of("g-token"), "globex");
  EXPECT_EQ((*tokens)->tenant_of("a-token "), std::nullopt);
  EXPECT_EQ((*tokens)->tenant_of(""), std::nullopt);
  EXPECT_EQ((*tokens)->tenant_of(hex(sha256("a-token"))), std::nullopt);
}

TEST_F(TenantTokensTest, AMissingOrBadFileIsAStartUpError) {
  EXPECT_FALSE(TenantTokens::load(path_).ok());
  write("nonsense\n");
  EXPECT_EQ(TenantTokens::load(path_).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(TenantTokensTest, ReloadsWhenTheFileChangesAndKeepsTheOldTokensOnABadFile) {
  write(line("acme", "old"));
  absl::StatusOr<std::unique_ptr<TenantTokens>> loaded = TenantTokens::load(path_);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  TenantTokens& tokens = **loaded;
  absl::StatusOr<bool> changed = tokens.reload_if_changed();
  ASSERT_TRUE(changed.ok());
  EXPECT_FALSE(*changed);

  write(line("acme", "new") + line("initech", "third"));
  changed = tokens.reload_if_changed();
  ASSERT_TRUE(changed.ok()) << changed.status();
  EXPECT_TRUE(*changed);
  EXPECT_EQ(tokens.tenant_of("old"), std::nullopt);  // revoked
  EXPECT_EQ(tokens.tenant_of("new"), "acme");
  EXPECT_EQ(tokens.tenant_of("third"), "initech");

  write("broken line\n");
  EXPECT_FALSE(tokens.reload_if_changed().ok());
  EXPECT_EQ(tokens.tenant_of("new"), "acme");  // still in force
  EXPECT_EQ(tokens.size(), 2u);
}

}  // namespace
}  // namespace luxbound::service

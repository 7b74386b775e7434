#include "server/service/server_credentials.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "server/service/bearer_auth.h"
#include "support/test_certificates.h"
#include "temp_dir.h"

namespace luxbound::service {
namespace {

using ::testing::HasSubstr;

TEST(LoopbackHost, KnowsTheLoopbackAddresses) {
  EXPECT_TRUE(is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(is_loopback_host("127.1.2.3"));
  EXPECT_TRUE(is_loopback_host("[::1]"));
  EXPECT_TRUE(is_loopback_host("localhost"));
  EXPECT_FALSE(is_loopback_host("0.0.0.0"));
  EXPECT_FALSE(is_loopback_host("[::]"));
  EXPECT_FALSE(is_loopback_host("10.0.0.1"));
  EXPECT_FALSE(is_loopback_host("128.0.0.1"));
  EXPECT_FALSE(is_loopback_host("example.com"));
}

class ServerCredentialsTest : public ::testing::Test {
 protected:
  ServerOptions options(const std::string& listen) {
    ServerOptions o;
    o.listen = listen;
    return o;
  }
  absl::Status status_of(const ServerOptions& o, const std::string& host) {
    return server_credentials(o, host, nullptr).status();
  }
  testing::TempDir dir_;
};

TEST_F(ServerCredentialsTest, PlaintextIsForLoopbackUnlessInsecure) {
  EXPECT_TRUE(status_of(options("127.0.0.1:1"), "127.0.0.1").ok());
  const absl::Status refused = status_of(options("0.0.0.0:50051"), "0.0.0.0");
  EXPECT_EQ(refused.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(refused.message(), HasSubstr("0.0.0.0:50051"));
  EXPECT_THAT(refused.message(), HasSubstr("--insecure"));
  ServerOptions insecure = options("0.0.0.0:50051");
  insecure.insecure = true;
  EXPECT_TRUE(status_of(insecure, "0.0.0.0").ok());
}

TEST_F(ServerCredentialsTest, TokensInPlaintextAcrossTheNetworkAreRefusedEvenWhenInsecure) {
  ServerOptions insecure = options("0.0.0.0:50051");
  insecure.insecure = true;
  const absl::Status refused =
      server_credentials(insecure, "0.0.0.0", std::make_shared<BearerAuthProcessor>(nullptr))
          .status();
  EXPECT_EQ(refused.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(refused.message(), HasSubstr("--tokens"));
}

TEST_F(ServerCredentialsTest, TlsFilesAreCheckedAtStartNamingTheFlag) {
  luxbound::testing::TestCertificates certs;
  ASSERT_TRUE(luxbound::testing::make_test_certificates(dir_.str(), &certs));
  ServerOptions tls = options("0.0.0.0:50051");
  tls.tls_cert = certs.server_cert;
  tls.tls_key = certs.server_key;
  EXPECT_TRUE(status_of(tls, "0.0.0.0").ok());  // TLS may listen anywhere
  tls.tls_client_ca = certs.ca_cert;
  EXPECT_TRUE(status_of(tls, "0.0.0.0").ok());

  ServerOptions wrong_key = tls;
  wrong_key.tls_key = certs.client_key;
  EXPECT_THAT(status_of(wrong_key, "0.0.0.0").message(), HasSubstr("does not belong"));
  ServerOptions missing = tls;
  missing.tls_cert = dir_.str() + "/missing.crt";
  EXPECT_THAT(status_of(missing, "0.0.0.0").message(), HasSubstr("--tls-cert"));
  ServerOptions not_pem = tls;
  not_pem.tls_client_ca = certs.server_key;  // a key, not a certificate
  EXPECT_THAT(status_of(not_pem, "0.0.0.0").message(), HasSubstr("--tls-client-ca"));
  ServerOptions half = tls;
  half.tls_key.clear();
  EXPECT_THAT(status_of(half, "0.0.0.0").message(), HasSubstr("together"));
  ServerOptions ca_only = options("127.0.0.1:1");
  ca_only.tls_client_ca = certs.ca_cert;
  EXPECT_THAT(status_of(ca_only, "127.0.0.1").message(), HasSubstr("needs --tls-cert"));
}

}  // namespace
}  // namespace luxbound::service

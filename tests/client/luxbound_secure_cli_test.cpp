// End-to-end tests of the server's security with the real binaries on loopback: TLS and
// mutual TLS with the CLI (throwaway certificates from the openssl command), bearer tokens
// (UNAUTHENTICATED without or with a wrong one, health open, tenants isolated on every
// command, the tokens file reloaded on change and on SIGHUP), quotas through the CLI, and
// plaintext on a non-loopback address refused without --insecure.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli_run.h"
#include "service/server_process.h"
#include "service/temp_dir.h"
#include "support/test_certificates.h"

namespace luxbound::client {
namespace {

using ::luxbound::service::testing::ServerProcess;
using ::luxbound::service::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::read_file;
using testing::RunResult;
using testing::write_file;

constexpr const char* kLuxbound = LUXBOUND_PATH;
constexpr const char* kServer = LUXBOUND_SERVER_PATH;

constexpr const char* kTokenA = "acme-token-1f2e3d4c";
constexpr const char* kTokenB = "globex-token-5a6b7c8d";
constexpr const char* kTokenC = "initech-token-9e0f1a2b";

// A scene with a name that must never reach the server's log.
constexpr const char* kScene = R"({
  "name": "confidential-scene-name",
  "surfaces": [
    {"id": "floor", "reflectance": 0.3, "polygons": [{"vertices": [
      {"x": 0, "y": 0, "z": 0}, {"x": 2, "y": 0, "z": 0}, {"x": 2, "y": 2, "z": 0},
      {"x": 0, "y": 2, "z": 0}]}]},
    {"id": "lamp", "exitance_lm_per_m2": 10000, "polygons": [{"vertices": [
      {"x": 0.75, "y": 0.75, "z": 2}, {"x": 0.75, "y": 1.25, "z": 2},
      {"x": 1.25, "y": 1.25, "z": 2}, {"x": 1.25, "y": 0.75, "z": 2}]}]}
  ],
  "grids": [{"id": "g", "origin": {"x": 0, "y": 0, "z": 0.8}, "edge_u": {"x": 2, "y": 0, "z": 0},
             "edge_v": {"x": 0, "y": 2, "z": 0}, "count_u": 3, "count_v": 3,
             "normal": {"x": 0, "y": 0, "z": 1}}]
})";

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// "TENANT SHA256" lines, hashed with the sha256sum command (not the code under test).
std::string tokens_line(const std::string& tenant, const std::string& token, const TempDir& dir) {
  const std::string out = dir.str() + "/hash.txt";
  const std::string command =
      "printf %s " + testing::shell_quoted(token) + " | sha256sum | cut -c1-64 > " + out;
  EXPECT_EQ(std::system(command.c_str()), 0);
  return tenant + " " + first_line(read_file(out)) + "\n";
}

class SecureCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(luxbound::testing::make_test_certificates(dir_.str(), &certs_))
        << read_file(dir_.str() + "/openssl.log");
    write_file(path("scene.json"), kScene);
    write_file(path("a.token"), std::string(kTokenA) + "\n");
    write_file(path("b.token"), std::string(kTokenB) + "\n");
    write_file(path("c.token"), std::string(kTokenC) + "\n");
    write_file(path("wrong.token"), "not-a-token\n");
    tokens_ = path("tokens");
    write_file(tokens_, "# tenants\n" + tokens_line("acme", kTokenA, dir_) +
                            tokens_line("globex", kTokenB, dir_));
  }

  std::string path(const std::string& name) const { return dir_.str() + "/" + name; }

  void start(std::vector<std::string> extra) {
    std::vector<std::string> args = {"--listen",
                                     "127.0.0.1:0",
                                     "--data-dir",
                                     path("data"),
                                     "--workers",
                                     "1",
                                     "--threads-per-job",
                                     "1",
                                     "--shutdown-grace-seconds",
                                     "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    server_ = ServerProcess::start(kServer, args, path("server.log"));
    ASSERT_NE(server_, nullptr) << read_file(path("server.log"));
  }

  std::vector<std::string> tls_server() {
    return {"--tls-cert", certs_.server_cert, "--tls-key", certs_.server_key};
  }

  // luxbound `args` against this test's server with the connection flags `connection`.
  RunResult run(std::vector<std::string> args, const std::vector<std::string>& connection) {
    args.push_back("--server");
    args.push_back(server_->address());
    args.insert(args.end(), connection.begin(), connection.end());
    return testing::run_binary(kLuxbound, args, "secure_cli");
  }

  std::vector<std::string> tls_client(const std::string& token_file = "") {
    std::vector<std::string> flags = {"--tls-ca", certs_.ca_cert};
    if (!token_file.empty()) flags.insert(flags.end(), {"--token-file", path(token_file)});
    return flags;
  }

  // Submits the scene with --wait; the job name, "" on failure.
  std::string submit_and_wait(const std::vector<std::string>& connection) {
    const RunResult r =
        run({"submit", path("scene.json"), "--target-relative", "0.5", "--wait"}, connection);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr(" SUCCEEDED in "));
    return r.exit_code == 0 ? first_line(r.out) : "";
  }

  TempDir dir_;
  luxbound::testing::TestCertificates certs_;
  std::string tokens_;
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(SecureCliTest, TlsEndToEndAndAPlaintextOrUntrustingClientFails) {
  start(tls_server());
  RunResult r = testing::run_binary(
      kLuxbound,
      {"health", "--server", "https://" + server_->address(), "--tls-ca", certs_.ca_cert},
      "secure_cli");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "SERVING\n");
  const std::string job = submit_and_wait(tls_client());
  ASSERT_FALSE(job.empty());
  r = run({"result", job, "--format", "csv"}, tls_client());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("grid_cell,g,"));

  r = run({"list"}, {});  // plaintext against TLS
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("cannot reach the server"));
  r = run({"list"}, {"--tls-ca", certs_.other_ca_cert});  // does not trust the server's CA
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("cannot reach the server"));
  EXPECT_THAT(read_file(path("server.log")), HasSubstr("(TLS; single-tenant"));
}

TEST_F(SecureCliTest, MutualTlsNeedsAClientCertificateFromTheClientCa) {
  std::vector<std::string> server = tls_server();
  server.insert(server.end(), {"--tls-client-ca", certs_.ca_cert});
  start(server);
  const std::vector<std::string> with_cert = {
      "--tls-ca", certs_.ca_cert, "--tls-cert", certs_.client_cert, "--tls-key", certs_.client_key};
  RunResult r = run({"health"}, with_cert);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(submit_and_wait(with_cert).empty());

  r = run({"list"}, tls_client());  // no client certificate
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("cannot reach the server"));
  r = run({"health"}, tls_client());
  EXPECT_EQ(r.exit_code, 1);
  r = run({"list"}, {"--tls-ca", certs_.ca_cert, "--tls-cert", certs_.other_client_cert,
                     "--tls-key", certs_.other_client_key});  // signed by another CA
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("cannot reach the server"));
  EXPECT_THAT(read_file(path("server.log")), HasSubstr("(mutual TLS;"));
}

TEST_F(SecureCliTest, TokensAuthenticateHealthStaysOpenAndTenantsAreIsolated) {
  std::vector<std::string> server = tls_server();
  server.insert(server.end(), {"--tokens", tokens_});
  start(server);
  RunResult r = run({"list"}, tls_client());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");  // not even the table's header
  EXPECT_THAT(r.err, HasSubstr("did not accept the credentials"));
  EXPECT_THAT(r.err, HasSubstr("Bearer"));
  r = run({"list"}, tls_client("wrong.token"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("the bearer token is not valid"));
  r = run({"health"}, tls_client());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "SERVING\n");

  const std::string job = submit_and_wait(tls_client("a.token"));
  ASSERT_FALSE(job.empty());
  r = run({"list"}, tls_client("a.token"));
  EXPECT_THAT(r.out, HasSubstr(job));
  r = run({"list"}, tls_client("b.token"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, Not(HasSubstr(job)));
  for (std::vector<std::string> command : {std::vector<std::string>{"watch", job},
                                           {"result", job},
                                           {"cancel", job},
                                           {"delete", job},
                                           {"map", job, "--grid", "g", "--out", path("map.png")}}) {
    r = run(command, tls_client("b.token"));
    EXPECT_EQ(r.exit_code, 1) << command[0];
    EXPECT_THAT(r.err, HasSubstr(job + " not found")) << command[0] << ": " << r.err;
  }
  r = run({"result", job}, tls_client("a.token"));  // still there for its owner
  EXPECT_EQ(r.exit_code, 0) << r.err;

  const std::string log = read_file(path("server.log"));
  EXPECT_THAT(log, HasSubstr("bearer tokens from " + tokens_ + " (2 token(s))"));
  EXPECT_THAT(log, HasSubstr("tenant acme"));
  for (const char* secret : {kTokenA, kTokenB, "not-a-token", "confidential-scene-name"}) {
    EXPECT_THAT(log, Not(HasSubstr(secret)));
  }
}

TEST_F(SecureCliTest, TheTokensFileIsReloadedWhenItChangesAndOnSighup) {
  // Tokens on plaintext loopback: allowed (gRPC's local credentials), no TLS needed.
  start({"--tokens", tokens_});
  EXPECT_THAT(read_file(path("server.log")), HasSubstr("(plaintext; bearer tokens"));
  EXPECT_EQ(run({"list"}, {"--token-file", path("c.token")}).exit_code, 1);

  // Changed: a tenant is added (noticed within the 1 s poll).
  write_file(tokens_, read_file(tokens_) + tokens_line("initech", kTokenC, dir_));
  int exit_code = 1;
  for (int i = 0; i < 50 && exit_code != 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    exit_code = run({"list"}, {"--token-file", path("c.token")}).exit_code;
  }
  EXPECT_EQ(exit_code, 0) << read_file(path("server.log"));

  // Rewritten in place with the same size and modification time, which the poll cannot see:
  // only SIGHUP reloads it. It revokes acme's token (a digit of its hash changes).
  struct stat before {};
  ASSERT_EQ(stat(tokens_.c_str(), &before), 0);
  std::string text = read_file(tokens_);
  const size_t at = text.find("acme ");
  ASSERT_NE(at, std::string::npos);
  char& digit = text[at + 5];
  digit = digit == '0' ? '1' : '0';
  write_file(tokens_, text);
  const timespec times[2] = {before.st_atim, before.st_mtim};
  ASSERT_EQ(utimensat(AT_FDCWD, tokens_.c_str(), times, 0), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(run({"list"}, {"--token-file", path("a.token")}).exit_code, 0)
      << "the poll reloaded a file whose stamp did not change?";
  server_->signal(SIGHUP);
  exit_code = 0;
  for (int i = 0; i < 50 && exit_code == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    exit_code = run({"list"}, {"--token-file", path("a.token")}).exit_code;
  }
  EXPECT_EQ(exit_code, 1);
  EXPECT_THAT(read_file(path("server.log")), HasSubstr("reloaded (SIGHUP): 3 token(s)"));

  // A broken file keeps the tokens in force.
  write_file(tokens_, "garbage\n");
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  EXPECT_EQ(run({"list"}, {"--token-file", path("b.token")}).exit_code, 0);
  EXPECT_THAT(read_file(path("server.log")), HasSubstr("stay in force"));
}

TEST_F(SecureCliTest, QuotasAreResourceExhaustedNamingTheLimit) {
  start({"--tenant-max-active-jobs", "1", "--job-max-seconds", "20"});
  EXPECT_THAT(read_file(path("server.log")), HasSubstr("single-tenant: no authentication"));
  RunResult r = run({"submit", path("scene.json"), "--max-seconds", "30"}, {});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("RESOURCE_EXHAUSTED"));
  EXPECT_THAT(r.err, HasSubstr("job-max-seconds = 20"));

  r = run({"submit", "--demo", "--target-relative", "0.0001", "--max-seconds", "15"}, {});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string blocker = first_line(r.out);
  r = run({"submit", path("scene.json"), "--max-seconds", "5"}, {});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("RESOURCE_EXHAUSTED"));
  EXPECT_THAT(r.err, HasSubstr("tenant-max-active-jobs = 1"));
  EXPECT_EQ(run({"cancel", blocker}, {}).exit_code, 0);
}

TEST_F(SecureCliTest, PlaintextOnANonLoopbackAddressNeedsInsecure) {
  RunResult r = testing::run_binary(kServer, {"--listen", "0.0.0.0:0", "--data-dir", path("data")},
                                    "secure_cli_server");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("not a loopback address"));
  EXPECT_THAT(r.err, HasSubstr("--insecure"));
  EXPECT_EQ(r.out, "");  // never listened

  auto insecure = ServerProcess::start(
      kServer, {"--listen", "0.0.0.0:0", "--data-dir", path("data2"), "--insecure"},
      path("insecure.log"));
  ASSERT_NE(insecure, nullptr) << read_file(path("insecure.log"));
  insecure->signal(SIGTERM);
  EXPECT_EQ(insecure->wait(), 0);

  // TLS may listen anywhere.
  auto tls =
      ServerProcess::start(kServer,
                           {"--listen", "0.0.0.0:0", "--data-dir", path("data3"), "--tls-cert",
                            certs_.server_cert, "--tls-key", certs_.server_key},
                           path("tls.log"));
  ASSERT_NE(tls, nullptr) << read_file(path("tls.log"));
}

}  // namespace
}  // namespace luxbound::client

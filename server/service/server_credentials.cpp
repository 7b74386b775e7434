#include "server/service/server_credentials.h"

#include <arpa/inet.h>
#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace luxbound::service {
namespace {

absl::StatusOr<std::string> read_pem(std::string_view flag, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::InvalidArgumentError(
        absl::StrCat("--", std::string(flag), " ", path, ": cannot read: ", std::strerror(errno)));
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct BioFree {
  void operator()(BIO* bio) const { BIO_free(bio); }
};
struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct KeyFree {
  void operator()(EVP_PKEY* key) const { EVP_PKEY_free(key); }
};

std::unique_ptr<BIO, BioFree> memory_bio(const std::string& pem) {
  return std::unique_ptr<BIO, BioFree>(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
}

// Parsed here so that a wrong file is a clear start-up error rather than a failed handshake
// on the first connection.
absl::Status check_key_pair(const ServerOptions& options, const std::string& cert_pem,
                            const std::string& key_pem) {
  std::unique_ptr<X509, X509Free> cert(
      PEM_read_bio_X509(memory_bio(cert_pem).get(), nullptr, nullptr, nullptr));
  if (cert == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat("--tls-cert ", options.tls_cert, ": not a PEM certificate"));
  }
  std::unique_ptr<EVP_PKEY, KeyFree> key(
      PEM_read_bio_PrivateKey(memory_bio(key_pem).get(), nullptr, nullptr, nullptr));
  if (key == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat("--tls-key ", options.tls_key, ": not an unencrypted PEM private key"));
  }
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--tls-key ", options.tls_key, " does not belong to --tls-cert ", options.tls_cert));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> tls_credentials(
    const ServerOptions& options) {
  absl::StatusOr<std::string> cert = read_pem("tls-cert", options.tls_cert);
  if (!cert.ok()) return cert.status();
  absl::StatusOr<std::string> key = read_pem("tls-key", options.tls_key);
  if (!key.ok()) return key.status();
  if (absl::Status s = check_key_pair(options, *cert, *key); !s.ok()) return s;
  grpc::SslServerCredentialsOptions ssl(GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE);
  ssl.pem_key_cert_pairs.push_back({*key, *cert});
  if (!options.tls_client_ca.empty()) {
    absl::StatusOr<std::string> ca = read_pem("tls-client-ca", options.tls_client_ca);
    if (!ca.ok()) return ca.status();
    std::unique_ptr<X509, X509Free> ca_cert(
        PEM_read_bio_X509(memory_bio(*ca).get(), nullptr, nullptr, nullptr));
    if (ca_cert == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat("--tls-client-ca ", options.tls_client_ca, ": not a PEM certificate"));
    }
    ssl.pem_root_certs = *ca;
    ssl.client_certificate_request = GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY;
  }
  return grpc::SslServerCredentials(ssl);
}

}  // namespace

bool is_loopback_host(std::string_view host) {
  if (host == "localhost" || host == "[::1]") return true;
  in_addr v4{};
  const std::string text(host);
  return inet_pton(AF_INET, text.c_str(), &v4) == 1 && (ntohl(v4.s_addr) >> 24) == 127;
}

std::string transport_name(const ServerOptions& options) {
  if (options.tls_cert.empty()) return "plaintext";
  return options.tls_client_ca.empty() ? "TLS" : "mutual TLS";
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> server_credentials(
    const ServerOptions& options, std::string_view host,
    std::shared_ptr<grpc::AuthMetadataProcessor> processor) {
  if (options.tls_cert.empty() != options.tls_key.empty()) {
    return absl::InvalidArgumentError("--tls-cert and --tls-key must be given together");
  }
  if (!options.tls_client_ca.empty() && options.tls_cert.empty()) {
    return absl::InvalidArgumentError(
        "--tls-client-ca (mutual TLS) needs --tls-cert and --tls-key");
  }
  std::shared_ptr<grpc::ServerCredentials> credentials;
  if (!options.tls_cert.empty()) {
    absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> tls = tls_credentials(options);
    if (!tls.ok()) return tls.status();
    credentials = *std::move(tls);
  } else if (!is_loopback_host(host) && !options.insecure) {
    return absl::InvalidArgumentError(absl::StrCat(
        "refusing to listen in plaintext on ", options.listen,
        ", which is not a loopback address: give --tls-cert and --tls-key, or --insecure to "
        "let anyone on the network read and send this server's traffic"));
  } else if (processor != nullptr) {
    if (!is_loopback_host(host)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--tokens on the plaintext address ", options.listen,
          " would send bearer tokens across the network in the clear: give --tls-cert and "
          "--tls-key, or listen on a loopback address"));
    }
    // Plaintext like InsecureServerCredentials, for loopback peers only, and (unlike those)
    // able to run an AuthMetadataProcessor.
    credentials = grpc::experimental::LocalServerCredentials(LOCAL_TCP);
  } else {
    credentials = grpc::InsecureServerCredentials();
  }
  if (processor != nullptr) credentials->SetAuthMetadataProcessor(std::move(processor));
  return credentials;
}

}  // namespace luxbound::service

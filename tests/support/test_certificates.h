// Throwaway certificates for the TLS tests, made with the `openssl` command (deploy/
// debian-build-packages.txt installs it): a CA, a server certificate for localhost and
// 127.0.0.1 signed by it, a client certificate signed by it, and a second CA that signed
// nothing the server trusts.
#pragma once

#include <cstdlib>
#include <string>

namespace luxbound::testing {

struct TestCertificates {
  std::string ca_cert, ca_key;                      // the CA
  std::string server_cert, server_key;              // CN localhost, SAN DNS:localhost, IP:127.0.0.1
  std::string client_cert, client_key;              // CN test-client, for mutual TLS
  std::string other_ca_cert;                        // an unrelated CA
  std::string other_client_cert, other_client_key;  // signed by the unrelated CA
};

// Writes them into `dir` (which must exist); false if openssl failed.
inline bool make_test_certificates(const std::string& dir, TestCertificates* out) {
  const std::string d = "'" + dir + "'";
  const std::string script =
      "set -e; cd " + d +
      "; exec 2>openssl.log"
      "; printf 'subjectAltName=DNS:localhost,IP:127.0.0.1\\n' > server.ext"
      "; openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj /CN=luxbound-test-ca"
      " -keyout ca.key -out ca.crt"
      "; openssl req -newkey rsa:2048 -nodes -subj /CN=localhost -keyout server.key"
      " -out server.csr"
      "; openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial -days 2"
      " -extfile server.ext -out server.crt"
      "; openssl req -newkey rsa:2048 -nodes -subj /CN=test-client -keyout client.key"
      " -out client.csr"
      "; openssl x509 -req -in client.csr -CA ca.crt -CAkey ca.key -CAcreateserial -days 2"
      " -out client.crt"
      "; openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj /CN=other-ca"
      " -keyout other-ca.key -out other-ca.crt"
      "; openssl req -newkey rsa:2048 -nodes -subj /CN=other-client -keyout other-client.key"
      " -out other-client.csr"
      "; openssl x509 -req -in other-client.csr -CA other-ca.crt -CAkey other-ca.key"
      " -CAcreateserial -days 2 -out other-client.crt";
  const std::string command = "sh -c \"" + script + "\"";
  if (std::system(command.c_str()) != 0) return false;
  const std::string p = dir + "/";
  *out = {p + "ca.crt",       p + "ca.key",           p + "server.crt",
          p + "server.key",   p + "client.crt",       p + "client.key",
          p + "other-ca.crt", p + "other-client.crt", p + "other-client.key"};
  return true;
}

}  // namespace luxbound::testing

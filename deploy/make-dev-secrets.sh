#!/bin/sh
# Makes what the secure default configuration mounts, with openssl: a private CA, a server
# certificate signed by it, a client certificate (for mutual TLS), and a tokens file with one
# random token per tenant. For development and trials; in production use your own CA (or
# cert-manager) and keep the CA key elsewhere.
#
# Usage: sh deploy/make-dev-secrets.sh [DIR] [TENANT...]     (default: deploy/secrets, "default")
# Environment: SERVER_NAMES, the server certificate's DNS names (default:
# "localhost luxbound server", the compose and Kubernetes service names), DAYS (default 365).
#
# Writes DIR/tls/{ca.crt,ca.key,tls.crt,tls.key,client.crt,client.key} and
# DIR/tokens/tokens (TENANT SHA-256 lines, what --tokens reads) with DIR/tokens/TENANT.token
# (the token itself, for `luxbound --token-file`). Existing files are not overwritten.
set -eu

dir=${1:-deploy/secrets}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] || set -- default
names=${SERVER_NAMES:-localhost luxbound server}
days=${DAYS:-365}

if [ -e "$dir/tls" ] || [ -e "$dir/tokens" ]; then
  echo "make-dev-secrets: $dir/tls or $dir/tokens exists; remove them first" >&2
  exit 1
fi
umask 077
mkdir -p "$dir/tls" "$dir/tokens"

san="IP:127.0.0.1"
for n in $names; do san="$san,DNS:$n"; done
printf 'subjectAltName=%s\nextendedKeyUsage=serverAuth\n' "$san" >"$dir/tls/server.ext"
printf 'extendedKeyUsage=clientAuth\n' >"$dir/tls/client.ext"

openssl req -x509 -newkey rsa:3072 -nodes -days "$days" -subj /CN=luxbound-dev-ca \
  -keyout "$dir/tls/ca.key" -out "$dir/tls/ca.crt" 2>/dev/null
openssl req -newkey rsa:3072 -nodes -subj /CN=luxbound-server \
  -keyout "$dir/tls/tls.key" -out "$dir/tls/server.csr" 2>/dev/null
openssl x509 -req -in "$dir/tls/server.csr" -CA "$dir/tls/ca.crt" -CAkey "$dir/tls/ca.key" \
  -CAcreateserial -days "$days" -extfile "$dir/tls/server.ext" -out "$dir/tls/tls.crt" 2>/dev/null
openssl req -newkey rsa:3072 -nodes -subj /CN=luxbound-client \
  -keyout "$dir/tls/client.key" -out "$dir/tls/client.csr" 2>/dev/null
openssl x509 -req -in "$dir/tls/client.csr" -CA "$dir/tls/ca.crt" -CAkey "$dir/tls/ca.key" \
  -CAcreateserial -days "$days" -extfile "$dir/tls/client.ext" -out "$dir/tls/client.crt" \
  2>/dev/null
rm -f "$dir/tls/"*.csr "$dir/tls/"*.ext "$dir/tls/ca.srl"

echo "# tenant  sha256 of its token (printf %s \"\$TOKEN\" | sha256sum)" >"$dir/tokens/tokens"
for tenant in "$@"; do
  token=$(openssl rand -hex 32)
  printf '%s\n' "$token" >"$dir/tokens/$tenant.token"
  printf '%s %s\n' "$tenant" "$(printf %s "$token" | sha256sum | cut -c1-64)" >>"$dir/tokens/tokens"
done
# The container runs as uid 10001: it must read the mounted files (not the CA key).
chmod 0644 "$dir/tls/ca.crt" "$dir/tls/tls.crt" "$dir/tls/tls.key" "$dir/tokens/tokens"
chmod 0755 "$dir" "$dir/tls" "$dir/tokens"

echo "make-dev-secrets: wrote $dir/tls (CA, server and client certificates) and $dir/tokens" \
  "(tenants: $*)" >&2

# luxbound with Envoy in front for browsers (gRPC-Web) on one machine:
#
#   sh deploy/make-dev-secrets.sh deploy/secrets acme    # once: CA, certificates, tokens
#   docker compose -f deploy/compose.yaml up --build -d
#
# Secure by default: the server speaks TLS with deploy/secrets/tls and takes bearer tokens
# from deploy/secrets/tokens/tokens (edit it to add or revoke tenants; the server reloads it
# when it changes). gRPC clients: https://127.0.0.1:50051 (direct) or https://HOST:8443
# (through Envoy, which also terminates TLS); browsers: gRPC-Web on https://HOST:8443.
# Jobs and results live in the named volume luxbound-data (see deploy/README.md).
name: luxbound

services:
  server:
    build:
      context: ..
      dockerfile: Dockerfile
    image: luxbound:latest
    # The image's entrypoint sets --listen 0.0.0.0:50051 --data-dir /var/lib/luxbound, TLS
    # from /etc/luxbound/tls and --tokens /etc/luxbound/tokens/tokens.
    command: ["--config", "/etc/luxbound/server.toml"]
    volumes:
      - luxbound-data:/var/lib/luxbound
      - ./server-config.toml:/etc/luxbound/server.toml:ro
      - ./secrets/tls:/etc/luxbound/tls:ro
      # A directory, not the file: an editor's save replaces the file, which a file mount
      # would not follow.
      - ./secrets/tokens:/etc/luxbound/tokens:ro
    ports:
      - "127.0.0.1:50051:50051"
    # Above shutdown-grace-seconds (20 s by default), so that running jobs can finish or be
    # re-queued before the container is killed.
    stop_grace_period: 30s
    restart: unless-stopped

  envoy:
    image: envoyproxy/envoy:v1.31-latest
    volumes:
      - ./envoy.yaml:/etc/envoy/envoy.yaml:ro
      - ./secrets/tls:/etc/envoy/tls:ro
    ports:
      - "8443:8443"
    depends_on:
      server:
        condition: service_healthy  # the image's HEALTHCHECK: `luxbound health`
    restart: unless-stopped

volumes:
  # One server per volume: the SQLite job store is not shared between replicas.
  luxbound-data:

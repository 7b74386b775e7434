# Two luxbound-server replicas over one PostgreSQL, with Envoy in front (deploy/README.md,
# "Replicas"):
#
#   sh deploy/make-dev-secrets.sh deploy/secrets acme         # once: CA, certificates, tokens
#   openssl rand -hex 24 > deploy/secrets/postgres-password    # once: the database password
#   printf 'postgres:5432:luxbound:luxbound:%s\n' "$(cat deploy/secrets/postgres-password)" \
#     > deploy/secrets/pgpass                                   # the same, as a libpq password file
#   docker compose -f deploy/compose.replicas.yaml up --build -d
#
# Both replicas answer to the name `server` on the compose network, so Envoy's STRICT_DNS
# cluster (envoy.yaml) spreads calls over them, and the server certificate's name `server`
# fits both. Jobs live in PostgreSQL (the volume luxbound-postgres); any replica may run any
# job, and a replica that dies has its running job re-queued by the other after the lease.
name: luxbound-replicas

x-server: &server
  build:
    context: ..
    dockerfile: Dockerfile
  image: luxbound:latest
  # The entrypoint's --data-dir is unused with a PostgreSQL store. No password in --store:
  # libpq reads it from the file PGPASSFILE names (a Docker secret).
  command: ["--config", "/etc/luxbound/server.toml",
            "--store", "postgresql://luxbound@postgres:5432/luxbound",
            "--lease-seconds", "15"]
  environment:
    PGPASSFILE: /run/secrets/luxbound-pgpass
  secrets:
    - source: pgpass
      target: luxbound-pgpass
      uid: "10001"
      mode: 0400
  volumes:
    - ./server-config.toml:/etc/luxbound/server.toml:ro
    - ./secrets/tls:/etc/luxbound/tls:ro
    - ./secrets/tokens:/etc/luxbound/tokens:ro
  networks:
    default:
      aliases: [server]
  depends_on:
    postgres:
      condition: service_healthy
  # Above shutdown-grace-seconds (20 s by default).
  stop_grace_period: 30s
  restart: unless-stopped

services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: luxbound
      POSTGRES_DB: luxbound
      POSTGRES_PASSWORD_FILE: /run/secrets/postgres-password
    secrets: [postgres-password]
    volumes:
      - luxbound-postgres:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "luxbound", "-d", "luxbound"]
      interval: 2s
      retries: 30
    restart: unless-stopped

  server-1:
    <<: *server
    hostname: server-1  # the replica id's prefix in the leases
    ports:
      - "127.0.0.1:50051:50051"

  server-2:
    <<: *server
    hostname: server-2
    ports:
      - "127.0.0.1:50052:50051"

  envoy:
    image: envoyproxy/envoy:v1.31-latest
    volumes:
      - ./envoy.yaml:/etc/envoy/envoy.yaml:ro
      - ./secrets/tls:/etc/envoy/tls:ro
    ports:
      - "8443:8443"
    depends_on:
      server-1:
        condition: service_healthy
      server-2:
        condition: service_healthy
    restart: unless-stopped

secrets:
  postgres-password:
    file: ./secrets/postgres-password
  # A libpq password file (host:port:database:user:password), made from the same password:
  #   printf 'postgres:5432:luxbound:luxbound:%s\n' "$(cat deploy/secrets/postgres-password)" \
  #     > deploy/secrets/pgpass
  pgpass:
    file: ./secrets/pgpass

volumes:
  luxbound-postgres:

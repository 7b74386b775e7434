# luxbound: the gRPC lighting-analysis server (luxbound-server) and its CLI (luxbound).
#
#   docker build -t luxbound .
#   sh deploy/make-dev-secrets.sh            # or bring your own certificate and tokens
#   docker run -p 50051:50051 -v luxbound-data:/var/lib/luxbound \
#     -v "$PWD/deploy/secrets/tls:/etc/luxbound/tls:ro" \
#     -v "$PWD/deploy/secrets/tokens:/etc/luxbound/tokens:ro" luxbound
#
# Secure by default: TLS with the mounted certificate and bearer tokens from the mounted
# tokens file; without them the server does not start.
#
# Stage 1 installs exactly deploy/debian-build-packages.txt (the list `make deps` installs),
# builds in Release and runs the test suite; stage 2 is debian:12-slim with the runtime
# libraries only. See deploy/README.md.

FROM debian:12 AS build

ARG DEBIAN_FRONTEND=noninteractive
WORKDIR /src/luxbound

# The package list alone first, so that source changes do not re-run apt.
COPY deploy/debian-build-packages.txt deploy/
RUN apt-get update \
 && grep -v '^#' deploy/debian-build-packages.txt \
      | xargs apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/*

COPY . .
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DLUXBOUND_BENCH=OFF \
 && cmake --build build

# The tests that read the reference scenes of ../shared (beside a project clone, not in the
# build context) cannot run here; everything else runs, as `make test` does.
ARG LUXBOUND_TEST_EXCLUDE="Cornell|SceneToJson.WritesASceneFileThatReadsBackEqual|LuxboundSolve.UnwritableResultFileIsAnError"
RUN cd build \
 && LUXBOUND_SWEEP_PAIRS=100000 ctest --output-on-failure -j"$(nproc)" \
      -E "${LUXBOUND_TEST_EXCLUDE}"


FROM debian:12-slim AS runtime

ARG DEBIAN_FRONTEND=noninteractive
LABEL org.opencontainers.image.title="luxbound" \
      org.opencontainers.image.description="Guaranteed illuminance ranges by bounded hierarchical radiosity: the luxbound-server gRPC service and the luxbound CLI"

# The shared libraries the two binaries link (each checked with ldd and dpkg -S on Debian 12;
# libssl3 holds the libcrypto the server uses for token hashes and PEM checks),
# and a font for the illuminance-map legends. apt brings their own dependencies.
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      libgrpc++1.51 \
      libgrpc29 \
      libprotobuf32 \
      libabsl20220623 \
      libembree3-3 \
      libtbb12 \
      libspdlog1.10 \
      libfmt9 \
      libopenimageio2.4 \
      libsqlite3-0 \
      libpqxx-6.4 \
      libpq5 \
      libssl3 \
      libtinyobjloader2rc10 \
      fonts-dejavu-core \
 && rm -rf /var/lib/apt/lists/*

# A fixed numeric uid, so that Kubernetes' runAsNonRoot can check it.
RUN groupadd --system --gid 10001 luxbound \
 && useradd --system --uid 10001 --gid luxbound --home-dir /var/lib/luxbound \
      --shell /usr/sbin/nologin luxbound \
 && install -d -o luxbound -g luxbound -m 0750 /var/lib/luxbound

COPY --from=build /src/luxbound/build/bin/luxbound-server /src/luxbound/build/bin/luxbound \
     /usr/local/bin/
COPY --from=build /src/luxbound/scenes /usr/share/luxbound/scenes

# Fail the build, not the first start, if a library is missing.
RUN ! ldd /usr/local/bin/luxbound-server /usr/local/bin/luxbound | grep 'not found' \
 && luxbound --help > /dev/null \
 && luxbound-server --help > /dev/null

USER 10001:10001
WORKDIR /var/lib/luxbound
# The SQLite job store (jobs.sqlite3) and results: a new named volume starts with the
# directory's owner (luxbound); a bind mount must be writable by uid 10001.
VOLUME ["/var/lib/luxbound"]
EXPOSE 50051

# The health service needs no token; TLS checks the certificate against the mounted CA
# (its names must include localhost, as make-dev-secrets.sh makes it).
HEALTHCHECK --interval=30s --timeout=5s --start-period=15s --retries=3 \
  CMD ["luxbound", "health", "--server", "localhost:50051", "--tls-ca", "/etc/luxbound/tls/ca.crt"]

# TLS (/etc/luxbound/tls: tls.crt, tls.key, ca.crt) and bearer tokens
# (/etc/luxbound/tokens/tokens), both mounted. More flags (or --config FILE) may follow
# `docker run IMAGE`, e.g. --tls-client-ca /etc/luxbound/tls/ca.crt for mutual TLS; see
# deploy/server-config.toml and deploy/README.md.
ENTRYPOINT ["luxbound-server", "--listen", "0.0.0.0:50051", "--data-dir", "/var/lib/luxbound", \
            "--tls-cert", "/etc/luxbound/tls/tls.crt", "--tls-key", "/etc/luxbound/tls/tls.key", \
            "--tokens", "/etc/luxbound/tokens/tokens"]

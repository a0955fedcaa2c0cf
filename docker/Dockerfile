# syntax=docker/dockerfile:1
# bicameral-server image. Build from the repository root (the context is the
# whole checkout; docker/Dockerfile.dockerignore trims it):
#   docker build -f docker/Dockerfile -t bicameral-server:0.1.0 .
#   docker run --rm -p 50051:50051 bicameral-server:0.1.0
# Both stages take their Debian packages from scripts/install-deps.sh, the
# script that CI and ./run use: the build stage its build list, the runtime
# stage its --runtime list. tests/deploy checks this file (it cannot be built
# on the CI machine, which has no Docker engine).

# --- build: the same install and the same preset as CI ----------------------
FROM debian:bookworm AS build
WORKDIR /src
# The install script first, alone, so the package layer is cached across
# source changes.
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake --preset release \
 && cmake --build --preset release --target bicameral-server bicameral-health bicameral \
 && strip build/release/server/bicameral-server build/release/server/bicameral-health

# --- runtime: shared libraries, the server and its health probe, non-root --
FROM debian:bookworm AS runtime
COPY scripts/install-deps.sh /tmp/install-deps.sh
RUN /tmp/install-deps.sh --runtime \
 && rm -rf /var/lib/apt/lists/* /tmp/install-deps.sh \
 && groupadd --system --gid 10001 bicameral \
 && useradd --system --uid 10001 --gid bicameral --no-create-home \
      --home-dir /nonexistent --shell /usr/sbin/nologin bicameral
# The server only: the CLI (built above, so the image build proves it
# compiles) links cairo for its plots, whose X11/fontconfig/freetype closure
# would add tens of MB.
COPY --from=build /src/build/release/server/bicameral-server /usr/local/bin/bicameral-server
COPY --from=build /src/build/release/server/bicameral-health /usr/local/bin/bicameral-health
# Numeric, so that Kubernetes' runAsNonRoot can verify it.
USER 10001:10001
EXPOSE 50051
# grpc.health.v1 Check on loopback; exit 0 only when SERVING. (Kubernetes
# uses its native gRPC probes instead: deploy/deployment.yaml.)
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 \
  CMD ["/usr/local/bin/bicameral-health", "--server", "127.0.0.1:50051", "--timeout_ms", "3000"]
# Plaintext inside a trusted cluster network; for TLS add --tls_cert/--tls_key
# (and --tls_client_ca for mutual TLS) with the PEM files mounted. Arguments after the image name (or Kubernetes `args`)
# replace CMD and follow the ENTRYPOINT; the last value of a flag wins, e.g.
# `docker run IMAGE --threads=2 --grace_seconds=20`.
ENTRYPOINT ["/usr/local/bin/bicameral-server", "--listen", "0.0.0.0:50051", "--allow_insecure_remote"]
CMD ["--threads", "0"]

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
 && cmake --build --preset release --target bicameral-server bicameral \
 && strip build/release/server/bicameral-server
# The Python client and its stubs, for the HEALTHCHECK below (and for a
# `bicameral_client.py mesh` from inside the container). health.proto is
# generated flat: at grpc/health/v1/ it would shadow grpcio's `grpc` package.
RUN mkdir -p /out/python \
 && protoc -I/usr/share/grpc-proto/grpc/health/v1 \
      --python_out=/out/python --grpc_python_out=/out/python \
      --plugin=protoc-gen-grpc_python=/usr/bin/grpc_python_plugin \
      /usr/share/grpc-proto/grpc/health/v1/health.proto \
 && protoc -Iproto \
      --python_out=/out/python --grpc_python_out=/out/python \
      --plugin=protoc-gen-grpc_python=/usr/bin/grpc_python_plugin \
      proto/bicameral/v1/mesher.proto \
 && cp clients/python/bicameral_client.py /out/python/

# --- runtime: shared libraries, the server, the Python client, non-root ----
FROM debian:bookworm AS runtime
COPY scripts/install-deps.sh /tmp/install-deps.sh
RUN /tmp/install-deps.sh --runtime \
 && rm -rf /var/lib/apt/lists/* /tmp/install-deps.sh \
 && groupadd --system --gid 10001 bicameral \
 && useradd --system --uid 10001 --gid bicameral --no-create-home \
      --home-dir /nonexistent --shell /usr/sbin/nologin bicameral
# The server only: the CLI (built above, so the image build proves it
# compiles) links cairo for its plots, whose X11/fontconfig/freetype closure
# would add tens of MB. Inside the container, bicameral_client.py can mesh.
COPY --from=build /src/build/release/server/bicameral-server /usr/local/bin/bicameral-server
COPY --from=build /out/python/ /opt/bicameral/python/
# Numeric, so that Kubernetes' runAsNonRoot can verify it.
USER 10001:10001
EXPOSE 50051
# grpc.health.v1 Check on loopback; exit 0 only when SERVING. (Kubernetes
# uses its native gRPC probes instead: deploy/deployment.yaml.)
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 \
  CMD ["/usr/bin/python3", "/opt/bicameral/python/bicameral_client.py", "health", \
       "--server", "127.0.0.1:50051", "--timeout", "3", "--stubs", "/opt/bicameral/python"]
# Plaintext inside a trusted cluster network for now; TLS comes with the
# production issue. Arguments after the image name (or Kubernetes `args`)
# replace CMD and follow the ENTRYPOINT; the last value of a flag wins, e.g.
# `docker run IMAGE --threads=2 --grace_seconds=20`.
ENTRYPOINT ["/usr/local/bin/bicameral-server", "--listen", "0.0.0.0:50051", "--allow_insecure_remote"]
CMD ["--threads", "0"]

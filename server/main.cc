// File: main.cc
// bicameral-server: the Mesher service, the standard health service and
// server reflection on one port. Prints "PORT <n>" on stdout once listening
// (so that a parent process can use --listen 127.0.0.1:0); logs go to stderr.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/impl/server_builder_option.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/match.h"
#include "server/listen_address.h"
#include "server/mesher_service.h"
#include "server/tls.h"

ABSL_FLAG(std::string, listen, "127.0.0.1:50051", "address:port to listen on (port 0 picks a free one)");
ABSL_FLAG(std::string, log_level, "info", "trace, debug (a line per face), info, warn, error");
ABSL_FLAG(int, threads, 0, "face worker threads shared by all calls (0 = one per core)");
ABSL_FLAG(std::uint64_t, max_message_mb, 64, "largest request or response message, MiB");
ABSL_FLAG(std::uint64_t, max_input_triangles, 5'000'000, "largest input surface, triangles");
ABSL_FLAG(std::uint64_t, max_output_elements, 50'000'000, "largest output mesh of one call, elements");
ABSL_FLAG(int, grace_seconds, 10, "on SIGTERM/SIGINT, how long calls in flight may finish before they are cancelled");
ABSL_FLAG(bool, allow_insecure_remote, false,
          "allow plaintext on a non-loopback address (inside a trusted cluster network)");
ABSL_FLAG(std::string, tls_cert, "", "PEM server certificate (enables TLS)");
ABSL_FLAG(std::string, tls_key, "", "PEM server private key");
ABSL_FLAG(std::string, tls_client_ca, "", "PEM CA for client certificates (enables mutual TLS)");
ABSL_FLAG(std::string, token_file, "", "file holding a bearer token every call must present");
ABSL_FLAG(std::uint32_t, max_calls, 64, "calls in flight; more are refused with RESOURCE_EXHAUSTED");
ABSL_FLAG(std::uint64_t, max_inflight_faces, 100'000, "face jobs queued or running over all calls");
ABSL_FLAG(std::uint64_t, max_inflight_mb, 2048, "request bytes held by calls in flight, MiB");
ABSL_FLAG(int, max_connection_age_s, 0,
          "close client connections after this many seconds (0 = never), so that round_robin clients find new "
          "replicas");
ABSL_FLAG(std::uint64_t, chunk_kb, 1024, "largest FaceMesh event, KiB (larger faces are streamed in chunks)");
ABSL_FLAG(bool, reflection, true,
          "serve grpc.reflection.v1alpha (service and message descriptions; not guarded by --token_file)");

namespace {

bool is_loopback(const std::string& address) {
  return absl::StartsWith(address, "127.") || absl::StartsWith(address, "localhost:") ||
         absl::StartsWith(address, "[::1]:");
}

// Takes the reflection plugin (registered by libgrpc++_reflection as soon as
// it is loaded) out of the builder: the builder's only public way to leave
// a linked plugin out.
class WithoutReflection : public grpc::ServerBuilderOption {
 public:
  void UpdateArguments(grpc::ChannelArguments*) override {}
  void UpdatePlugins(std::vector<std::unique_ptr<grpc::ServerBuilderPlugin>>* plugins) override {
    plugins->erase(std::remove_if(plugins->begin(), plugins->end(),
                                  [](const auto& p) { return p->name() == "proto_server_reflection"; }),
                   plugins->end());
  }
};

}  // namespace

int main(int argc, char** argv) {
  // Signals are taken by one thread with sigwait; block them before any
  // thread starts (gRPC starts its own as soon as credentials are made).
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  absl::SetProgramUsageMessage("bicameral-server --listen 127.0.0.1:50051 [--threads N]");
  absl::ParseCommandLine(argc, argv);
  auto logger = spdlog::stderr_color_mt("bicameral");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ %v");
  spdlog::set_level(spdlog::level::from_str(absl::GetFlag(FLAGS_log_level)));

  const std::string listen = absl::GetFlag(FLAGS_listen);
  if (absl::Status st = bicameral::check_listen_address(listen); !st.ok()) {
    spdlog::error("{}", std::string(st.message()));
    return 2;
  }
  bicameral::TlsFiles tls{absl::GetFlag(FLAGS_tls_cert), absl::GetFlag(FLAGS_tls_key),
                          absl::GetFlag(FLAGS_tls_client_ca)};
  auto credentials = bicameral::server_credentials(tls);
  if (!credentials.ok()) {
    spdlog::error("{}", std::string(credentials.status().message()));
    return 2;
  }
  bicameral::TokenAuth auth;
  if (!absl::GetFlag(FLAGS_token_file).empty()) {
    auto loaded = bicameral::TokenAuth::from_file(absl::GetFlag(FLAGS_token_file));
    if (!loaded.ok()) {
      spdlog::error("{}", std::string(loaded.status().message()));
      return 2;
    }
    auth = std::move(*loaded);
  }
  if (!tls.enabled() && !is_loopback(listen) && !absl::GetFlag(FLAGS_allow_insecure_remote)) {
    spdlog::error("refusing plaintext on {}: not a loopback address (pass --allow_insecure_remote inside a "
                  "trusted network)",
                  listen);
    return 2;
  }

  bicameral::ServiceLimits limits;
  limits.max_message_bytes = absl::GetFlag(FLAGS_max_message_mb) << 20;
  limits.pipeline.max_input_triangles = absl::GetFlag(FLAGS_max_input_triangles);
  limits.pipeline.max_output_elements = absl::GetFlag(FLAGS_max_output_elements);
  limits.admission.max_calls = absl::GetFlag(FLAGS_max_calls);
  limits.admission.max_faces = absl::GetFlag(FLAGS_max_inflight_faces);
  limits.admission.max_bytes = absl::GetFlag(FLAGS_max_inflight_mb) << 20;
  limits.chunk_bytes = absl::GetFlag(FLAGS_chunk_kb) << 10;
  bicameral::MesherService service(absl::GetFlag(FLAGS_threads), limits, std::move(auth));

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  if (!absl::GetFlag(FLAGS_reflection)) builder.SetOption(std::make_unique<WithoutReflection>());
  int port = 0;
  builder.AddListeningPort(listen, *credentials, &port);
  const int max_bytes = static_cast<int>(std::min<std::uint64_t>(limits.max_message_bytes, INT32_MAX));
  builder.SetMaxReceiveMessageSize(max_bytes);
  builder.SetMaxSendMessageSize(max_bytes);
  if (absl::GetFlag(FLAGS_max_connection_age_s) > 0) {
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_MS, absl::GetFlag(FLAGS_max_connection_age_s) * 1000);
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_GRACE_MS, absl::GetFlag(FLAGS_grace_seconds) * 1000);
  }
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) {
    spdlog::error("could not listen on {}", listen);
    return 1;
  }
  std::printf("PORT %d\n", port);
  std::fflush(stdout);
  spdlog::info("bicameral-server listening on {} (port {}, {}{}{})", listen, port,
               tls.enabled() ? (tls.client_ca.empty() ? "TLS" : "mutual TLS") : "plaintext",
               absl::GetFlag(FLAGS_token_file).empty() ? "" : ", bearer token",
               absl::GetFlag(FLAGS_reflection) ? ", reflection" : "");

  std::thread signal_thread([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    const int grace = absl::GetFlag(FLAGS_grace_seconds);
    spdlog::info("signal {}: draining {} call(s), at most {} s", sig, service.active_calls(), grace);
    const auto cancel_at = std::chrono::system_clock::now() + std::chrono::seconds(grace);
    service.start_draining(cancel_at);
    // Connections already open read NOT_SERVING; Shutdown closes the
    // listener at once, so new connections are refused (UNAVAILABLE).
    server->GetHealthCheckService()->SetServingStatus(false);
    server->Shutdown(cancel_at);
  });
  server->Wait();
  signal_thread.join();
  // The calls are gone; their face jobs stop at their next token check.
  if (!service.wait_idle(std::chrono::seconds(2))) {
    spdlog::error("face jobs still running 2 s after the last call ended; exiting without waiting for them");
    spdlog::shutdown();
    std::_Exit(1);
  }
  spdlog::info("bicameral-server stopped");
  return 0;
}

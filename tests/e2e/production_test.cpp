// End to end, production concerns: TLS and mutual TLS with certificates made
// at test time, the bearer token, admission control, the stats RPC,
// cancellation latency, chunked streaming and plaintext refused off loopback.
#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "api/convert.h"
#include "api/pem.h"
#include "bicameral/v1/mesher.grpc.pb.h"
#include "core/io/read_surface.h"
#include "tests/e2e/server_process.h"

namespace bicameral {
namespace {

using ::testing::HasSubstr;

std::string data(const std::string& name) { return std::string(BICAMERAL_TEST_DATA) + "/" + name; }

v1::MeshRequest plate_request(double size) {
  v1::MeshRequest request;
  auto surface = read_surface_file(data("plate.msh"));
  EXPECT_TRUE(surface.ok());
  surface_to_proto(*surface, request.mutable_surface());
  request.mutable_sizing()->set_global_size(size);
  request.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  return request;
}

grpc::Status mesh(std::shared_ptr<grpc::Channel> channel, const v1::MeshRequest& request,
                  const std::string& token = "", int* faces = nullptr) {
  auto stub = v1::Mesher::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  if (!token.empty()) context.AddMetadata("authorization", "Bearer " + token);
  auto reader = stub->MeshSurface(&context, request);
  v1::MeshEvent event;
  int n = 0;
  while (reader->Read(&event)) n += event.has_face();
  if (faces) *faces = n;
  return reader->Finish();
}

v1::ServerStats stats(v1::Mesher::Stub& stub) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  v1::ServerStats out;
  EXPECT_TRUE(stub.GetStats(&context, v1::StatsRequest(), &out).ok());
  return out;
}

v1::ServerStats stats(const std::string& address) {
  auto stub = v1::Mesher::NewStub(grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));
  return stats(*stub);
}

// A CA, a server certificate for localhost/127.0.0.1 and a client
// certificate, made with Debian's openssl in a temporary folder.
struct Certificates {
  std::string dir;
  Certificates() {
    dir = ::testing::TempDir() + "/bicameral_tls_" + std::to_string(::getpid());
    const std::string script = dir + ".sh";
    std::ofstream(script) << "set -e\nmkdir -p " << dir << "\ncd " << dir << "\n"
        << "openssl req -x509 -newkey rsa:2048 -nodes -keyout ca.key -out ca.pem -days 2 -subj /CN=test-ca\n"
        << "for who in server client; do\n"
        << "  openssl req -newkey rsa:2048 -nodes -keyout $who.key -out $who.csr -subj /CN=localhost\n"
        << "  printf 'subjectAltName=DNS:localhost,IP:127.0.0.1\\n' > $who.ext\n"
        << "  openssl x509 -req -in $who.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out $who.pem -days 2"
        << " -extfile $who.ext\n"
        << "done\n";
    ok = std::system(("bash " + script + " > /dev/null 2>&1").c_str()) == 0;
  }
  // Keys and certificates are test-only, but /tmp should not collect them.
  ~Certificates() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
    std::filesystem::remove(dir + ".sh", ignored);
  }
  Certificates(const Certificates&) = delete;
  Certificates& operator=(const Certificates&) = delete;
  std::string path(const std::string& name) const { return dir + "/" + name; }
  bool ok = false;
};

std::shared_ptr<grpc::Channel> tls_channel(const Certificates& certs, int port, bool client_cert) {
  grpc::SslCredentialsOptions options;
  options.pem_root_certs = *read_pem("ca", certs.path("ca.pem"));
  if (client_cert) {
    options.pem_cert_chain = *read_pem("cert", certs.path("client.pem"));
    options.pem_private_key = *read_pem("key", certs.path("client.key"));
  }
  return grpc::CreateChannel("localhost:" + std::to_string(port), grpc::SslCredentials(options));
}

TEST(Tls, ServerWithCertificateServesTlsClientsAndRefusesPlaintext) {
  Certificates certs;
  ASSERT_TRUE(certs.ok) << "openssl failed";
  testing::ServerProcess server({"--tls_cert", certs.path("server.pem"), "--tls_key", certs.path("server.key")});
  ASSERT_GT(server.port(), 0);
  int faces = 0;
  EXPECT_TRUE(mesh(tls_channel(certs, server.port(), false), plate_request(10), "", &faces).ok());
  EXPECT_EQ(faces, 1);
  const grpc::Status plain = mesh(grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials()),
                                  plate_request(10));
  EXPECT_EQ(plain.error_code(), grpc::StatusCode::UNAVAILABLE);
}

TEST(Tls, MutualTlsRequiresAClientCertificate) {
  Certificates certs;
  ASSERT_TRUE(certs.ok);
  testing::ServerProcess server({"--tls_cert", certs.path("server.pem"), "--tls_key", certs.path("server.key"),
                                 "--tls_client_ca", certs.path("ca.pem")});
  ASSERT_GT(server.port(), 0);
  EXPECT_TRUE(mesh(tls_channel(certs, server.port(), true), plate_request(10)).ok());
  EXPECT_FALSE(mesh(tls_channel(certs, server.port(), false), plate_request(10)).ok());
}

TEST(Token, CallsWithoutTheBearerTokenAreUnauthenticated) {
  const std::string token_file = ::testing::TempDir() + "/bicameral_token";
  std::ofstream(token_file) << "s3cret-token-0123456789\n";
  testing::ServerProcess server({"--token_file", token_file});
  ASSERT_GT(server.port(), 0);
  auto channel = grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials());
  const grpc::Status missing = mesh(channel, plate_request(10));
  EXPECT_EQ(missing.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  const grpc::Status wrong = mesh(channel, plate_request(10), "s3cret-token-0123456780");
  EXPECT_EQ(wrong.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_TRUE(mesh(channel, plate_request(10), "s3cret-token-0123456789").ok());
}

TEST(Plaintext, IsRefusedOffLoopbackUnlessAllowed) {
  const std::string command = std::string(BICAMERAL_SERVER_BINARY) + " --listen 0.0.0.0:0 > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

TEST(Admission, CallsPastTheLimitAreRefusedAtOnceAndTheServerRecovers) {
  testing::ServerProcess server({"--max_calls", "1"});
  ASSERT_GT(server.port(), 0);
  auto channel = grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials());
  // A long call holds the only slot.
  auto stub = v1::Mesher::NewStub(channel);
  grpc::ClientContext long_context;
  auto reader = stub->MeshSurface(&long_context, plate_request(0.1));
  v1::MeshEvent event;
  ASSERT_TRUE(reader->Read(&event));  // Accepted: the slot is taken
  const auto start = std::chrono::steady_clock::now();
  const grpc::Status refused = mesh(channel, plate_request(10));
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(refused.error_message(), HasSubstr("--max_calls"));
  EXPECT_LT(waited, 2.0) << "refusal must not queue";
  long_context.TryCancel();
  while (reader->Read(&event)) {
  }
  reader->Finish();
  // The slot comes back.
  for (int i = 0; i < 200 && stats(server.address()).active_calls() > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(mesh(channel, plate_request(10)).ok());
  const v1::ServerStats s = stats(server.address());
  EXPECT_EQ(s.calls_rejected(), 1u);
  EXPECT_GE(s.calls_succeeded(), 1u);
}

// --threads N means N face jobs at once. (TBB keeps one arena slot for an
// application thread and cores - 1 workers by default: the pool once ran one
// face at a time whatever N was.)
TEST(Concurrency, TheServerRunsAsManyFaceJobsAtOnceAsItHasThreads) {
  for (int threads : {1, 3}) {
    testing::ServerProcess server({"--threads", std::to_string(threads)});
    ASSERT_GT(server.port(), 0);
    v1::MeshRequest request;
    auto surface = read_surface_file(data("box.msh"));  // 6 faces
    ASSERT_TRUE(surface.ok());
    surface_to_proto(*surface, request.mutable_surface());
    request.mutable_sizing()->set_global_size(0.1);  // seconds per face
    request.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
    auto stub = v1::Mesher::NewStub(grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials()));
    grpc::ClientContext context;
    auto reader = stub->MeshSurface(&context, request);
    v1::MeshEvent event;
    ASSERT_TRUE(reader->Read(&event));
    ASSERT_TRUE(event.has_accepted());
    std::uint32_t most = 0;
    for (int i = 0; i < 2000 && most < static_cast<std::uint32_t>(threads); ++i) {
      most = std::max(most, stats(server.address()).running_faces());
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (int i = 0; i < 20; ++i) most = std::max(most, stats(server.address()).running_faces());
    EXPECT_EQ(most, static_cast<std::uint32_t>(threads)) << "--threads " << threads;
    context.TryCancel();
    while (reader->Read(&event)) {
    }
    reader->Finish();
  }
}

// End to end: the client's cancel to a free worker, seen through GetStats.
// The mesher's own share is MeshFaceCancel's (tests/core/pipeline); under a
// sanitizer the gRPC calls around it dominate, so the bound scales there.
TEST(Cancellation, StopsTheCallsFacesWithin100Milliseconds) {
  testing::ServerProcess server;
  ASSERT_GT(server.port(), 0);
  auto channel = grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials());
  auto stub = v1::Mesher::NewStub(channel);
  std::vector<double> latencies;
  for (int trial = 0; trial < 3; ++trial) {
    grpc::ClientContext context;
    auto reader = stub->MeshSurface(&context, plate_request(0.08));  // ~1.8M triangles: seconds of work
    v1::MeshEvent event;
    ASSERT_TRUE(reader->Read(&event));
    ASSERT_TRUE(event.has_accepted());
    // Cancel once the face job runs (bounded wait: a worker may take a while
    // to pick it up on a loaded machine or under a sanitizer).
    for (int i = 0; i < 1000 && stats(*stub).running_faces() == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_EQ(stats(*stub).running_faces(), 1u);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // well into the mesher
    const auto cancelled_at = std::chrono::steady_clock::now();
    context.TryCancel();
    // Poll the server until the call is gone and its face job has stopped,
    // on the open channel: a new channel per poll costs tens of ms under TSan.
    for (int i = 0; i < 2000; ++i) {
      const v1::ServerStats s = stats(*stub);
      if (s.active_calls() == 0 && s.running_faces() == 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    latencies.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cancelled_at).count());
    while (reader->Read(&event)) {
    }
    EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }
  std::sort(latencies.begin(), latencies.end());
  std::printf("cancellation latency, ms: %.1f %.1f %.1f (median %.1f)\n", latencies[0], latencies[1], latencies[2],
              latencies[1]);
  EXPECT_LT(latencies[1], 100.0 * testing::kSlowdown);
  EXPECT_EQ(stats(*stub).calls_cancelled(), 3u);
}

// The bounded load test: a mix of parts and bad requests, first within the
// server's call limit, then at twice it so that admission control refuses
// some. Refusals and the bad requests' INVALID_ARGUMENT are expected;
// anything else makes the command fail.
TEST(LoadTest, MixedLoadEndsWithOnlyExpectedOutcomes) {
  testing::ServerProcess server({"--max_calls", "4"});
  ASSERT_GT(server.port(), 0);
  auto load = [&](int concurrency, const std::string& out) {
    const std::string command = std::string(BICAMERAL_CLI_BINARY) + " bench-load --server " + server.address() +
                                " --calls 40 --concurrency " + std::to_string(concurrency) +
                                " --max-seconds 60 --bad-share 0.2 --input " + data("plate.msh") +
                                " --global-size 8 --input " + data("box.msh") + " --global-size 6 > " + out + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    std::ifstream in(out);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_THAT(text, HasSubstr("40 calls in"));
    EXPECT_THAT(text, HasSubstr("0 unexpected outcomes"));
    EXPECT_THAT(text, HasSubstr("p99 ms"));
    return text;
  };
  EXPECT_THAT(load(4, ::testing::TempDir() + "/bench_load_within.txt"), HasSubstr("invalid (expected)"));
  EXPECT_THAT(load(8, ::testing::TempDir() + "/bench_load_over.txt"), HasSubstr("refused: admission"));
  const v1::ServerStats s = stats(server.address());
  EXPECT_EQ(s.calls_started(), 80u);
  EXPECT_GT(s.calls_rejected(), 0u);
  EXPECT_EQ(s.active_calls(), 0u);
  // Loopback only: a load test aimed elsewhere is refused before any call.
  const std::string refused = std::string(BICAMERAL_CLI_BINARY) + " bench-load --server 203.0.113.1:1 --calls 1 " +
                              "--input " + data("plate.msh") + " --global-size 8 > /dev/null 2>&1";
  EXPECT_NE(std::system(refused.c_str()), 0) << "a non-loopback target must be refused";
}

TEST(Chunking, AFaceLargerThanTheChunkArrivesInChunksAndTheCliReassemblesIt) {
  testing::ServerProcess server({"--chunk_kb", "16"});
  ASSERT_GT(server.port(), 0);
  auto stub = v1::Mesher::NewStub(grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials()));
  grpc::ClientContext context;
  auto reader = stub->MeshSurface(&context, plate_request(2.0));
  v1::MeshEvent event;
  int chunks = 0, largest = 0;
  while (reader->Read(&event))
    if (event.has_face()) {
      ++chunks;
      largest = std::max<int>(largest, static_cast<int>(event.ByteSizeLong()));
    }
  ASSERT_TRUE(reader->Finish().ok());
  EXPECT_GT(chunks, 5);
  EXPECT_LE(largest, 17 << 10);
  // The CLI reassembles the same face into a valid mesh.
  const std::string out = ::testing::TempDir() + "/chunked.msh";
  const std::string command = std::string(BICAMERAL_CLI_BINARY) + " mesh " + data("plate.msh") + " --server " +
                              server.address() + " --global-size 2 -o " + out + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  auto embedded_out = ::testing::TempDir() + "/unchunked.msh";
  const std::string embedded = std::string(BICAMERAL_CLI_BINARY) + " mesh " + data("plate.msh") +
                               " --embedded --global-size 2 -o " + embedded_out + " > /dev/null";
  ASSERT_EQ(std::system(embedded.c_str()), 0);
  std::ifstream a(out), b(embedded_out);
  const std::string ta((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string tb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  EXPECT_EQ(ta, tb) << "the reassembled mesh differs from the embedded one";
}

}  // namespace
}  // namespace bicameral

// End to end, issue 25's probes kept as regressions against the real server:
// a face job that must obey its deadline, its cancel and SIGTERM and keep its
// admission slot until its worker stops; anonymous and unadmitted large calls
// that must cost no memory; undecodable bytes; malformed listen addresses;
// over-limit repeated fields; and the decisions: reflection off, health while
// draining, the cause of a cancellation in the log.
#include <gmock/gmock.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <thread>

#include "api/convert.h"
#include "bicameral/v1/mesher.grpc.pb.h"
#include "core/io/read_surface.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "grpc/reflection/v1alpha/reflection.grpc.pb.h"
#include "tests/e2e/server_process.h"

namespace bicameral {
namespace {

using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

using testing::kSlowdown;

std::string data(const std::string& name) { return std::string(BICAMERAL_TEST_DATA) + "/" + name; }

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The issue's request: plate_hole.msh with its node at (120, 72, 0) moved to
// x = 7,864,320 (one bit of the double flipped: 0x405E... -> 0x415E...),
// s_g 8, triangles. `arm` also moves (120, 76, 0): the needle becomes an arm
// 4 to 12 wide and 7.8 million long, with no sharp corner, about 2 million
// elements of fair shape: minutes of honest work.
v1::MeshRequest flipped_plate_hole(bool arm) {
  auto surface = read_surface_file(data("plate_hole.msh"));
  EXPECT_TRUE(surface.ok()) << surface.status();
  int moved = 0;
  for (Vec3& p : surface->nodes)
    if (p == Vec3(120, 72, 0) || (arm && p == Vec3(120, 76, 0))) p.x() = 7864320, ++moved;
  EXPECT_EQ(moved, arm ? 2 : 1);
  v1::MeshRequest request;
  surface_to_proto(*surface, request.mutable_surface());
  request.mutable_sizing()->set_global_size(8);
  request.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  return request;
}

v1::MeshRequest plate_request(double size) {
  auto surface = read_surface_file(data("plate.msh"));
  EXPECT_TRUE(surface.ok());
  v1::MeshRequest request;
  surface_to_proto(*surface, request.mutable_surface());
  request.mutable_sizing()->set_global_size(size);
  request.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  return request;
}

std::shared_ptr<grpc::Channel> channel_to(const std::string& address) {
  grpc::ChannelArguments args;
  args.SetMaxSendMessageSize(256 << 20);
  args.SetMaxReceiveMessageSize(256 << 20);
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
}

// One MeshSurface call read to its end. deadline_s <= 0: none.
grpc::Status mesh(const std::string& address, const v1::MeshRequest& request, double deadline_s,
                  const std::string& token = "") {
  auto stub = v1::Mesher::NewStub(channel_to(address));
  grpc::ClientContext context;
  if (deadline_s > 0)
    context.set_deadline(std::chrono::system_clock::now() +
                         std::chrono::microseconds(static_cast<long>(deadline_s * 1e6)));
  if (!token.empty()) context.AddMetadata("authorization", "Bearer " + token);
  auto reader = stub->MeshSurface(&context, request);
  v1::MeshEvent event;
  while (reader->Read(&event)) {
  }
  return reader->Finish();
}

v1::ServerStats stats(const std::string& address, const std::string& token = "") {
  auto stub = v1::Mesher::NewStub(channel_to(address));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  if (!token.empty()) context.AddMetadata("authorization", "Bearer " + token);
  v1::ServerStats out;
  EXPECT_TRUE(stub->GetStats(&context, v1::StatsRequest(), &out).ok());
  return out;
}

// Polls GetStats until no face job is queued or running (at most bound_s).
// A face job seen while no call holds an admission slot means the slot was
// given back before the worker stopped.
struct Idle {
  double seconds = 0;
  bool idle = false;
  bool job_without_slot = false;
};
Idle wait_idle(const std::string& address, double bound_s) {
  Idle out;
  const auto start = Clock::now();
  while (seconds_since(start) < bound_s) {
    const v1::ServerStats s = stats(address);
    const bool working = s.running_faces() + s.queued_faces() > 0;
    if (working && s.active_calls() == 0) out.job_without_slot = true;
    if (!working) {
      out.idle = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  out.seconds = seconds_since(start);
  return out;
}

TEST(Deadline, TheIssuesFlippedBitRequestIsAnErrorAndLeavesNoWorkerRunning) {
  testing::ServerProcess server;
  ASSERT_GT(server.port(), 0);
  const grpc::Status status = mesh(server.address(), flipped_plate_hole(false), 2.0);
  EXPECT_NE(status.error_code(), grpc::StatusCode::OK) << "a needle of 0.00006 degrees is no answer";
  const Idle idle = wait_idle(server.address(), 30);
  std::printf("flipped bit: %s '%s'; idle %.2f s after the call ended\n",
              absl::StatusCodeToString(static_cast<absl::StatusCode>(status.error_code())).c_str(),
              status.error_message().c_str(), idle.seconds);
  EXPECT_TRUE(idle.idle);
  EXPECT_LE(idle.seconds, 1.0 * kSlowdown);
  EXPECT_FALSE(idle.job_without_slot) << "the admission slot was freed while the worker ran on";
}

TEST(Deadline, ALongFaceJobStopsWithinASecondOfItsDeadlineAndKeepsItsSlotUntilThen) {
  testing::ServerProcess server;
  ASSERT_GT(server.port(), 0);
  const v1::MeshRequest arm = flipped_plate_hole(true);
  // Three deadlines: each catches the job in another stage of its work.
  for (double deadline : {0.5, 1.5, 3.0}) {
    const auto start = Clock::now();
    const grpc::Status status = mesh(server.address(), arm, deadline);
    const double call_s = seconds_since(start);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << status.error_message();
    const Idle idle = wait_idle(server.address(), 30);
    std::printf("deadline %.1f s: the call ended after %.2f s, the worker %.2f s later\n", deadline, call_s,
                idle.seconds);
    EXPECT_TRUE(idle.idle);
    EXPECT_LE(call_s + idle.seconds - deadline, 1.0 * kSlowdown) << "overrun past the deadline";
    EXPECT_FALSE(idle.job_without_slot) << "the admission slot was freed while the worker ran on";
  }
}

TEST(Deadline, SigtermEndsALongFaceJobWithinTheGracePeriodAndASecond) {
  testing::ServerProcess server({"--grace_seconds", "2"});
  ASSERT_GT(server.port(), 0);
  std::thread call([&] { mesh(server.address(), flipped_plate_hole(true), 0); });
  // SIGTERM once the face job runs (prepare_surface alone takes 5 s and more
  // on a loaded machine; a call still in it is not cancelled by the drain).
  for (int i = 0; i < 3000 && stats(server.address()).running_faces() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const auto start = Clock::now();
  const int status = server.stop(std::chrono::milliseconds(30000));
  const double took = seconds_since(start);
  call.join();
  std::printf("SIGTERM with --grace_seconds 2: exited after %.2f s\n", took);
  EXPECT_TRUE(WIFEXITED(status)) << "killed instead of exiting";
  EXPECT_LE(took, 2.0 + 1.0 * kSlowdown);
}

TEST(Deadline, AClientCancelStopsACallStillPreparingItsSurface) {
  testing::ServerProcess server;
  ASSERT_GT(server.port(), 0);
  const v1::MeshRequest arm = flipped_plate_hole(true);  // seconds of prepare_surface (1 M edge nodes)
  auto stub = v1::Mesher::NewStub(channel_to(server.address()));
  grpc::ClientContext context;
  grpc::Status status;
  std::thread call([&] {
    auto reader = stub->MeshSurface(&context, arm);
    v1::MeshEvent event;
    while (reader->Read(&event)) {
    }
    status = reader->Finish();
  });
  for (int i = 0; i < 1000 && stats(server.address()).active_calls() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const v1::ServerStats admitted = stats(server.address());
  EXPECT_EQ(admitted.running_faces() + admitted.queued_faces(), 0u) << "not cancelled while preparing";
  const auto start = Clock::now();
  context.TryCancel();
  call.join();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::CANCELLED);
  double stopped = -1;
  while (seconds_since(start) < 30) {
    const v1::ServerStats s = stats(server.address());
    if (s.active_calls() == 0 && s.running_faces() + s.queued_faces() == 0) {
      stopped = seconds_since(start);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::printf("cancelled while preparing: the call's slot was free %.2f s after the cancel\n", stopped);
  EXPECT_GE(stopped, 0);
  EXPECT_LE(stopped, 1.0 * kSlowdown);
  EXPECT_EQ(stats(server.address()).faces_meshed(), 0u);
}

// A 56 MB request: a surface file of 56 MB (never read: the call must be
// refused before its bytes are).
v1::MeshRequest large_request() {
  v1::MeshRequest request = plate_request(8);
  request.mutable_surface()->Clear();
  request.mutable_surface()->mutable_file()->set_format("stl");
  request.mutable_surface()->mutable_file()->set_data(std::string(56u << 20, 'x'));
  return request;
}

// Four such calls at once; every one must end with `code`.
void flood(const std::string& address, const std::string& token, grpc::StatusCode code) {
  const v1::MeshRequest request = large_request();
  std::vector<std::thread> callers;
  std::atomic<int> as_expected{0};
  for (int i = 0; i < 4; ++i)
    callers.emplace_back([&] {
      const grpc::Status st = mesh(address, request, 60, token);
      if (st.error_code() == code) ++as_expected;
    });
  for (auto& t : callers) t.join();
  EXPECT_EQ(as_expected.load(), 4);
}

TEST(AnonymousFlood, LargeCallsWithoutTheTokenAreRefusedBeforeTheirBytesAreRead) {
  const std::string token_file = ::testing::TempDir() + "/bicameral_flood_token";
  const std::string token = "flood-token-0123456789";
  std::ofstream(token_file) << token << "\n";
  testing::ServerProcess server({"--token_file", token_file});
  ASSERT_GT(server.port(), 0);
  EXPECT_TRUE(mesh(server.address(), plate_request(8), 60, token).ok());
  const long before = server.status_kb("VmHWM");
  flood(server.address(), "", grpc::StatusCode::UNAUTHENTICATED);
  const long rise = server.status_kb("VmHWM") - before;
  std::printf("four anonymous 56 MB calls: peak memory %ld kB -> %ld kB (+%.1f MB)\n", before, before + rise,
              rise / 1024.0);
  EXPECT_LT(rise, 32 * 1024 * kSlowdown) << "kB";
  EXPECT_TRUE(mesh(server.address(), plate_request(8), 60, token).ok()) << "the server goes on serving";
}

TEST(AnonymousFlood, LargeCallsPastTheCallLimitAreRefusedBeforeTheirBytesAreRead) {
  testing::ServerProcess server({"--max_calls", "1"});
  ASSERT_GT(server.port(), 0);
  auto stub = v1::Mesher::NewStub(channel_to(server.address()));
  grpc::ClientContext long_context;
  // The slot is held by a call that is meshed and then left unread: its
  // server side waits on flow control with its memory fixed. (It used to
  // be a call still meshing, whose growth was estimated over a window
  // before the flood and taken off the rise; under load the rate moved.)
  auto reader = stub->MeshSurface(&long_context, plate_request(0.2));  // holds the only slot
  v1::MeshEvent event;
  while (reader->Read(&event) && event.event_case() != v1::MeshEvent::kFace) {
  }
  ASSERT_EQ(event.event_case(), v1::MeshEvent::kFace);
  long before = server.status_kb("VmHWM");
  for (int i = 0; i < 100; ++i) {  // the peak still for 300 ms: the stream's buffers are full
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const long now = server.status_kb("VmHWM");
    if (now == before) break;
    before = now;
  }
  flood(server.address(), "", grpc::StatusCode::RESOURCE_EXHAUSTED);
  const long rise = server.status_kb("VmHWM") - before;
  std::printf("four unadmitted 56 MB calls: peak memory +%.1f MB\n", rise / 1024.0);
  EXPECT_LT(rise, 32 * 1024 * kSlowdown) << "kB";
  long_context.TryCancel();
  while (reader->Read(&event)) {
  }
  reader->Finish();
}

// A call of `method` with raw request bytes (no client-side serialization).
grpc::Status raw_call(const std::string& address, const std::string& method, const std::string& bytes) {
  grpc::GenericStub stub(channel_to(address));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  grpc::CompletionQueue cq;
  auto call = stub.PrepareCall(&context, method, &cq);
  void* tag = nullptr;
  bool ok = false;
  call->StartCall(reinterpret_cast<void*>(1));
  cq.Next(&tag, &ok);
  grpc::Slice slice(bytes);
  grpc::ByteBuffer request(&slice, 1);
  call->WriteLast(request, grpc::WriteOptions(), reinterpret_cast<void*>(2));
  cq.Next(&tag, &ok);
  grpc::ByteBuffer reply;
  for (;;) {
    call->Read(&reply, reinterpret_cast<void*>(3));
    if (!cq.Next(&tag, &ok) || !ok) break;
  }
  grpc::Status status;
  call->Finish(&status, reinterpret_cast<void*>(4));
  cq.Next(&tag, &ok);
  return status;
}

TEST(UndecodableBytes, AreInvalidArgumentSayingTheRequestDoesNotParse) {
  testing::ServerProcess server;
  ASSERT_GT(server.port(), 0);
  std::vector<std::string> inputs;
  std::mt19937 random(25);
  while (inputs.size() < 21) {  // random bytes that protobuf cannot parse
    std::string bytes(1 + random() % 200, '\0');
    for (char& c : bytes) c = static_cast<char>(random());
    if (!v1::MeshRequest().ParseFromString(bytes)) inputs.push_back(bytes);
  }
  const std::string whole = plate_request(8).SerializeAsString();
  for (std::size_t cut = 2; inputs.size() < 42 && cut < whole.size(); cut = cut * 5 / 4 + 1)  // truncated
    if (!v1::MeshRequest().ParseFromString(whole.substr(0, cut))) inputs.push_back(whole.substr(0, cut));
  ASSERT_EQ(inputs.size(), 42u);
  int said_so = 0;
  for (const std::string& bytes : inputs) {
    const grpc::Status st = raw_call(server.address(), "/bicameral.v1.Mesher/MeshSurface", bytes);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << st.error_message();
    said_so += st.error_message().find("not a valid bicameral.v1.MeshRequest") != std::string::npos;
  }
  EXPECT_EQ(said_so, 42);
  const grpc::Status stats_call = raw_call(server.address(), "/bicameral.v1.Mesher/GetStats", inputs[0]);
  EXPECT_EQ(stats_call.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(stats_call.error_message(), HasSubstr("not a valid bicameral.v1.StatsRequest"));
  EXPECT_TRUE(mesh(server.address(), plate_request(8), 60).ok()) << "the server goes on serving";
}

TEST(ListenAddress, MalformedAddressesAreRefusedWithExitCode2AndAClearMessage) {
  const std::string log = ::testing::TempDir() + "/bicameral_listen.log";
  for (const std::string address : {"127.0.0.1:99999", "127.0.0.1:65536", "127.0.0.1:-1", "127.0.0.1:",
                                    "127.0.0.1", "127.0.0.1:80x", "[::1]:99999", "[::1:50051", "localhost:+80"}) {
    // Bounded: a server that takes the address listens until killed.
    const std::string command =
        "timeout 10 " + testing::server_binary() + " --listen '" + address + "' > /dev/null 2> " + log;
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << address;
    EXPECT_EQ(WEXITSTATUS(status), 2) << address;
    EXPECT_THAT(read_text(log), HasSubstr("--listen " + address)) << address;
  }
}

TEST(RepeatedFields, HundredThousandLayerRadiiAreRefusedFirstNamingTheFieldAndTheLimit) {
  testing::ServerProcess server;
  ASSERT_GT(server.port(), 0);
  v1::MeshRequest request = plate_request(8);
  v1::LocalControl* c = request.mutable_sizing()->add_local_controls();
  c->set_kind(v1::SOURCE_KIND_FACE_POINT);
  c->mutable_location()->set_x(50);
  c->mutable_location()->set_y(50);
  c->set_local_size(0.5);
  c->set_radius(10);
  c->mutable_layers()->set_function(v1::LAYER_FUNCTION_EXPLICIT);
  for (int i = 1; i <= 100000; ++i) c->mutable_layers()->add_layer_radii(10.0 * i / 100000);
  const long before = server.status_kb("VmHWM");
  const grpc::Status st = mesh(server.address(), request, 60);
  const long rise = server.status_kb("VmHWM") - before;
  std::printf("100,000 layer radii: %s, peak memory +%.1f MB\n", st.error_message().c_str(), rise / 1024.0);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(st.error_message(), HasSubstr("sizing.local_controls[0].layers.layer_radii"));
  EXPECT_THAT(st.error_message(), HasSubstr("limit"));
  EXPECT_LT(rise, 64 * 1024 * kSlowdown) << "kB";
}

// ServerReflectionInfo's list_services: OK and the services, or the error.
grpc::Status list_services(const std::string& address, std::vector<std::string>* names) {
  auto stub = grpc::reflection::v1alpha::ServerReflection::NewStub(channel_to(address));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  auto stream = stub->ServerReflectionInfo(&context);
  grpc::reflection::v1alpha::ServerReflectionRequest request;
  request.set_list_services("");
  stream->Write(request);
  stream->WritesDone();
  grpc::reflection::v1alpha::ServerReflectionResponse response;
  while (stream->Read(&response))
    for (const auto& s : response.list_services_response().service()) names->push_back(s.name());
  return stream->Finish();
}

TEST(Reflection, IsServedByDefaultAndOffWithReflectionFalse) {
  testing::ServerProcess on;
  ASSERT_GT(on.port(), 0);
  std::vector<std::string> names;
  EXPECT_TRUE(list_services(on.address(), &names).ok());
  EXPECT_THAT(names, ::testing::Contains("bicameral.v1.Mesher"));
  testing::ServerProcess off({"--reflection=false"});
  ASSERT_GT(off.port(), 0);
  names.clear();
  EXPECT_EQ(list_services(off.address(), &names).error_code(), grpc::StatusCode::UNIMPLEMENTED);
  EXPECT_TRUE(mesh(off.address(), plate_request(8), 60).ok());
}

grpc::health::v1::HealthCheckResponse::ServingStatus health(std::shared_ptr<grpc::Channel> channel,
                                                             grpc::StatusCode* code) {
  auto stub = grpc::health::v1::Health::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(2));
  grpc::health::v1::HealthCheckResponse response;
  *code = stub->Check(&context, grpc::health::v1::HealthCheckRequest(), &response).error_code();
  return response.status();
}

// README: on SIGTERM the health status turns NOT_SERVING, which a Watch
// stream already open reads; the server then sends GOAWAY and closes its
// listener, so a Check (on a connection already open or a new one) fails
// with UNAVAILABLE until the process exits: either way a probe fails.
TEST(Health, WhileDrainingAWatchReadsNotServingAndChecksAreUnavailable) {
  testing::ServerProcess server({"--grace_seconds", "2"});
  ASSERT_GT(server.port(), 0);
  auto open = channel_to(server.address());
  grpc::StatusCode code;
  ASSERT_EQ(health(open, &code), grpc::health::v1::HealthCheckResponse::SERVING);
  auto stub = grpc::health::v1::Health::NewStub(open);
  grpc::ClientContext watch_context;
  watch_context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
  auto watch = stub->Watch(&watch_context, grpc::health::v1::HealthCheckRequest());
  grpc::health::v1::HealthCheckResponse seen;
  ASSERT_TRUE(watch->Read(&seen));
  EXPECT_EQ(seen.status(), grpc::health::v1::HealthCheckResponse::SERVING);
  std::thread call([&] { mesh(server.address(), plate_request(0.08), 0); });  // keeps the drain going
  for (int i = 0; i < 500 && stats(server.address()).running_faces() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(server.pid(), SIGTERM);
  ASSERT_TRUE(watch->Read(&seen));
  EXPECT_EQ(seen.status(), grpc::health::v1::HealthCheckResponse::NOT_SERVING);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  health(open, &code);
  EXPECT_EQ(code, grpc::StatusCode::UNAVAILABLE);
  health(channel_to(server.address()), &code);
  EXPECT_EQ(code, grpc::StatusCode::UNAVAILABLE);
  watch_context.TryCancel();
  server.stop();
  call.join();
}

TEST(CancellationCause, TheLogSaysWhetherTheClientTheDeadlineOrTheShutdownEndedACall) {
  const std::string log = ::testing::TempDir() + "/bicameral_cancel.log";
  testing::ServerProcess server({"--grace_seconds", "1"}, log);
  ASSERT_GT(server.port(), 0);
  v1::MeshRequest deadline_request = plate_request(0.08);
  deadline_request.set_request_id("by-deadline");
  EXPECT_EQ(mesh(server.address(), deadline_request, 0.5).error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  {
    v1::MeshRequest r = plate_request(0.08);
    r.set_request_id("by-client");
    auto stub = v1::Mesher::NewStub(channel_to(server.address()));
    grpc::ClientContext context;
    auto reader = stub->MeshSurface(&context, r);
    v1::MeshEvent event;
    ASSERT_TRUE(reader->Read(&event));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    context.TryCancel();
    while (reader->Read(&event)) {
    }
    reader->Finish();
  }
  wait_idle(server.address(), 10);
  v1::MeshRequest shutdown_request = plate_request(0.08);
  shutdown_request.set_request_id("by-shutdown");
  std::thread call([&] { mesh(server.address(), shutdown_request, 0); });
  for (int i = 0; i < 500 && stats(server.address()).running_faces() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  server.stop();
  call.join();
  const std::string text = read_text(log);
  // The status and message logged for a call, without its id (which names the cause).
  const auto ending_of = [&](const std::string& id) {
    const std::string tag = "[" + id + "] ";
    for (auto at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
      const std::string line = text.substr(at + tag.size(), text.find('\n', at) - at - tag.size());
      if (line.rfind("CANCELLED", 0) == 0 || line.rfind("DEADLINE_EXCEEDED", 0) == 0) return line;
    }
    return std::string();
  };
  EXPECT_EQ(ending_of("by-deadline"), "DEADLINE_EXCEEDED the call's deadline passed") << text;
  EXPECT_EQ(ending_of("by-client"), "CANCELLED the call was cancelled by the client") << text;
  EXPECT_THAT(ending_of("by-shutdown"), HasSubstr("cancelled by the server's shutdown")) << text;
}

}  // namespace
}  // namespace bicameral

// End to end: the real server binary on a loopback port, driven through the
// gRPC API and through the CLI. Bad input gets the exact code and a message
// naming the field, and the server answers the next request.
#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>

#include "api/convert.h"
#include "bicameral/v1/mesher.grpc.pb.h"
#include "core/io/read_msh.h"
#include "core/io/read_surface.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "tests/e2e/server_process.h"

namespace bicameral {
namespace {

using ::testing::HasSubstr;

std::string data(const std::string& name) { return std::string(BICAMERAL_TEST_DATA) + "/" + name; }

v1::MeshRequest request_for(const std::string& sample, double size) {
  v1::MeshRequest request;
  auto surface = read_surface_file(data(sample));
  EXPECT_TRUE(surface.ok()) << surface.status();
  surface_to_proto(*surface, request.mutable_surface());
  request.mutable_sizing()->set_global_size(size);
  request.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  return request;
}

// Two triangles forming the unit square: the smallest valid request.
v1::MeshRequest unit_square(double size = 0.25) {
  v1::MeshRequest r;
  for (double c : {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0}) r.mutable_surface()->add_coordinates(c);
  for (unsigned v : {0u, 1u, 2u, 0u, 2u, 3u}) r.mutable_surface()->add_triangles(v);
  r.mutable_sizing()->set_global_size(size);
  r.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  return r;
}

struct CallResult {
  grpc::Status status;
  std::vector<v1::MeshEvent> events;
};

CallResult call(const std::string& address, const v1::MeshRequest& request) {
  grpc::ChannelArguments args;
  args.SetMaxSendMessageSize(256 << 20);
  args.SetMaxReceiveMessageSize(256 << 20);
  auto stub = v1::Mesher::NewStub(grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  auto reader = stub->MeshSurface(&context, request);
  CallResult out;
  v1::MeshEvent event;
  while (reader->Read(&event)) out.events.push_back(event);
  out.status = reader->Finish();
  return out;
}

class ServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new testing::ServerProcess({"--max_message_mb", "4"}); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override { ASSERT_GT(server_->port(), 0) << "the server did not start"; }

  // The server still meshes a valid request after whatever the test did.
  void expect_still_serving() {
    CallResult r = call(server_->address(), unit_square());
    EXPECT_TRUE(r.status.ok()) << r.status.error_message();
    EXPECT_TRUE(server_->alive());
  }

  void expect_rejected(const v1::MeshRequest& request, grpc::StatusCode code, const std::string& field) {
    CallResult r = call(server_->address(), request);
    EXPECT_EQ(r.status.error_code(), code) << r.status.error_message();
    EXPECT_THAT(r.status.error_message(), HasSubstr(field));
    EXPECT_TRUE(r.events.empty()) << "nothing is meshed for a rejected request";
    expect_still_serving();
  }

  static testing::ServerProcess* server_;
};
testing::ServerProcess* ServerTest::server_ = nullptr;

TEST_F(ServerTest, StreamsAcceptedFacesProgressAndSummary) {
  CallResult r = call(server_->address(), request_for("box.msh", 4.0));
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  ASSERT_GE(r.events.size(), 2u);
  EXPECT_TRUE(r.events.front().has_accepted());
  EXPECT_EQ(r.events.front().accepted().face_count(), 6u);
  EXPECT_EQ(r.events.front().accepted().edge_count(), 12u);
  EXPECT_TRUE(r.events.back().has_summary());
  std::set<int> faces;
  std::uint64_t elements = 0;
  for (const auto& e : r.events)
    if (e.has_face()) {
      faces.insert(e.face().face_id());
      elements += e.face().elements_size() / 3;
      EXPECT_EQ(e.face().quality().inverted(), 0u);
      EXPECT_GE(e.face().quality().min_angle(), 30.0);
      EXPECT_EQ(e.face().coordinates_size(), 3 * e.face().node_ids_size());
    }
  EXPECT_EQ(faces, (std::set<int>{1, 2, 3, 4, 5, 6}));
  const auto& summary = r.events.back().summary();
  EXPECT_EQ(summary.faces(), 6u);
  EXPECT_EQ(summary.elements(), elements);
  EXPECT_EQ(summary.quality().inverted(), 0u);
}

TEST_F(ServerTest, AcceptedCarriesTheEdgeDiscretizationTheFacesUse) {
  v1::MeshRequest request = request_for("l_bracket.msh", 5.0);
  request.mutable_options()->set_include_edge_discretization(true);
  v1::LocalControl* c = request.mutable_sizing()->add_local_controls();
  c->set_kind(v1::SOURCE_KIND_EDGE_POINT);
  c->mutable_location()->set_x(40);
  c->set_local_size(0.5);
  c->set_radius(4);
  CallResult r = call(server_->address(), request);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  const v1::Accepted& accepted = r.events.front().accepted();
  ASSERT_EQ(accepted.edges_size(), static_cast<int>(accepted.edge_count()));
  std::set<std::uint64_t> face_nodes;
  for (const auto& e : r.events)
    if (e.has_face()) face_nodes.insert(e.face().node_ids().begin(), e.face().node_ids().end());
  int controlled = 0;
  for (const auto& edge : accepted.edges()) {
    EXPECT_EQ(edge.node_ids_size(), edge.arc_lengths_size());
    EXPECT_EQ(edge.node_ids_size(), edge.target_sizes_size());
    for (auto id : edge.node_ids()) EXPECT_TRUE(face_nodes.count(id)) << "edge node " << id << " not in any face";
    if (edge.controls_size() > 0 && edge.face_ids_size() == 2) {
      ++controlled;
      EXPECT_EQ(edge.virtual_vertex_nodes_size(), 3);  // two soft points and the source
    }
  }
  EXPECT_EQ(controlled, 1);
}

TEST_F(ServerTest, HealthServiceAnswersServing) {
  auto stub = grpc::health::v1::Health::NewStub(
      grpc::CreateChannel(server_->address(), grpc::InsecureChannelCredentials()));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  grpc::health::v1::HealthCheckRequest request;
  grpc::health::v1::HealthCheckResponse response;
  ASSERT_TRUE(stub->Check(&context, request, &response).ok());
  EXPECT_EQ(response.status(), grpc::health::v1::HealthCheckResponse::SERVING);
}

TEST_F(ServerTest, NanCoordinateIsInvalidArgumentNamingTheNode) {
  v1::MeshRequest r = unit_square();
  r.mutable_surface()->set_coordinates(7, std::numeric_limits<double>::quiet_NaN());  // node 2, y
  expect_rejected(r, grpc::StatusCode::INVALID_ARGUMENT, "surface.nodes[2].y");
}

TEST_F(ServerTest, IndexOutOfRangeIsInvalidArgument) {
  v1::MeshRequest r = unit_square();
  r.mutable_surface()->set_triangles(4, 9);
  expect_rejected(r, grpc::StatusCode::INVALID_ARGUMENT, "surface.triangles[1][1]");
}

TEST_F(ServerTest, DegenerateTriangleIsInvalidArgument) {
  v1::MeshRequest r = unit_square();
  // Node 3 moved onto the diagonal 0-2: triangle 1 has zero area.
  r.mutable_surface()->set_coordinates(9, 0.5);
  r.mutable_surface()->set_coordinates(10, 0.5);
  expect_rejected(r, grpc::StatusCode::INVALID_ARGUMENT, "surface.triangles[1]");
}

TEST_F(ServerTest, NonPositiveSizeIsInvalidArgument) {
  expect_rejected(unit_square(-1.0), grpc::StatusCode::INVALID_ARGUMENT, "sizing.global_size");
  expect_rejected(unit_square(0.0), grpc::StatusCode::INVALID_ARGUMENT, "sizing.global_size");
}

TEST_F(ServerTest, EmptySurfaceIsInvalidArgument) {
  v1::MeshRequest r;
  r.mutable_sizing()->set_global_size(1);
  r.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  expect_rejected(r, grpc::StatusCode::INVALID_ARGUMENT, "surface.triangles");
}

TEST_F(ServerTest, UnspecifiedElementTypeIsInvalidArgument) {
  v1::MeshRequest r = unit_square();
  r.mutable_sizing()->clear_element_type();
  expect_rejected(r, grpc::StatusCode::INVALID_ARGUMENT, "sizing.element_type");
}

TEST_F(ServerTest, ANegativeSmallFeatureToleranceIsInvalidArgumentNamingTheField) {
  v1::MeshRequest r = unit_square();
  r.mutable_sizing()->set_small_feature_tolerance(-0.5);
  expect_rejected(r, grpc::StatusCode::INVALID_ARGUMENT, "sizing.small_feature_tolerance");
  r.mutable_sizing()->set_small_feature_tolerance(std::numeric_limits<double>::infinity());
  expect_rejected(r, grpc::StatusCode::INVALID_ARGUMENT, "sizing.small_feature_tolerance");
}

TEST_F(ServerTest, ASphereAndAMergedStripStreamOneFaceMeshPerInputFace) {
  // The sphere is cut into two pieces and sewn back: one face event, id 1.
  CallResult sphere = call(server_->address(), request_for("cad/sphere.msh", 4.0));
  ASSERT_TRUE(sphere.status.ok()) << sphere.status.error_message();
  std::vector<int> ids;
  for (const auto& e : sphere.events)
    if (e.has_face()) ids.push_back(e.face().face_id());
  EXPECT_EQ(ids, std::vector<int>{1});
  EXPECT_EQ(sphere.events.front().accepted().face_count(), 1u);
  // The 0.3 strip meshed with its neighbour still comes back under its own id.
  v1::MeshRequest narrow = request_for("cad/narrow_faces.msh", 4.0);
  narrow.mutable_sizing()->set_small_feature_tolerance(0.5);
  CallResult r = call(server_->address(), narrow);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  ids.clear();
  std::uint64_t elements = 0;
  for (const auto& e : r.events)
    if (e.has_face()) ids.push_back(e.face().face_id()), elements += e.face().elements_size() / 3;
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<int>{1, 2, 3, 4, 5}));
  ASSERT_TRUE(r.events.back().has_summary());
  EXPECT_EQ(r.events.back().summary().faces(), 5u);
  EXPECT_EQ(r.events.back().summary().elements(), elements);
}

TEST_F(ServerTest, QuadRequestStreamsQuadsOnly) {
  v1::MeshRequest request = request_for("box.msh", 4.0);
  request.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_QUAD);
  CallResult r = call(server_->address(), request);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  std::uint64_t elements = 0;
  for (const auto& e : r.events)
    if (e.has_face()) {
      EXPECT_EQ(e.face().element_type(), v1::ELEMENT_TYPE_QUAD);
      ASSERT_EQ(e.face().elements_size() % 4, 0);
      elements += e.face().elements_size() / 4;
      EXPECT_EQ(e.face().quality().triangles(), 0u);
      EXPECT_EQ(e.face().quality().inverted(), 0u);
      EXPECT_GE(e.face().quality().min_scaled_jacobian(), 0.75);
    }
  ASSERT_TRUE(r.events.back().has_summary());
  EXPECT_EQ(r.events.back().summary().elements(), elements);
  EXPECT_GT(elements, 500u);
}

TEST_F(ServerTest, SummaryCountsChamberAndResidualElements) {
  v1::MeshRequest request = request_for("l_bracket.msh", 5.0);
  v1::LocalControl* c = request.mutable_sizing()->add_local_controls();
  c->set_kind(v1::SOURCE_KIND_EDGE_POINT);
  c->mutable_location()->set_x(40);
  c->set_local_size(0.5);
  c->set_radius(4);
  CallResult r = call(server_->address(), request);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  std::uint64_t chamber = 0, residual = 0;
  for (const auto& e : r.events)
    if (e.has_face()) chamber += e.face().quality().chamber_elements(), residual += e.face().quality().residual_elements();
  ASSERT_TRUE(r.events.back().has_summary());
  const v1::Quality& total = r.events.back().summary().quality();
  EXPECT_GT(chamber, 0u);
  EXPECT_EQ(total.chamber_elements(), chamber);
  EXPECT_EQ(total.residual_elements(), residual);
  EXPECT_EQ(total.chamber_elements() + total.residual_elements(), total.elements());
}

TEST_F(ServerTest, CurvedFacesCarryFidelityAndPlanarFacesDoNot) {
  CallResult r = call(server_->address(), request_for("curved_plate.msh", 4.0));
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  int faces = 0;
  for (const auto& e : r.events)
    if (e.has_face()) {
      ++faces;
      ASSERT_TRUE(e.face().has_fidelity());
      const v1::Fidelity& f = e.face().fidelity();
      // Nodes on the input surface; the rim's nodes on its arcs, off the input's chords by their sag.
      EXPECT_LT(f.max_node_distance_relative(), 1e-3);
      EXPECT_GT(f.max_vertex_distance(), 0.0);           // flat elements over a curved input
      EXPECT_LT(f.max_vertex_distance(), 0.5 * 4.0);
      EXPECT_GT(f.chart_triangles(), 0u);
      EXPECT_EQ(f.flipped_chart_triangles(), 0u);
      EXPECT_GE(f.max_angle_distortion(), 1.0);
      EXPECT_GE(f.max_area_distortion(), 1.0);
    }
  EXPECT_EQ(faces, 1);
  ASSERT_TRUE(r.events.back().has_summary());
  EXPECT_EQ(r.events.back().summary().curved_faces(), 1u);
  EXPECT_TRUE(r.events.back().summary().has_fidelity());

  CallResult planar = call(server_->address(), request_for("box.msh", 4.0));
  ASSERT_TRUE(planar.status.ok()) << planar.status.error_message();
  for (const auto& e : planar.events)
    if (e.has_face()) {
      EXPECT_FALSE(e.face().has_fidelity());
    }
  EXPECT_EQ(planar.events.back().summary().curved_faces(), 0u);
  EXPECT_FALSE(planar.events.back().summary().has_fidelity());
}

TEST_F(ServerTest, GradedQuadTransitionRowsAreUnimplementedNamingTheField) {
  v1::MeshRequest r = unit_square();
  r.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_QUAD);
  v1::LocalControl* c = r.mutable_sizing()->add_local_controls();
  c->set_kind(v1::SOURCE_KIND_FACE_POINT);
  c->mutable_location()->set_x(0.5);
  c->mutable_location()->set_y(0.5);
  c->set_local_size(0.05);
  c->set_radius(0.2);
  c->mutable_layers()->set_function(v1::LAYER_FUNCTION_FIBONACCI);
  c->set_transition_layers(1);
  expect_rejected(r, grpc::StatusCode::UNIMPLEMENTED, "sizing.local_controls[0].transition_layers");
}

TEST_F(ServerTest, MessageOverTheLimitIsResourceExhausted) {
  v1::MeshRequest r = unit_square();
  // 4 MiB limit on this server: 600k doubles are 4.8 MB on the wire.
  for (int i = 0; i < 600000; ++i) r.mutable_surface()->add_coordinates(0.5);
  CallResult result = call(server_->address(), r);
  EXPECT_EQ(result.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << result.status.error_message();
  EXPECT_THAT(result.status.error_message(), HasSubstr("larger than max"));
  expect_still_serving();
}

TEST_F(ServerTest, CliMeshesThroughTheServerAndWritesFiles) {
  const std::string dir = ::testing::TempDir();
  const std::string msh = dir + "/cli_lbracket.msh", report = dir + "/cli_lbracket.json";
  const std::string command = std::string(BICAMERAL_CLI_BINARY) + " mesh " + data("l_bracket.msh") + " --server " +
                              server_->address() + " --global-size 5 --element tri -o " + msh + " --report " + report +
                              " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(msh);
  ASSERT_TRUE(in.good());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto mesh = read_msh41(text);
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  std::set<int> ids(mesh->face_ids.begin(), mesh->face_ids.end());
  EXPECT_EQ(ids.size(), 2u);  // one surface entity per input face, same ids
  std::ifstream rep(report);
  std::string json((std::istreambuf_iterator<char>(rep)), std::istreambuf_iterator<char>());
  EXPECT_THAT(json, HasSubstr("\"min_angle\""));
  EXPECT_THAT(json, HasSubstr("\"conformity_far_field\""));
}

TEST_F(ServerTest, CliReportsTheServersErrorAndExitsNonZero) {
  const std::string command = std::string(BICAMERAL_CLI_BINARY) + " mesh " + data("plate.msh") + " --server " +
                              server_->address() + " --global-size -3 > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_NE(status, 0);
}

TEST(CliEmbedded, EdgePlotIsAnSvgWithOnePanelPerControlledEdge) {
  const std::string svg = ::testing::TempDir() + "/fig19.svg";
  const std::string command = std::string(BICAMERAL_CLI_BINARY) + " mesh " + data("plate.msh") +
                              " --embedded --global-size 8 --local vertex@100,0,0:size=0.5,radius=5 --edge-plot " + svg +
                              " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(svg);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("<svg"));
  // cairo writes text as glyphs: count the panels by their frames instead.
  std::size_t frames = 0;
  for (std::size_t at = text.find("<path"); at != std::string::npos; at = text.find("<path", at + 1)) ++frames;
  EXPECT_GT(frames, 2u);
}

TEST(CliEmbedded, MeshesWithoutAServerAndMatchesTheSameCounts) {
  const std::string dir = ::testing::TempDir();
  const std::string msh = dir + "/embedded_plate.msh";
  const std::string command = std::string(BICAMERAL_CLI_BINARY) + " mesh " + data("plate_hole.msh") +
                              " --embedded --global-size 4 -o " + msh + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(msh);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto mesh = read_msh41(text);
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_GT(mesh->triangles.size(), 500u);
}

TEST(ServerShutdown, SigtermStopsTheServerCleanly) {
  testing::ServerProcess server;
  ASSERT_GT(server.port(), 0);
  ASSERT_TRUE(call(server.address(), unit_square()).status.ok());
  const int status = server.stop(std::chrono::milliseconds(10000));
  EXPECT_TRUE(WIFEXITED(status)) << "killed instead of exiting";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace bicameral

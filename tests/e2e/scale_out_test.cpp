// Scale-out (issue 9): three real server processes on loopback, the CLI
// spreading a part's faces over them as face jobs. The assembled mesh must
// be the single server's, byte for byte, and so must its statistics.
#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "api/convert.h"
#include "bicameral/v1/mesher.grpc.pb.h"
#include "core/io/read_surface.h"
#include "tests/e2e/server_process.h"

namespace bicameral {
namespace {

using ::testing::HasSubstr;

std::string data(const std::string& name) { return std::string(BICAMERAL_TEST_DATA) + "/" + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::uint64_t faces_meshed(const std::string& address) {
  auto stub = v1::Mesher::NewStub(grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  v1::ServerStats stats;
  EXPECT_TRUE(stub->GetStats(&context, v1::StatsRequest{}, &stats).ok());
  return stats.faces_meshed();
}

// The report's summary without what differs by nature (job id, timings).
nlohmann::json summary_of(const std::string& report) {
  nlohmann::json summary = nlohmann::json::parse(slurp(report)).at("summary");
  summary.erase("job_id");
  summary.erase("wall_seconds");
  return summary;
}

class ThreeReplicas : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (auto*& s : servers_) s = new testing::ServerProcess({"--threads", "1"});
  }
  static void TearDownTestSuite() {
    for (auto*& s : servers_) delete s, s = nullptr;
  }
  void SetUp() override {
    for (auto* s : servers_) ASSERT_GT(s->port(), 0) << "a server did not start";
  }
  static std::string addresses() {
    return servers_[0]->address() + "," + servers_[1]->address() + "," + servers_[2]->address();
  }

  // Meshes `args` through server 0 alone, then fanned out over `fan_out`
  // (addresses and flags); the two MSH files and summaries must be equal.
  void expect_identical(const std::string& tag, const std::string& args, const std::string& fan_out) {
    const std::string dir = ::testing::TempDir() + "/scale_out_" + tag;
    const std::string cli = std::string(BICAMERAL_CLI_BINARY) + " mesh " + args;
    const std::string one = cli + " --server " + servers_[0]->address() + " -o " + dir + "_one.msh --report " + dir +
                            "_one.json > /dev/null";
    const std::string many = cli + " --server " + fan_out + " -o " + dir + "_many.msh --report " + dir +
                             "_many.json > /dev/null";
    ASSERT_EQ(std::system(one.c_str()), 0) << one;
    std::uint64_t before[3];
    for (int i = 0; i < 3; ++i) before[i] = faces_meshed(servers_[i]->address());
    ASSERT_EQ(std::system(many.c_str()), 0) << many;
    const std::string a = slurp(dir + "_one.msh"), b = slurp(dir + "_many.msh");
    ASSERT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << "the fanned-out mesh differs from the single server's: " << dir << "_{one,many}.msh";
    EXPECT_EQ(summary_of(dir + "_one.json"), summary_of(dir + "_many.json"));
    std::uint64_t total = 0;
    for (int i = 0; i < 3; ++i) {
      spread_[i] = faces_meshed(servers_[i]->address()) - before[i];
      total += spread_[i];
    }
    EXPECT_EQ(total, summary_of(dir + "_one.json").at("faces").get<std::uint64_t>()) << "each face meshed once";
  }

  static testing::ServerProcess* servers_[3];
  std::uint64_t spread_[3] = {0, 0, 0};  // faces each server meshed in the fan-out
};

testing::ServerProcess* ThreeReplicas::servers_[3] = {nullptr, nullptr, nullptr};

TEST_F(ThreeReplicas, BoxWithChambersAcrossSharedEdgesIsIdenticalAndEveryReplicaWorks) {
  expect_identical("box_tri",
                   data("box.msh") + " --global-size 3 --element tri --local vertex@0,0,0:size=0.5,radius=4"
                                     " --local edge@0,20,0:size=0.5,radius=3",
                   addresses());
  for (int i = 0; i < 3; ++i) EXPECT_GE(spread_[i], 1u) << "server " << i << " got no face";
}

TEST_F(ThreeReplicas, QuadBoxIsIdentical) {
  expect_identical("box_quad", data("box.msh") + " --global-size 4 --element quad --local vertex@0,0,0:size=1,radius=6",
                   addresses());
}

TEST_F(ThreeReplicas, CurvedFaceAndBracketAreIdentical) {
  expect_identical("curved", data("curved_plate.msh") + " --global-size 4 --element tri", addresses());
  expect_identical("bracket", data("l_bracket.msh") + " --global-size 4 --element tri", addresses());
}

TEST_F(ThreeReplicas, SewnAndMergedFacesAreIdentical) {
  // One output face from two cut pieces (a group goes to one replica whole),
  // and a narrow strip meshed with its neighbour and split back by id.
  expect_identical("sphere", data("cad/sphere.msh") + " --global-size 4 --element quad", addresses());
  expect_identical("narrow", data("cad/narrow_faces.msh") + " --global-size 4 --element tri --small-feature-tolerance 0.5",
                   addresses());
}

TEST_F(ThreeReplicas, StatisticsOnlyFanOutHasTheSingleServersSummary) {
  // --statistics-only writes no mesh (-o gets an empty one): only the
  // summaries are compared, and the fan-out must still measure real faces.
  const std::string dir = ::testing::TempDir() + "/scale_out_stats";
  const std::string cli = std::string(BICAMERAL_CLI_BINARY) + " mesh " + data("box.msh") +
                          " --global-size 3 --element tri --statistics-only";
  ASSERT_EQ(std::system((cli + " --server " + servers_[0]->address() + " --report " + dir + "_one.json > /dev/null").c_str()), 0);
  ASSERT_EQ(std::system((cli + " --server " + addresses() + " --report " + dir + "_many.json > /dev/null").c_str()), 0);
  const nlohmann::json one = summary_of(dir + "_one.json");
  EXPECT_GT(std::stoull(one.at("elements").get<std::string>()), 1000u);  // uint64 is a string in proto JSON
  EXPECT_EQ(one, summary_of(dir + "_many.json"));
}

TEST_F(ThreeReplicas, OneRoundRobinTargetOverTheThreeIsIdentical) {
  // One channel whose resolver lists three addresses, as the DNS name of a
  // headless Service does; round_robin spreads the face-job calls.
  std::string target = "ipv4:" + addresses();
  expect_identical("round_robin", data("box.msh") + " --global-size 3 --element tri --fan-out 3", target);
}

TEST_F(ThreeReplicas, AReplicaThatIsDownFailsTheCallNamingIt) {
  testing::ServerProcess gone;
  const std::string dead = gone.address();
  gone.stop();
  const std::string err = ::testing::TempDir() + "/scale_out_down.err";
  const std::string command = std::string(BICAMERAL_CLI_BINARY) + " mesh " + data("box.msh") +
                              " --global-size 3 --element tri --deadline 20 --server " + servers_[0]->address() + "," +
                              dead + " > /dev/null 2> " + err;
  EXPECT_NE(std::system(command.c_str()), 0);
  EXPECT_THAT(slurp(err), HasSubstr(dead));
  EXPECT_THAT(slurp(err), HasSubstr("UNAVAILABLE"));
}

// The API a second client (or a replica) uses: a discretize-only call gives
// the boundary, a face job meshes some faces on it; a boundary moved off
// the surface is refused naming the field.
TEST_F(ThreeReplicas, FaceJobApiMeshesTheNamedFacesOnTheGivenBoundary) {
  auto surface = read_surface_file(data("box.msh"));
  ASSERT_TRUE(surface.ok());
  v1::MeshRequest request;
  surface_to_proto(*surface, request.mutable_surface());
  request.mutable_sizing()->set_global_size(4);
  request.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  auto stub = v1::Mesher::NewStub(grpc::CreateChannel(servers_[1]->address(), grpc::InsecureChannelCredentials()));
  auto run = [&](const v1::MeshRequest& r, std::vector<v1::MeshEvent>* events) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    auto reader = stub->MeshSurface(&context, r);
    v1::MeshEvent event;
    while (reader->Read(&event)) events->push_back(event);
    return reader->Finish();
  };
  v1::MeshRequest discretize = request;
  discretize.mutable_options()->set_discretize_only(true);
  discretize.mutable_options()->set_include_edge_discretization(true);
  std::vector<v1::MeshEvent> first;
  ASSERT_TRUE(run(discretize, &first).ok());
  ASSERT_EQ(first.size(), 2u) << "Accepted then Summary, no face";
  const v1::Accepted& accepted = first[0].accepted();
  EXPECT_EQ(accepted.faces_to_mesh(), 0u);
  ASSERT_EQ(accepted.edges_size(), 12);
  EXPECT_EQ(accepted.edges(0).coordinates_size(), 3 * accepted.edges(0).node_ids_size());
  EXPECT_EQ(first[1].summary().faces(), 0u);

  std::vector<v1::MeshEvent> whole, job;
  ASSERT_TRUE(run(request, &whole).ok());
  v1::MeshRequest share = request;
  face_job_to_proto(accepted, {2, 5}, share.mutable_face_job());
  ASSERT_TRUE(run(share, &job).ok());
  std::map<int, std::string> whole_faces, job_faces;
  for (const auto& e : whole)
    if (e.has_face()) whole_faces[e.face().face_id()] = e.face().coordinates().empty() ? "" : e.face().SerializeAsString();
  for (const auto& e : job) {
    if (e.has_accepted()) {
      EXPECT_EQ(e.accepted().faces_to_mesh(), 2u);
    }
    if (!e.has_face()) continue;
    v1::FaceMesh f = e.face();
    f.clear_mesh_seconds();
    v1::FaceMesh w;
    ASSERT_TRUE(w.ParseFromString(whole_faces[f.face_id()]));
    w.clear_mesh_seconds();
    EXPECT_EQ(f.SerializeAsString(), w.SerializeAsString()) << "face " << f.face_id();
    job_faces[f.face_id()] = "";
  }
  EXPECT_EQ(job_faces.size(), 2u);
  EXPECT_TRUE(job_faces.count(2) && job_faces.count(5));

  v1::MeshRequest moved = share;
  v1::EdgeDiscretization* edge = moved.mutable_face_job()->mutable_edges(3);
  edge->set_coordinates(4, edge->coordinates(4) + 0.01);  // node 1, y
  std::vector<v1::MeshEvent> refused;
  const grpc::Status st = run(moved, &refused);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(st.error_message(), HasSubstr("face_job.edges[3].coordinates[1]"));
}

}  // namespace
}  // namespace bicameral

// Tests of write_msh41: shared nodes written once, faces as entities,
// quads, the zone view, input checks, and a round trip through read_msh41.
#include "core/io/write_msh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "absl/strings/str_format.h"
#include "core/io/read_msh.h"
#include "tests/core/thread_runner.h"

namespace bicameral {
namespace {

using ::testing::HasSubstr;

// Two unit-square halves sharing the diagonal edge (global ids 10 and 30):
// face 5 = (10, 20, 30), face 8 = (10, 30, 40).
std::vector<FaceMesh> two_faces() {
  FaceMesh a;
  a.face_id = 5;
  a.node_ids = {10, 20, 30};
  a.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)};
  a.elements = {0, 1, 2};
  a.zones = {Zone::kResidual};
  FaceMesh b;
  b.face_id = 8;
  b.node_ids = {30, 40, 10};
  b.nodes = {Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0, 0, 0)};
  b.elements = {2, 0, 1};
  b.zones = {Zone::kChamber};
  return {a, b};
}

TEST(WriteMsh41, TwoFacesSharingAnEdgeRoundTripWithSharedNodesOnce) {
  std::ostringstream out;
  ASSERT_TRUE(write_msh41(two_faces(), out).ok());
  const std::string text = out.str();
  EXPECT_THAT(text, HasSubstr("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"));
  EXPECT_THAT(text, HasSubstr("$Entities\n0 0 2 0\n"));
  EXPECT_THAT(text, HasSubstr("$Nodes\n2 4 1 4\n"));  // dense tags 1..4, whatever the ids
  EXPECT_THAT(text, HasSubstr("\"bicameral:zone\""));

  absl::StatusOr<Surface> s = read_msh41(text);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->nodes.size(), 4u);  // unique global ids
  ASSERT_EQ(s->triangles.size(), 2u);
  EXPECT_EQ(s->face_ids, (std::vector<int>{5, 8}));
  // The shared edge joins the same two node indices in both triangles.
  const std::set<int> t0(s->triangles[0].begin(), s->triangles[0].end());
  const std::set<int> t1(s->triangles[1].begin(), s->triangles[1].end());
  std::vector<int> common;
  std::set_intersection(t0.begin(), t0.end(), t1.begin(), t1.end(), std::back_inserter(common));
  EXPECT_EQ(common.size(), 2u);
  double area = 0;
  for (const auto& t : s->triangles) {
    area += 0.5 * (s->nodes[t[1]] - s->nodes[t[0]]).cross(s->nodes[t[2]] - s->nodes[t[0]]).z();
  }
  EXPECT_DOUBLE_EQ(area, 1.0);  // both counter-clockwise: orientation kept
}

// A jittered n x n grid of triangles, or of quads: far more nodes and
// elements than one formatting block.
FaceMesh jittered_grid(int face_id, int n, bool quads) {
  FaceMesh m;
  m.face_id = face_id;
  m.element_type = quads ? ElementType::kQuad : ElementType::kTriangle;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.nodes.emplace_back(i + 0.3 * std::sin(1.7 * i * j), j / 3.0 + 0.2 * std::cos(i + 0.1 * j), 1e-7 * i);
      m.node_ids.push_back(face_id * 1000000 + j * n + i);
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      if (quads) {
        m.elements.insert(m.elements.end(), {a, b, c, d});
        m.zones.push_back((i + j) % 3 == 0 ? Zone::kChamber : Zone::kResidual);
      } else {
        m.elements.insert(m.elements.end(), {a, b, c, a, c, d});
        m.zones.insert(m.zones.end(), {Zone::kResidual, Zone::kChamber});
      }
    }
  return m;
}

TEST(WriteMsh41, TextFormattedInBlocksOnThreadsIsTheSameToTheByte) {
  const std::vector<FaceMesh> faces = {jittered_grid(3, 120, false), jittered_grid(7, 95, true)};
  std::ostringstream alone, threaded;
  ASSERT_TRUE(write_msh41(faces, alone).ok());
  MshWriteOptions options;
  options.parallel = testing::thread_per_item();
  ASSERT_TRUE(write_msh41(faces, threaded, options).ok());
  EXPECT_EQ(alone.str(), threaded.str());
  // The coordinates as printf's %.17g, node 1 first.
  const Vec3& p = faces[0].nodes[5];
  EXPECT_THAT(alone.str(), HasSubstr(absl::StrFormat("\n%.17g %.17g %.17g\n", p.x(), p.y(), p.z())));
  // Every node and element came back.
  auto back = read_msh41(alone.str());
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->nodes.size(), faces[0].nodes.size() + faces[1].nodes.size());
}

TEST(WriteMsh41, CoordinatesKeepFullDoublePrecision) {
  std::vector<FaceMesh> faces = two_faces();
  faces[0].nodes[1] = Vec3(0.1234567890123456789, 1e-300, -7.000000000000001);
  std::ostringstream out;
  ASSERT_TRUE(write_msh41(faces, out).ok());
  absl::StatusOr<Surface> s = read_msh41(out.str());
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->nodes[1], faces[0].nodes[1]);
}

TEST(WriteMsh41, QuadFacesAreType3AndNoZoneViewWithoutChambers) {
  FaceMesh q;
  q.face_id = 2;
  q.element_type = ElementType::kQuad;
  q.node_ids = {0, 1, 2, 3};
  q.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  q.elements = {0, 1, 2, 3};
  std::ostringstream out;
  ASSERT_TRUE(write_msh41({q}, out).ok());
  EXPECT_THAT(out.str(), HasSubstr("$Elements\n1 1 1 1\n2 2 3 1\n1 1 2 3 4\n$EndElements\n"));
  EXPECT_THAT(out.str(), ::testing::Not(HasSubstr("$ElementData")));
  absl::StatusOr<Surface> s = read_msh41(out.str());
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->triangles.size(), 2u);
}

TEST(WriteMsh41, InconsistentFaceMeshesAreRejectedWithTheField) {
  const auto expect_invalid = [](std::vector<FaceMesh> faces, const std::string& fragment) {
    std::ostringstream out;
    const absl::Status s = write_msh41(faces, out);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
    EXPECT_THAT(std::string(s.message()), HasSubstr(fragment));
  };
  std::vector<FaceMesh> f = two_faces();
  f[1].face_id = 5;
  expect_invalid(f, "faces[1].face_id = 5 is used by an earlier face");
  f = two_faces();
  f[0].face_id = 0;
  expect_invalid(f, "faces[0].face_id = 0 is below 1");
  f = two_faces();
  f[1].elements[1] = 3;
  expect_invalid(f, "faces[1].elements[1] = 3 is out of range [0, 3)");
  f = two_faces();
  f[0].node_ids.pop_back();
  expect_invalid(f, "faces[0].node_ids has 2 entries");
  f = two_faces();
  f[0].zones.push_back(Zone::kChamber);
  expect_invalid(f, "faces[0].zones has 2 entries");
  f = two_faces();
  f[1].node_ids[0] = -4;
  expect_invalid(f, "faces[1].node_ids[0] = -4 is negative");
}

TEST(WriteMsh41, FileOverloadWritesAndReportsThePathOnFailure) {
  const std::string path = ::testing::TempDir() + "/two_faces.msh";
  ASSERT_TRUE(write_msh41(two_faces(), path).ok());
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(read_msh41(text).ok());

  const absl::Status bad = write_msh41(two_faces(), std::string("/nonexistent/dir/out.msh"));
  EXPECT_FALSE(bad.ok());
  EXPECT_THAT(std::string(bad.message()), HasSubstr("/nonexistent/dir/out.msh"));
}

}  // namespace
}  // namespace bicameral

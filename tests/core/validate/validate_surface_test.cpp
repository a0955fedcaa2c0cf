// Tests of validate_surface: each rule gives its exact status code and a
// message with the field path and value.
#include "core/validate/validate_surface.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace bicameral {
namespace {

using ::testing::HasSubstr;

// A 2 x 1 strip of four triangles over six nodes, two faces:
//   3---4---5
//   | / | / |     face 1: triangles 0, 1 (left square)
//   0---1---2     face 2: triangles 2, 3 (right square)
Surface strip() {
  Surface s;
  s.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(2, 1, 0)};
  s.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  s.face_ids = {1, 1, 2, 2};
  s.corner_hints = {0, 2, 3, 5};
  return s;
}

void expect_error(const Surface& s, absl::StatusCode code, const std::string& fragment,
                  const SurfaceLimits& limits = SurfaceLimits{}) {
  const absl::Status status = validate_surface(s, limits);
  EXPECT_EQ(status.code(), code) << status;
  EXPECT_THAT(std::string(status.message()), HasSubstr(fragment));
}

TEST(ValidateSurface, AcceptsAValidSurfaceWithAndWithoutFaceIds) {
  EXPECT_TRUE(validate_surface(strip(), SurfaceLimits{}).ok());
  Surface s = strip();
  s.face_ids.clear();
  EXPECT_TRUE(validate_surface(s, SurfaceLimits{}).ok());
}

TEST(ValidateSurface, LimitsAreResourceExhausted) {
  SurfaceLimits few_triangles;
  few_triangles.max_triangles = 3;
  expect_error(strip(), absl::StatusCode::kResourceExhausted, "surface.triangles has 4 entries, over the limit max_triangles = 3",
               few_triangles);
  SurfaceLimits few_nodes;
  few_nodes.max_nodes = 5;
  expect_error(strip(), absl::StatusCode::kResourceExhausted, "surface.nodes has 6 entries, over the limit max_nodes = 5",
               few_nodes);
}

TEST(ValidateSurface, EmptyAndFaceIdSizeMismatch) {
  Surface s = strip();
  s.triangles.clear();
  s.face_ids.clear();
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.triangles is empty");
  s = strip();
  s.face_ids.pop_back();
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.face_ids has 3 entries but surface.triangles has 4");
}

TEST(ValidateSurface, NonFiniteCoordinates) {
  Surface s = strip();
  s.nodes[4].y() = std::numeric_limits<double>::quiet_NaN();
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.nodes[4].y is NaN");
  s = strip();
  s.nodes[2].z() = -std::numeric_limits<double>::infinity();
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.nodes[2].z is -inf");
  s = strip();
  s.nodes[0].x() = std::numeric_limits<double>::infinity();
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.nodes[0].x is inf");
}

TEST(ValidateSurface, IndicesOutOfRangeOrRepeated) {
  Surface s = strip();
  s.triangles[3][1] = 57;
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.triangles[3][1] = 57 is out of range [0, 6)");
  s = strip();
  s.triangles[2][0] = -1;
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.triangles[2][0] = -1 is out of range [0, 6)");
  s = strip();
  s.triangles[1] = {0, 4, 4};
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.triangles[1] = (0, 4, 4) repeats node 4");
  s = strip();
  s.corner_hints[2] = 99;
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.corner_hints[2] = 99 is out of range [0, 6)");
}

TEST(ValidateSurface, FaceIdBelowOne) {
  Surface s = strip();
  s.face_ids[2] = 0;
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.face_ids[2] = 0 is below 1");
}

TEST(ValidateSurface, DegenerateTriangles) {
  Surface s = strip();
  s.nodes.push_back(Vec3(3, 0, 0));  // collinear with nodes 1, 2
  s.triangles.push_back({1, 2, 6});
  s.face_ids.push_back(3);
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.triangles[4] is degenerate: its nodes are collinear");
  s = strip();
  s.nodes.push_back(Vec3(3, 1e-13, 0));  // a sliver: area 1e-13, longest edge 2
  s.nodes.push_back(Vec3(4, 0, 0));
  s.triangles.push_back({2, 7, 6});
  s.face_ids.push_back(3);
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.triangles[4] is degenerate: area");
}

TEST(ValidateSurface, DuplicateTriangles) {
  Surface s = strip();
  s.triangles.push_back({4, 1, 0});  // same node set as triangle 0, other face
  s.face_ids.push_back(3);
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.triangles[4] has the same nodes as surface.triangles[0]");
}

TEST(ValidateSurface, NonManifoldEdgeWithinAFaceButNotAcrossFaces) {
  // A fin on edge (1, 4): a third triangle 1-4-6 standing out of the plane.
  Surface s = strip();
  s.nodes.push_back(Vec3(1, 0.5, 1));
  s.triangles.push_back({1, 4, 6});
  s.face_ids.push_back(3);  // its own face: a shell T-junction, allowed
  EXPECT_TRUE(validate_surface(s, SurfaceLimits{}).ok()) << validate_surface(s, SurfaceLimits{});
  s.face_ids.back() = 1;  // third triangle of face 1 on one edge (with face 2's one)
  s.face_ids[3] = 1;
  expect_error(s, absl::StatusCode::kInvalidArgument, "share edge (1, 4) in face 1: non-manifold within a face");
}

TEST(ValidateSurface, InconsistentOrientationInsideAFace) {
  Surface s = strip();
  s.triangles[1] = {0, 3, 4};  // flipped: now 4->0 like triangle 0's 4->0
  expect_error(s, absl::StatusCode::kInvalidArgument,
               "surface.triangles[0] and surface.triangles[1] both use edge 4->0 in face 1: inconsistent orientation");
  // Across two faces the same flip is not an error of a face.
  s.face_ids[1] = 3;
  EXPECT_TRUE(validate_surface(s, SurfaceLimits{}).ok());
  // Without face ids the surface is one face.
  s.face_ids.clear();
  expect_error(s, absl::StatusCode::kInvalidArgument, "in the surface: inconsistent orientation");
}

// The fuzzer's find (a plate with one corner index changed): a triangle folded
// flat back over its neighbour, consistently oriented but covering the same
// ground, left the output's reference normal a tie (INTERNAL "inverted").
TEST(ValidateSurface, TrianglesFoldedBackOntoEachOtherInsideAFace) {
  Surface s = strip();
  s.nodes[3] = Vec3(0.5, 0.2, 0);  // triangle 0-4-3 now lies on 0-1-4's ground, facing down
  expect_error(s, absl::StatusCode::kInvalidArgument,
               "surface.triangles[0] and surface.triangles[1] fold back onto each other across edge (0, 4) in face "
               "1 (their normals are 180 degrees apart)");
  // A knife edge of 2 degrees is a surface: node 3 lifted off the plane by
  // tan(2 degrees) of its distance from edge 0-4 folds 178 degrees.
  const double pi = 3.14159265358979323846;
  s.nodes[3].z() = 0.3 / std::sqrt(2.0) * std::tan(2.0 * pi / 180.0);
  const Vec3 n0 = (s.nodes[1] - s.nodes[0]).cross(s.nodes[4] - s.nodes[0]).normalized();
  const Vec3 n1 = (s.nodes[4] - s.nodes[0]).cross(s.nodes[3] - s.nodes[0]).normalized();
  ASSERT_NEAR(std::acos(n0.dot(n1)) * 180.0 / pi, 178.0, 1e-9);
  EXPECT_TRUE(validate_surface(s, SurfaceLimits{}).ok()) << validate_surface(s, SurfaceLimits{});
}

// The fuzzer's second find: a plate's triangle re-pointed to span the plate
// turned over, sharing no edge with the rest (so no fold across an edge):
// in a face that lies in one plane, every triangle faces one way.
TEST(ValidateSurface, ATriangleFacingAgainstItsPlanarFaceIsRefused) {
  Surface s = strip();
  s.nodes.insert(s.nodes.end(), {Vec3(0.2, 0.5, 0), Vec3(0.4, 0.9, 0), Vec3(0.6, 0.5, 0)});
  s.triangles.push_back({6, 7, 8});  // clockwise seen from +z, over triangles 0 and 1
  s.face_ids.push_back(1);
  expect_error(s, absl::StatusCode::kInvalidArgument,
               "surface.triangles[4] faces against the rest of face 1, which lies in one plane");
  // Counter-clockwise it overlaps but faces the same way: not this rule's.
  s.triangles.back() = {6, 8, 7};
  EXPECT_TRUE(validate_surface(s, SurfaceLimits{}).ok()) << validate_surface(s, SurfaceLimits{});
  // Lifted out of the plane (a curved face), the face is not planar: accepted.
  s.triangles.back() = {6, 7, 8};
  s.nodes[7].z() = 0.5;
  EXPECT_TRUE(validate_surface(s, SurfaceLimits{}).ok()) << validate_surface(s, SurfaceLimits{});
}

TEST(ValidateSurface, CoincidentUsedNodes) {
  Surface s = strip();
  s.nodes.push_back(Vec3(1, 1, 0));  // same place as node 4
  s.triangles[3] = {1, 5, 6};
  expect_error(s, absl::StatusCode::kInvalidArgument, "surface.nodes[4] and surface.nodes[6] are coincident");
  // An unused copy is fine.
  s = strip();
  s.nodes.push_back(Vec3(1, 1, 0));
  EXPECT_TRUE(validate_surface(s, SurfaceLimits{}).ok());
}

TEST(ValidateSurface, LargeGridIsFastAndValid) {
  // 400 x 400 squares: 320k triangles; a quadratic check would take minutes.
  Surface s;
  const int n = 400;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) s.nodes.push_back(Vec3(i, j, 0.01 * std::sin(i + j)));
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
      s.face_ids.push_back(1 + (i >= n / 2));
      s.face_ids.push_back(1 + (i >= n / 2));
    }
  }
  EXPECT_TRUE(validate_surface(s, SurfaceLimits{}).ok());
}

}  // namespace
}  // namespace bicameral

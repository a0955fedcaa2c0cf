// A face mesh is an answer only if it is usable: no element under
// kMinElementAngleDeg (a boundary corner under it is refused before
// meshing), none inverted, and no more elements than the size field allows.
#include "core/pipeline/face_checks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/read_surface.h"
#include "core/pipeline/mesh_surface.h"

namespace bicameral {
namespace {

Surface sample(const std::string& name) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/" + name);
  EXPECT_TRUE(surface.ok()) << surface.status();
  return *surface;
}

SizingRequest triangles(double size) {
  SizingRequest s;
  s.global_size = size;
  return s;
}

LocalControl control_at(const Vec3& location, double size, double radius) {
  LocalControl c;
  c.location = location;
  c.local_size = size;
  c.radius = radius;
  return c;
}

// Issue 25: plate_hole's node (120, 72, 0) at x = 7,864,320 (one flipped bit)
// leaves a needle whose tip is a corner of 0.00006°. It meshed, 75 s and
// 1.1 GB later, into 1.97 million elements of 0.00° and was returned.
TEST(FaceChecks, TheIssuesFlippedNodeIsRefusedBeforeMeshingNamingTheCorner) {
  Surface s = sample("plate_hole.msh");
  for (Vec3& p : s.nodes)
    if (p == Vec3(120, 72, 0)) p.x() = 7864320;
  auto prepared = prepare_surface(s, triangles(8), {}, PipelineLimits{});
  ASSERT_EQ(prepared.status().code(), absl::StatusCode::kFailedPrecondition) << prepared.status();
  EXPECT_NE(prepared.status().message().find("face 1: its boundary has a corner of 5.83e-05 degrees"),
            std::string::npos)
      << prepared.status();
  EXPECT_NE(prepared.status().message().find("(7.86432e+06, 72, 0)"), std::string::npos) << prepared.status();
}

// A strip 0.02 wide meshed at size 4: every triangle across it is under 1°.
TEST(FaceChecks, AStripFarNarrowerThanTheSizeIsRefusedAfterMeshingNamingThePlace) {
  Surface s;
  s.nodes = {{0, 0, 0}, {100, 0, 0}, {100, 0.02, 0}, {0, 0.02, 0}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  // Proximity sizing would fit the elements to the 0.02 width; a floor at
  // s_g keeps them 200 times too long for it (0.6 degree triangles).
  SizingRequest sizing = triangles(4);
  sizing.min_size = 4;
  auto prepared = prepare_surface(s, sizing, {}, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  const auto face = mesh_face(**prepared, 0);
  ASSERT_EQ(face.status().code(), absl::StatusCode::kFailedPrecondition) << face.status();
  EXPECT_NE(face.status().message().find("face 1: the mesh has "), std::string::npos) << face.status();
  EXPECT_NE(face.status().message().find(" elements under 1 degrees, the thinnest "), std::string::npos)
      << face.status();
}

// The sample parts mesh well inside the bound (it is no tight fit), and a
// mesh with more elements than the bound, or an inverted one, is an error.
TEST(FaceChecks, SampleFacesStayWellInsideTheirElementBound) {
  for (const auto& [name, size] : std::vector<std::pair<std::string, double>>{
           {"plate.msh", 4}, {"plate_hole.msh", 3}, {"l_bracket.msh", 2.5}, {"box.msh", 2}, {"curved_plate.msh", 4}}) {
    auto prepared = prepare_surface(sample(name), triangles(size), {}, PipelineLimits{});
    ASSERT_TRUE(prepared.ok()) << prepared.status();
    for (int f = 0; f < static_cast<int>((*prepared)->topology.faces.size()); ++f) {
      auto face = mesh_face(**prepared, f);
      ASSERT_TRUE(face.ok()) << name << ": " << face.status();
      EXPECT_LT(2 * face->mesh.element_count(), face_element_bound(**prepared, f)) << name << " face " << f;
    }
  }
}

TEST(FaceChecks, TooManyElementsOrAnInvertedOneIsInternal) {
  auto prepared = prepare_surface(sample("plate.msh"), triangles(8), {}, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  auto face = mesh_face(**prepared, 0);
  ASSERT_TRUE(face.ok()) << face.status();
  FaceResult many = *face;
  const std::vector<int> once = many.mesh.elements;
  while (many.mesh.element_count() <= face_element_bound(**prepared, 0))
    many.mesh.elements.insert(many.mesh.elements.end(), once.begin(), once.end());
  const absl::Status st = check_face_result(**prepared, {0}, many);
  EXPECT_EQ(st.code(), absl::StatusCode::kInternal);
  EXPECT_NE(st.message().find("the most a mesh that follows its size field can have"), std::string::npos) << st;
  FaceResult inverted = *face;
  inverted.quality.inverted = 1;
  EXPECT_EQ(check_face_result(**prepared, {0}, inverted).code(), absl::StatusCode::kInternal);
}

// random_cad_requests seed 7 #165: a control coarser than s_g (11.25 at s_g
// 7.5, R 22.5) took its coarsened zone off the face's bound, 192, while the
// holes and the gradation keep the mesh at 274: INTERNAL "more than the most
// a mesh that follows its size field can have". A bound counts no coarsening.
TEST(FaceChecks, ACoarseningControlTakesNothingOffTheBound) {
  SizingRequest sizing = triangles(7.5);
  sizing.local_controls.push_back(control_at({87.1432, 14.6644, 0}, 11.25, 22.5));
  auto prepared = prepare_surface(sample("cad/bracket_small_holes.msh"), sizing, {}, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  auto face = mesh_face(**prepared, 0);
  ASSERT_TRUE(face.ok()) << face.status();
  EXPECT_GT(face->mesh.element_count(), 192u);
  EXPECT_LT(face->mesh.element_count(), face_element_bound(**prepared, 0));
}


// random_cad_requests seed 8 #74: the corpus tube (r 8, length 40) at s_g 8
// flattens into an annulus whose area scale spans 2000 times; the residual
// field graded in chart units there, so the mesh (360 triangles, far-field
// conformity 0.06) was five times finer than the size field asks, over the
// bound of 320: INTERNAL. The field now grades on the surface (the chart's
// stretch at every background vertex): about the 73 triangles an ideal
// tiling takes, edges on size; the bound still scales by the chart's length
// distortion, sqrt(max area distortion).
TEST(FaceChecks, ALongTubesAnnulusChartIsMeshedAtTheSurfaceSize) {
  SizingRequest sizing = triangles(8);
  sizing.curvature_segments = 0;
  auto prepared = prepare_surface(sample("cad/tube.msh"), sizing, {}, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  auto face = mesh_face(**prepared, 0);
  ASSERT_TRUE(face.ok()) << face.status();
  EXPECT_TRUE(face->curved);
  EXPECT_GT(face->fidelity.max_area_distortion, 100);
  const double ideal = 2 * M_PI * 8 * 40 / (std::sqrt(3.0) / 4 * 8 * 8);  // 72.6
  EXPECT_GT(face->mesh.element_count(), 0.8 * ideal);
  EXPECT_LT(face->mesh.element_count(), 1.5 * ideal);
  EXPECT_LT(face->mesh.element_count(), face_element_bound(**prepared, 0));
  int edges = 0, on_size = 0;
  const FaceMesh& m = face->mesh;
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int k = 0; k < 3; ++k) {
      const double len = (m.nodes[m.elements[3 * e + k]] - m.nodes[m.elements[3 * e + (k + 1) % 3]]).norm();
      ++edges, on_size += len > 0.71 * 8 && len < 1.41 * 8;
    }
  EXPECT_GE(on_size, 0.9 * edges);
}

// random_cad_requests seed 11 #0: the tube in quads at s_g 8 with a
// coarsening control (size 12, R 12) at the vertex of its top rim. The rim
// got 6 nodes, one gap 90 degrees wide; a quad face meshes every other node
// first, and that coarse triangle left the chart's centre, where the other
// rim lies, outside it: INVALID_ARGUMENT "loop 1 segment 0 lies outside
// loop 0". Quad loops get 8 nodes at least (a coarse quadrilateral).
TEST(FaceChecks, AQuadTubeWithACoarseningControlAtItsRimKeepsItsHole) {
  SizingRequest sizing = triangles(8);
  sizing.curvature_segments = 0;
  sizing.element_type = ElementType::kQuad;
  sizing.local_controls.push_back(control_at({8, 0, 40}, 12, 12));
  auto prepared = prepare_surface(sample("cad/tube.msh"), sizing, {}, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  for (const EdgeDiscretization& d : (*prepared)->boundary.edges) EXPECT_GE(d.node_ids.size(), 9u);  // closed: 8 segments
  auto face = mesh_face(**prepared, 0);
  ASSERT_TRUE(face.ok()) << face.status();
  EXPECT_EQ(face->quality.inverted, 0u);
  EXPECT_EQ(face->quality.triangles, 0u);
  EXPECT_GE(face->quality.quad.scaled_jacobian.min, 0.3);
}

}  // namespace
}  // namespace bicameral

// The whole core pipeline on the sample parts: every face valid, the area
// preserved, angles good, and shared edges conforming node for node.
#include "core/pipeline/mesh_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/io/read_surface.h"
#include "core/quality/quad_metrics.h"
#include "tests/core/chamber/chamber_test_support.h"

namespace bicameral {
namespace {

struct Meshed {
  std::shared_ptr<const PreparedSurface> prepared;
  std::vector<FaceResult> faces;
};

// A sample part meshed on two threads as `sizing` asks.
Meshed mesh_request(const std::string& name, const SizingRequest& sizing, const MeshOptions& options = {}) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/" + name);
  EXPECT_TRUE(surface.ok()) << surface.status();
  auto prepared = prepare_surface(*surface, sizing, options, PipelineLimits{});
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  Meshed out{*prepared, {}};
  absl::Status st = mesh_all_faces(**prepared, 2, nullptr, [&](FaceResult&& f) { out.faces.push_back(std::move(f)); });
  EXPECT_TRUE(st.ok()) << st;
  return out;
}

Meshed mesh_sample(const std::string& name, double size, const MeshOptions& options = {},
                   ElementType element = ElementType::kTriangle, const std::vector<LocalControl>& controls = {}) {
  SizingRequest sizing;
  sizing.global_size = size;
  sizing.element_type = element;
  sizing.local_controls = controls;
  return mesh_request(name, sizing, options);
}

// Area enclosed by a face's discretized boundary loops (planar faces): the
// mesh must tile exactly this polygon with holes.
double boundary_polygon_area(const PreparedSurface& p, int face_id) {
  for (const auto& face : p.topology.faces) {
    if (face.id != face_id) continue;
    Vec3 normal = Vec3::Zero();
    for (int t : face.triangles) {
      const auto& tri = p.surface.triangles[t];
      normal += (p.surface.nodes[tri[1]] - p.surface.nodes[tri[0]]).cross(p.surface.nodes[tri[2]] - p.surface.nodes[tri[0]]);
    }
    normal.normalize();
    Vec3 twice_area = Vec3::Zero();
    for (const auto& loop : face.loops)
      for (const auto& use : loop.uses) {
        const auto& pts = p.boundary.edges[use.edge].curve_points;  // the mesh's boundary nodes
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
          const Vec3& a = use.forward ? pts[i] : pts[pts.size() - 1 - i];
          const Vec3& b = use.forward ? pts[i + 1] : pts[pts.size() - 2 - i];
          twice_area += a.cross(b);
        }
      }
    return 0.5 * twice_area.dot(normal);
  }
  return 0;
}

void expect_valid(const Meshed& m) {
  ASSERT_EQ(m.faces.size(), m.prepared->topology.faces.size());
  for (const auto& f : m.faces) {
    SCOPED_TRACE("face " + std::to_string(f.mesh.face_id));
    EXPECT_GT(f.mesh.element_count(), 0u);
    EXPECT_EQ(f.quality.inverted, 0u);
    EXPECT_EQ(f.quality.degenerate, 0u);
    EXPECT_GE(f.quality.triangle.min_angle_deg.min, 30.0);
    EXPECT_GE(f.quality.triangle.min_angle_deg.mean, 50.0);
    EXPECT_LE(f.quality.triangle.max_angle_deg.max, 120.0);
    double area = 0;
    for (std::size_t e = 0; e < f.mesh.element_count(); ++e) {
      const Vec3& a = f.mesh.nodes[f.mesh.elements[3 * e]];
      const Vec3& b = f.mesh.nodes[f.mesh.elements[3 * e + 1]];
      const Vec3& c = f.mesh.nodes[f.mesh.elements[3 * e + 2]];
      area += 0.5 * (b - a).cross(c - a).norm();
    }
    const double expected = boundary_polygon_area(*m.prepared, f.mesh.face_id);
    EXPECT_NEAR(area, expected, 1e-9 * expected);
  }
}

// Edges used by one element of a face, by global node ids.
std::map<std::pair<std::int64_t, std::int64_t>, int> open_edges(const FaceMesh& mesh) {
  std::map<std::pair<std::int64_t, std::int64_t>, int> count;
  const int n = mesh.nodes_per_element();
  for (std::size_t e = 0; e < mesh.element_count(); ++e)
    for (int k = 0; k < n; ++k) {
      std::int64_t a = mesh.node_ids[mesh.elements[n * e + k]], b = mesh.node_ids[mesh.elements[n * e + (k + 1) % n]];
      if (a > b) std::swap(a, b);
      ++count[{a, b}];
    }
  for (auto it = count.begin(); it != count.end();) it = it->second == 1 ? std::next(it) : count.erase(it);
  return count;
}

TEST(MeshSurface, PlateIsValid) { expect_valid(mesh_sample("plate.msh", 4.0)); }
TEST(MeshSurface, PlateHoleIsValid) { expect_valid(mesh_sample("plate_hole.msh", 3.0)); }
TEST(MeshSurface, LBracketIsValid) { expect_valid(mesh_sample("l_bracket.msh", 2.5)); }
TEST(MeshSurface, BoxIsValid) { expect_valid(mesh_sample("box.msh", 2.0)); }
TEST(MeshSurface, BoxFromStlFindsSixFacesByFeatureAngle) {
  Meshed m = mesh_sample("box.stl", 4.0);
  EXPECT_EQ(m.prepared->topology.faces.size(), 6u);
  expect_valid(m);
}

TEST(MeshSurface, ClosedBoxConformsAcrossEverySharedEdge) {
  Meshed m = mesh_sample("box.msh", 3.0);
  // On a closed surface each open edge of a face is an open edge of exactly
  // one other face, with the same two global node ids.
  std::map<std::pair<std::int64_t, std::int64_t>, int> faces_per_edge;
  for (const auto& f : m.faces)
    for (const auto& [edge, unused] : open_edges(f.mesh)) ++faces_per_edge[edge];
  ASSERT_FALSE(faces_per_edge.empty());
  for (const auto& [edge, n] : faces_per_edge) EXPECT_EQ(n, 2) << edge.first << "-" << edge.second;
}

TEST(MeshSurface, LBracketSharedEdgeNodesCoincide) {
  Meshed m = mesh_sample("l_bracket.msh", 2.5);
  ASSERT_EQ(m.faces.size(), 2u);
  std::map<std::int64_t, Vec3> position;
  int shared = 0;
  for (const auto& f : m.faces)
    for (std::size_t i = 0; i < f.mesh.node_ids.size(); ++i) {
      auto [it, inserted] = position.emplace(f.mesh.node_ids[i], f.mesh.nodes[i]);
      if (!inserted) {
        ++shared;
        EXPECT_EQ(it->second, f.mesh.nodes[i]);  // bit-identical: one discretization
      }
    }
  // The 80-long shared edge at size 2.5 carries 33 nodes.
  EXPECT_EQ(shared, 33);
}

TEST(MeshSurface, BoundarySpacingFollowsGlobalSize) {
  Meshed m = mesh_sample("plate.msh", 4.0);
  for (const auto& e : m.prepared->boundary.edges) {
    ASSERT_EQ(e.arc.size(), 26u);  // 100 / 4 = 25 segments
    for (std::size_t i = 1; i < e.arc.size(); ++i) EXPECT_NEAR(e.arc[i] - e.arc[i - 1], 4.0, 1e-9);
  }
}

// Issue 5's all-quad targets on every face: quads only, none inverted,
// scaled Jacobian >= 0.75, angles in [50°, 130°], the boundary polygon tiled.
void expect_valid_quads(const Meshed& m, bool planar = true) {
  ASSERT_EQ(m.faces.size(), m.prepared->topology.faces.size());
  for (const auto& f : m.faces) {
    SCOPED_TRACE("face " + std::to_string(f.mesh.face_id));
    ASSERT_EQ(f.mesh.element_type, ElementType::kQuad);
    EXPECT_GT(f.mesh.element_count(), 0u);
    EXPECT_EQ(f.quality.triangles, 0u);
    EXPECT_EQ(f.quality.inverted, 0u);
    EXPECT_EQ(f.quality.degenerate, 0u);
    EXPECT_GE(f.quality.quad.scaled_jacobian.min, 0.75);
    EXPECT_GE(f.quality.quad.min_angle_deg.min, 50.0);
    EXPECT_LE(f.quality.quad.max_angle_deg.max, 130.0);
    if (!planar) continue;
    double area = 0;
    for (std::size_t e = 0; e < f.mesh.element_count(); ++e) {
      const Vec3& a = f.mesh.nodes[f.mesh.elements[4 * e]];
      const Vec3& b = f.mesh.nodes[f.mesh.elements[4 * e + 1]];
      const Vec3& c = f.mesh.nodes[f.mesh.elements[4 * e + 2]];
      const Vec3& d = f.mesh.nodes[f.mesh.elements[4 * e + 3]];
      area += 0.5 * ((b - a).cross(c - a).norm() + (c - a).cross(d - a).norm());
    }
    const double expected = boundary_polygon_area(*m.prepared, f.mesh.face_id);
    EXPECT_NEAR(area, expected, 1e-9 * expected);
  }
}

TEST(MeshSurface, QuadPlateMeetsTheQuadTargets) {
  expect_valid_quads(mesh_sample("plate.msh", 4.0, {}, ElementType::kQuad));
}
TEST(MeshSurface, QuadPlateHoleMeetsTheQuadTargets) {
  expect_valid_quads(mesh_sample("plate_hole.msh", 3.0, {}, ElementType::kQuad));
}
TEST(MeshSurface, QuadLBracketMeetsTheQuadTargets) {
  expect_valid_quads(mesh_sample("l_bracket.msh", 2.5, {}, ElementType::kQuad));
}

// random_cad_requests seed 10 #64 (bracket in quads at s_g 7.5, a vertex
// control at (0, 60)): a quad by the slot's arc had an interior node 0.009
// from a boundary node; moved 0.019 onto the arc, the boundary node folded
// the quad (scaled Jacobian -0.994). Nodes next to a moved boundary node now
// follow it (map_back).
TEST(MeshSurface, AQuadBesideABoundaryNodeMovedOntoItsArcDoesNotFold) {
  const Meshed m = mesh_sample("cad/bracket_small_holes.msh", 7.5, {}, ElementType::kQuad,
                               {testing::control(SourceKind::kFaceVertex, {0, 60, 0}, 0.75, 3.75)});
  ASSERT_EQ(m.faces.size(), 1u);
  const FaceResult& f = m.faces[0];
  EXPECT_EQ(f.quality.inverted, 0u);
  EXPECT_EQ(f.quality.triangles, 0u);
  EXPECT_GE(f.quality.quad.scaled_jacobian.min, 0.5);
  EXPECT_GE(f.quality.quad.min_angle_deg.min, 40.0);
  double area = 0;
  for (std::size_t e = 0; e < f.mesh.element_count(); ++e) {
    const Vec3 &a = f.mesh.nodes[f.mesh.elements[4 * e]], &b = f.mesh.nodes[f.mesh.elements[4 * e + 1]];
    const Vec3 &c = f.mesh.nodes[f.mesh.elements[4 * e + 2]], &d = f.mesh.nodes[f.mesh.elements[4 * e + 3]];
    area += 0.5 * ((b - a).cross(c - a).dot(Vec3::UnitZ()) + (c - a).cross(d - a).dot(Vec3::UnitZ()));
  }
  const double expected = boundary_polygon_area(*m.prepared, f.mesh.face_id);
  EXPECT_NEAR(std::abs(area), expected, 1e-9 * expected);  // signed: nothing folded over
}

// random_cad_requests seed 10 #37 (filleted block in quads at s_g 3, a
// vertex control at (58, 38, 20)): a quad on a fillet had an edge 0.0005
// long between two chart nodes; a per-element follow rule moved them 0.0115
// and 0.0044 and folded it (scaled Jacobian -1.000). The follow weights are
// continuous in the node's position now.
TEST(MeshSurface, TwoChartNodesCloseTogetherFollowTheBoundaryAlike) {
  const Meshed m = mesh_sample("cad/filleted_block_boss.msh", 3.0, {}, ElementType::kQuad,
                               {testing::control(SourceKind::kFaceVertex, {58, 38, 20}, 1.5, 6)});
  ASSERT_EQ(m.faces.size(), m.prepared->topology.faces.size());
  for (const FaceResult& f : m.faces) {
    SCOPED_TRACE("face " + std::to_string(f.mesh.face_id));
    EXPECT_EQ(f.quality.inverted, 0u);
    EXPECT_EQ(f.quality.triangles, 0u);
    EXPECT_GE(f.quality.quad.scaled_jacobian.min, 0.3);
  }
}

// The right-angled front (core/quad/cross_field.h): triangle pairs are
// squares, so the quads are mostly squares of the target size. Gmsh 4.8's
// Blossom gives a mean SJ of 0.945-0.969 on the plate cases, ours was
// 0.89-0.94 with an equilateral front.
TEST(MeshSurface, QuadSamplesAreMostlySquaresOnSize) {
  const std::vector<LocalControl> fig19 = {testing::control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5)};
  const std::vector<LocalControl> colliding = {testing::control(SourceKind::kFacePoint, {40, 50, 0}, 0.5, 5),
                                               testing::control(SourceKind::kFacePoint, {52, 50, 0}, 0.5, 5)};
  struct Case {
    const char* file;
    double size;
    std::vector<LocalControl> controls;
    double far_field;  // least far-field conformity
  };
  for (const Case& c : {Case{"plate.msh", 4.0, {}, 0.93}, Case{"plate_hole.msh", 3.0, {}, 0.92},
                        Case{"l_bracket.msh", 2.5, {}, 0.97}, Case{"curved_plate.msh", 4.0, {}, 0.94},
                        Case{"plate.msh", 8.0, fig19, 0.8}, Case{"plate.msh", 8.0, colliding, 0.75}}) {
    SCOPED_TRACE(std::string(c.file) + (c.controls.empty() ? "" : " with chambers"));
    const Meshed m = mesh_sample(c.file, c.size, {}, ElementType::kQuad, c.controls);
    for (const auto& f : m.faces) {
      EXPECT_GE(f.quality.quad.scaled_jacobian.mean, 0.94) << "face " << f.mesh.face_id;
      EXPECT_GE(f.quality.far_field.share(), c.far_field) << "face " << f.mesh.face_id;
    }
  }
}

// Found by random quad requests, both on the quad targets now:
// * an edge chamber of R = 2 s_l is one lattice cell cut by its zone; a lone
//   half of a cell became 3 kites of SJ 0.60 (cells are now kept whole);
// * a chamber 15 from the plate's corner (100, 0): the right-angled front's
//   shape clean-up put a circumcentre in the corner's square, and the
//   corner got two quads of 45° (SJ 0.707).
TEST(MeshSurface, RandomQuadRequestsThatFailedMeetTheQuadTargets) {
  expect_valid_quads(mesh_sample("plate.msh", 2.0, {}, ElementType::kQuad,
                                 {testing::control(SourceKind::kEdgePoint, {49.39, 0, 0}, 1.0, 2)}));
  expect_valid_quads(mesh_sample("plate.msh", 5.0, {}, ElementType::kQuad,
                                 {testing::control(SourceKind::kEdgePoint, {84.92, 0, 0}, 0.25, 2)}));
  expect_valid_quads(mesh_sample("plate.msh", 6.0, {}, ElementType::kQuad,
                                 {testing::control(SourceKind::kFacePoint, {79.73, 81.97, 0}, 0.5, 6),
                                  testing::control(SourceKind::kFacePoint, {78.60, 74.89, 0}, 0.25, 2),
                                  testing::control(SourceKind::kFacePoint, {27.04, 63.96, 0}, 0.5, 4)}));
}

TEST(MeshSurface, QuadBoxConformsAcrossEverySharedEdge) {
  Meshed m = mesh_sample("box.msh", 3.0, {}, ElementType::kQuad);
  expect_valid_quads(m);
  std::map<std::pair<std::int64_t, std::int64_t>, int> faces_per_edge;
  for (const auto& f : m.faces)
    for (const auto& [edge, unused] : open_edges(f.mesh)) ++faces_per_edge[edge];
  ASSERT_FALSE(faces_per_edge.empty());
  for (const auto& [edge, n] : faces_per_edge) EXPECT_EQ(n, 2) << edge.first << "-" << edge.second;
  // Every boundary node of the discretization is used: the quads split the
  // coarse segments at the shared odd nodes, not at invented midpoints.
  std::set<std::int64_t> used;
  for (const auto& f : m.faces) used.insert(f.mesh.node_ids.begin(), f.mesh.node_ids.end());
  for (std::int64_t id = 0; id < m.prepared->boundary.node_count; ++id) EXPECT_EQ(used.count(id), 1u) << id;
}

TEST(MeshSurface, QuadCurvedPlateStaysOnTheCylinder) {
  Meshed m = mesh_sample("curved_plate.msh", 4.0, {}, ElementType::kQuad);
  expect_valid_quads(m, /*planar=*/false);
  for (const auto& f : m.faces)
    for (const Vec3& p : f.mesh.nodes) EXPECT_NEAR(std::hypot(p.x(), p.y()), 50.0, 0.03);
}

TEST(MeshSurface, QuadFaceWithAChamberKeepsTheChamberAndTheTargets) {
  Meshed m = mesh_sample("plate.msh", 4.0, {}, ElementType::kQuad, {testing::control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5)});
  expect_valid_quads(m);
  ASSERT_EQ(m.faces.size(), 1u);
  const FaceMesh& f = m.faces[0].mesh;
  std::size_t chamber = 0;
  double shortest = 1e9;
  for (std::size_t e = 0; e < f.element_count(); ++e) {
    if (f.zones[e] != Zone::kChamber) continue;
    ++chamber;
    for (int k = 0; k < 4; ++k)
      shortest = std::min(shortest, (f.nodes[f.elements[4 * e + k]] - f.nodes[f.elements[4 * e + (k + 1) % 4]]).norm());
  }
  EXPECT_GT(chamber, 100u);
  EXPECT_EQ(m.faces[0].quality.chamber_elements, chamber);
  // Squares of side s_l: a right-triangle lattice at 2 s_l, each cell split in 4.
  EXPECT_GT(shortest, 0.5 * 0.8);
}

// Issue 4's quad chamber targets: scaled Jacobian >= 0.9 for at least 95%
// of the chamber's quads, none below 0.5 (the plate lies in z = 0).
void expect_square_chambers(const Meshed& m) {
  ASSERT_EQ(m.faces.size(), 1u);
  const FaceMesh& f = m.faces[0].mesh;
  ASSERT_EQ(f.element_type, ElementType::kQuad);
  std::size_t chamber = 0, good = 0;
  double worst = 1;
  for (std::size_t e = 0; e < f.element_count(); ++e) {
    if (f.zones[e] != Zone::kChamber) continue;
    double sj = 1;
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = f.nodes[f.elements[4 * e + k]];
      const Vec3 a = f.nodes[f.elements[4 * e + (k + 1) % 4]] - p, b = f.nodes[f.elements[4 * e + (k + 3) % 4]] - p;
      sj = std::min(sj, a.cross(b).z() / (a.norm() * b.norm()));
    }
    ++chamber;
    good += sj >= 0.9;
    worst = std::min(worst, sj);
  }
  ASSERT_GT(chamber, 50u);
  EXPECT_GE(static_cast<double>(good) / chamber, 0.95) << good << " of " << chamber;
  EXPECT_GE(worst, 0.5);
}

TEST(MeshSurface, QuadChambersAreSquares) {
  LocalControl counted = testing::control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5);
  counted.layer_count = 10;
  const std::vector<std::pair<std::string, std::vector<LocalControl>>> cases = {
      {"interior point", {testing::control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5)}},
      {"90-degree corner", {testing::control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5)}},
      {"edge point", {testing::control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 5)}},
      {"colliding", {testing::control(SourceKind::kFacePoint, {40, 50, 0}, 0.5, 5), testing::control(SourceKind::kFacePoint, {52, 50, 0}, 0.5, 5)}},
      {"10 even layers", {counted}}};
  for (const auto& [name, controls] : cases) {
    SCOPED_TRACE(name);
    Meshed m = mesh_sample("plate.msh", 8.0, {}, ElementType::kQuad, controls);
    expect_valid_quads(m);
    expect_square_chambers(m);
  }
}

// A reverse control (local size 8 over a global 2) coarsens its zone: the
// residual field's cap is the largest size asked for, not s_g, else the
// whole transition collapses to s_g (that bug made 5126 elements and 17°).
TEST(MeshSurface, ReverseControlKeepsItsCoarseTransition) {
  Meshed m = mesh_sample("plate.msh", 2.0, {}, ElementType::kTriangle,
                         {testing::control(SourceKind::kFacePoint, {50, 50, 0}, 8, 20)});
  ASSERT_EQ(m.faces.size(), 1u);
  const QualityStats& q = m.faces[0].quality;
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_GE(q.triangle.min_angle_deg.min, 35.0);
  EXPECT_GE(q.far_field.share(), 0.95);
  EXPECT_LT(m.faces[0].mesh.element_count(), 1500u);  // all at s_g would be ~2900
}

// The residual chamber's field is H-shock limited (beta 1.4 by default). The
// issue's target is a neighbour ratio (sqrt of the area ratio) within
// beta + 10% = 1.54. Measured: fig19 1.501, colliding 1.485, edge 1.532 (a
// single-element maximum: any change to the mesher moves it by a few
// hundredths).
TEST(MeshSurface, NeighbourSizeRatioStaysWithinBetaPlusTenPercent) {
  const std::vector<std::vector<LocalControl>> cases = {
      {testing::control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5)},
      {testing::control(SourceKind::kFacePoint, {40, 50, 0}, 0.5, 5), testing::control(SourceKind::kFacePoint, {52, 50, 0}, 0.5, 5)},
      {testing::control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 5)}};
  for (std::size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE("case " + std::to_string(k));
    Meshed m = mesh_sample("plate.msh", 8.0, {}, ElementType::kTriangle, cases[k]);
    ASSERT_EQ(m.faces.size(), 1u);
    EXPECT_EQ(m.faces[0].quality.inverted, 0u);
    EXPECT_GT(m.faces[0].quality.neighbour_pairs, 100u);
    EXPECT_LE(m.faces[0].quality.max_neighbour_size_ratio, 1.4 * 1.1);
  }
}

// The triangle targets on the plate cases of ../shared/data: worst
// angle >= 35°, 1st percentile >= 40°, far-field conformity >= 0.99 (against
// the request's analytic field; measured 0.9915-0.9994). The mean target
// (54°) is met (54.01-56.12) but moves by ±0.2° with rounding, so the test
// holds it at 53.5°, above Gmsh's 53.1-54.0 on the same cases.
TEST(MeshSurface, TrianglePlateCasesMeetTheResidualTargets) {
  struct Case {
    const char* name;
    double global_size;
    std::vector<LocalControl> controls;
  };
  const std::vector<Case> cases = {
      {"fig19", 8.0, {testing::control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5)}},
      {"colliding", 8.0, {testing::control(SourceKind::kFacePoint, {40, 50, 0}, 0.5, 5),
                          testing::control(SourceKind::kFacePoint, {52, 50, 0}, 0.5, 5)}},
      {"edge point", 8.0, {testing::control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 5)}},
      {"reverse", 2.0, {testing::control(SourceKind::kFacePoint, {50, 50, 0}, 8, 20)}}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Meshed m = mesh_sample("plate.msh", c.global_size, {}, ElementType::kTriangle, c.controls);
    ASSERT_EQ(m.faces.size(), 1u);
    const QualityStats& q = m.faces[0].quality;
    EXPECT_EQ(q.inverted, 0u);
    EXPECT_GE(q.triangle.min_angle_deg.min, 35.0);
    EXPECT_GE(q.triangle.min_angle_deg.p1, 40.0);
    EXPECT_GE(q.triangle.min_angle_deg.mean, 53.5);
    EXPECT_GE(q.far_field.share(), 0.99);
  }
}

TEST(MeshSurface, CurvedPlateNodesLieOnTheCylinder) {
  // Quarter cylinder of radius 50 about the z axis, tessellated at 3: the
  // input's chords sag by up to 3^2 / (8 * 50) = 0.0225 from the cylinder.
  // The nodes lie on the smooth surface the facets sample (the chart's
  // Phong points, boundary nodes on their arcs): within a tenth of that.
  for (ElementType element : {ElementType::kTriangle, ElementType::kQuad}) {
    Meshed m = mesh_sample("curved_plate.msh", 4.0, {}, element);
    ASSERT_EQ(m.faces.size(), 1u);
    const FaceMesh& mesh = m.faces[0].mesh;
    EXPECT_EQ(m.faces[0].quality.inverted, 0u);
    EXPECT_GT(mesh.element_count(), 250u);
    double worst = 0;
    for (const Vec3& p : mesh.nodes) worst = std::max(worst, std::abs(std::hypot(p.x(), p.y()) - 50.0));
    EXPECT_LT(worst, 0.00225);
  }
}

// Issue 20: the corpus bracket's holes (radius 1.5, 2.5 and 4) are
// tessellated by 13, 16 and 16 chords; at 16 segments per circle the
// mesh's nodes sat on those chords, so its boundary cut inside the holes by
// 2.9 % of the radius (the target is 2 %). Boundary nodes now lie on the
// curve the chords sample: on each hole's circle, and the mesh's chords sag
// by the 16-gon's 1.9 % at most.
TEST(MeshSurface, TheBracketsSmallHolesAreMeshedOnTheirCircles) {
  Meshed m = mesh_sample("cad/bracket_small_holes.msh", 5.0);
  ASSERT_EQ(m.faces.size(), 1u);
  const FaceMesh& mesh = m.faces[0].mesh;
  EXPECT_EQ(m.faces[0].quality.inverted, 0u);
  const std::int64_t boundary_ids = m.prepared->boundary.node_count;
  struct Hole {
    Vec3 centre;
    double radius;
  };
  for (const Hole& hole : {Hole{{15, 15, 0}, 1.5}, Hole{{40, 42, 0}, 2.5}, Hole{{82, 18, 0}, 4}}) {
    SCOPED_TRACE("hole of radius " + std::to_string(hole.radius));
    std::set<int> on_hole;
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
      if (mesh.node_ids[i] < boundary_ids && (mesh.nodes[i] - hole.centre).norm() < 1.5 * hole.radius) {
        EXPECT_NEAR((mesh.nodes[i] - hole.centre).norm(), hole.radius, 1e-9);
        on_hole.insert(static_cast<int>(i));
      }
    EXPECT_GE(on_hole.size(), 16u);
    int chords = 0;
    const int k = mesh.nodes_per_element();
    for (std::size_t e = 0; e < mesh.element_count(); ++e)
      for (int j = 0; j < k; ++j) {
        const int a = mesh.elements[k * e + j], b = mesh.elements[k * e + (j + 1) % k];
        if (!on_hole.count(a) || !on_hole.count(b)) continue;
        ++chords;
        EXPECT_GE((0.5 * (mesh.nodes[a] + mesh.nodes[b]) - hole.centre).norm(), 0.98 * hole.radius);
      }
    EXPECT_EQ(chords, static_cast<int>(on_hole.size()));
  }
}

// Issue 20 / 21 item 4: the corpus wedge's 12-degree tip. Proximity sized
// its sides by their width but the tip by its neighbours, so the spacing
// grew towards the tip: one long sliver band (triangles of 16 and 28
// degrees at s_g 4, p1 28). Now the sides are graded towards the tip at the
// width across the wedge, and the tip's own triangle, one of them, is the
// only element with the corner's angle.
TEST(MeshSurface, TheWedgesSidesAreGradedTowardsItsSharpTip) {
  for (const double sg : {2.0, 4.0, 8.0}) {
    SCOPED_TRACE("s_g " + std::to_string(sg));
    Meshed m = mesh_sample("cad/acute_wedge.msh", sg);
    ASSERT_EQ(m.faces.size(), 1u);
    const FaceMesh& mesh = m.faces[0].mesh;
    EXPECT_EQ(m.faces[0].quality.inverted, 0u);
    const SharpCorner corner = m.prepared->geometric_sizes->corners.at(0);
    int at_tip = 0;
    double worst = 180;
    for (std::size_t e = 0; e < mesh.element_count(); ++e) {
      const Vec3 &a = mesh.nodes[mesh.elements[3 * e]], &b = mesh.nodes[mesh.elements[3 * e + 1]],
                 &c = mesh.nodes[mesh.elements[3 * e + 2]];
      if (a.norm() < 1e-9 || b.norm() < 1e-9 || c.norm() < 1e-9) {
        ++at_tip;
        continue;
      }
      if (std::max({a.norm(), b.norm(), c.norm()}) > sg / corner.slope) continue;  // past the grading
      worst = std::min(worst, testing::min_angle(mesh, e));
    }
    EXPECT_EQ(at_tip, 1);
    EXPECT_GE(worst, 38.0);
    // The side along y = 0: node spacing against the law slope * r, between
    // the tip's segment and where the law reaches s_g.
    std::vector<double> side;
    for (const Vec3& p : mesh.nodes)
      if (std::abs(p.y()) < 1e-9 && p.x() < sg / corner.slope) side.push_back(p.x());
    std::sort(side.begin(), side.end());
    ASSERT_GE(side.size(), 6u);
    EXPECT_NEAR(side[1], corner.tip_size, 0.2 * corner.tip_size);
    for (std::size_t i = 2; i + 1 < side.size(); ++i) {
      const double spacing = side[i + 1] - side[i], law = corner.slope * 0.5 * (side[i] + side[i + 1]);
      EXPECT_NEAR(spacing / law, 1.0, 0.2) << "at x = " << side[i];
    }
  }
}

// Random requests (issue 20), seed 10 #178: a vertex control at the wedge's
// tip, coarser (s_l 4, R 8 at s_g 8: p1 15.5, the control sized the corner)
// or finer (s_l 0.3, R 3 at s_g 4: 20 triangles under 38 degrees, rows of
// 0.3 where the wedge is narrower than 0.3). The finer of the control and
// the corner's grading spaces the sides, the tip's segment is at most the
// control's size there, and the chamber yields to the finer boundary.
TEST(MeshSurface, AControlAtTheWedgesTipKeepsItsSidesGraded) {
  struct Case {
    double sg, size, radius;
  };
  for (const Case& c : {Case{8, 4, 8}, Case{4, 0.3, 3}}) {
    SCOPED_TRACE("s_l " + std::to_string(c.size));
    LocalControl control;
    control.kind = SourceKind::kFaceVertex, control.location = Vec3::Zero();
    control.local_size = c.size, control.radius = c.radius;
    Meshed m = mesh_sample("cad/acute_wedge.msh", c.sg, {}, ElementType::kTriangle, {control});
    ASSERT_EQ(m.faces.size(), 1u);
    const FaceMesh& mesh = m.faces[0].mesh;
    EXPECT_EQ(m.faces[0].quality.inverted, 0u);
    int at_tip = 0;
    double worst = 180;
    for (std::size_t e = 0; e < mesh.element_count(); ++e) {
      const Vec3 &a = mesh.nodes[mesh.elements[3 * e]], &b = mesh.nodes[mesh.elements[3 * e + 1]],
                 &p = mesh.nodes[mesh.elements[3 * e + 2]];
      if (a.norm() < 1e-9 || b.norm() < 1e-9 || p.norm() < 1e-9)
        ++at_tip;
      else
        worst = std::min(worst, testing::min_angle(mesh, e));
    }
    EXPECT_EQ(at_tip, 1);
    EXPECT_GE(worst, 35.0);
  }
}

// Random requests (issue 20): a control coarser than the geometry it sits
// on. At the bracket's slot (a vertex where the arc of radius 4 meets the
// straight side) s_l 5 with R 20 laid rows of 5 against the arc's nodes at
// 1.56 (curvature 16): triangles of 5.5 and 8.9 degrees; beside the corpus
// strip 0.8 wide, an edge point of s_l 4.5 with R 9 made 25-degree ones.
// Where the zone's boundary is spaced much finer than the control's law
// the chamber yields, and the residual mesher follows the finer of the two.
TEST(MeshSurface, AChamberCoarserThanTheGeometryYieldsToIt) {
  struct Case {
    std::string part;
    double sg;
    LocalControl control;
  };
  for (const Case& c :
       {Case{"cad/bracket_small_holes.msh", 10, testing::control(SourceKind::kFaceVertex, {59, 44, 0}, 5, 20)},
        Case{"cad/narrow_faces.msh", 3, testing::control(SourceKind::kEdgePoint, {71.1, 4.47536, 0}, 4.5, 9)}}) {
    SCOPED_TRACE(c.part);
    MeshOptions options;
    Meshed m = mesh_sample(c.part, c.sg, options, ElementType::kTriangle, {c.control});
    ASSERT_FALSE(m.faces.empty());
    for (const FaceResult& f : m.faces) {
      EXPECT_EQ(f.quality.inverted, 0u);
      EXPECT_EQ(f.quality.chamber_elements, 0u) << "face " << f.mesh.face_id;
      EXPECT_GE(f.quality.triangle.min_angle_deg.min, 35.0) << "face " << f.mesh.face_id;
    }
  }
}

// Random requests (issue 20), seed 10 #144: the edge point on plate_hole's
// hole with s_l 9 and R 9, beside two face points, made a triangle of 1.1
// degrees where its zone ended just short of the hole's vertex.
TEST(MeshSurface, AZoneEndingJustShortOfAVertexLeavesNoSliver) {
  Meshed m = mesh_sample("plate_hole.msh", 6, {}, ElementType::kTriangle,
                         {testing::control(SourceKind::kFacePoint, {90.6829, 63.6012, 0}, 3, 6),
                          testing::control(SourceKind::kEdgePoint, {72.2398, 31.5218, 0}, 9, 9),
                          testing::control(SourceKind::kFacePoint, {17.7382, 27.1957, 0}, 1.8, 12)});
  ASSERT_FALSE(m.faces.empty());
  for (const FaceResult& f : m.faces) {
    EXPECT_EQ(f.quality.inverted, 0u);
    EXPECT_GE(f.quality.triangle.min_angle_deg.min, 30.0) << "face " << f.mesh.face_id;
  }
}

// Random requests (issue 20), the largest class left on the paper's plates:
// an edge point 7.5 from the plate's corner with R 16. The chamber's side
// ran on past the corner (still within 30 degrees seen from the source), so
// its rays swung with the top edge and every front past the corner was
// squeezed into a sheared band: 52 chamber triangles under 30 degrees
// (worst 23.8). The side ends at the corner now; the lattice is clipped by
// the top edge and the residual fills the band.
TEST(MeshSurface, AnEdgePointsZoneWrappingTheFacesCornerKeepsItsLattice) {
  Meshed m = mesh_sample("plate.msh", 8, {}, ElementType::kTriangle,
                         {testing::control(SourceKind::kEdgePoint, {100, 92.468, 0}, 1.6, 16)});
  ASSERT_EQ(m.faces.size(), 1u);
  const FaceMesh& mesh = m.faces[0].mesh;
  int chamber = 0, near_ideal = 0;
  for (std::size_t e = 0; e < mesh.zones.size(); ++e) {
    if (mesh.zones[e] != Zone::kChamber) continue;
    ++chamber;
    near_ideal += testing::min_angle(mesh, e) >= 50.0;
  }
  EXPECT_GT(chamber, 200);  // the half disc clipped by the top edge, about 280
  EXPECT_GE(near_ideal, 0.95 * chamber);
  EXPECT_GE(m.faces[0].quality.triangle.min_angle_deg.min, 38.0);
}

// Random requests (issue 20), the largest class left on the corpus wedge:
// an edge point on its hole of radius 2 with R 6. The sides follow the hole
// round until they turn 30 degrees seen from the source; the rows along
// them were sheared (chamber triangles of 23 and 24 degrees) and left a
// widening gap to the hole beyond. Where a side is cut because the boundary
// curves away from the face, the chamber yields and the residual mesher
// follows the control's law (p1 34.4 -> 41.4).
TEST(MeshSurface, AnEdgeChamberOnASmallHoleYieldsToTheResidual) {
  const LocalControl c = testing::control(SourceKind::kEdgePoint, {61.6431, 4.92827, 0}, 0.6, 6);
  Meshed m = mesh_sample("cad/acute_wedge.msh", 6, {}, ElementType::kTriangle, {c});
  ASSERT_EQ(m.faces.size(), 1u);
  const FaceMesh& mesh = m.faces[0].mesh;
  EXPECT_EQ(m.faces[0].quality.chamber_elements, 0u);
  double worst = 180;
  int near_hole = 0;
  for (std::size_t e = 0; e < mesh.zones.size(); ++e) {
    bool at_tip = false, at_hole = false;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.nodes[mesh.elements[3 * e + k]];
      at_tip |= p.head<2>().norm() < 1;
      at_hole |= (p - c.location).norm() < c.radius;
    }
    if (at_tip) continue;  // the wedge's 12-degree tip grades down on its own
    near_hole += at_hole;
    worst = std::min(worst, testing::min_angle(mesh, e));
  }
  EXPECT_GT(near_hole, 150);  // the control's law is followed
  EXPECT_GE(worst, 38.0);
}

// Random requests (issue 20), seed 10 #167: a reverse face point (s_l 12,
// R 24) whose zone overlaps the slowly growing law of an edge point (s_l
// 2.4, R 16): the finer law wins there (combined_size.h), but the lattice
// was laid at 12 wherever it fitted, and the residual beside it, at 3 to 6,
// met its 12-long sides with 18-degree triangles. A chamber triangle is kept
// only where no other control asks for less than 0.8 of its size.
TEST(MeshSurface, AChamberIsNotLaidWhereAnotherControlsLawIsFiner) {
  MeshOptions options;
  Meshed m = mesh_sample("plate.msh", 8, options, ElementType::kTriangle,
                         {testing::control(SourceKind::kFacePoint, {53.8643, 40.0069, 0}, 12, 24),
                          testing::control(SourceKind::kEdgePoint, {0, 27.4164, 0}, 2.4, 16),
                          testing::control(SourceKind::kFacePoint, {69.9929, 94.8122, 0}, 12, 12)});
  ASSERT_EQ(m.faces.size(), 1u);
  const FaceMesh& mesh = m.faces[0].mesh;
  int coarse = 0, finer_law_wins = 0;
  for (std::size_t e = 0; e < mesh.zones.size(); ++e) {
    if (mesh.zones[e] != Zone::kChamber) continue;
    const Vec3 &a = mesh.nodes[mesh.elements[3 * e]], &b = mesh.nodes[mesh.elements[3 * e + 1]],
               &c = mesh.nodes[mesh.elements[3 * e + 2]];
    const double size = ((a - b).norm() + (b - c).norm() + (c - a).norm()) / 3;
    if (size < 6) continue;  // the edge point's own chamber
    ++coarse;
    finer_law_wins += m.prepared->finest_refining_without((a + b + c) / 3, 0) < 0.8 * size * 0.999;
  }
  EXPECT_GT(coarse, 10);  // the reverse lattice is still laid where nothing finer asks
  // A notch the tidying closes (no new node) may reach a little farther.
  EXPECT_LE(finer_law_wins, 2);
  EXPECT_GE(m.faces[0].quality.triangle.min_angle_deg.min, 25.0);
}

// Random requests (issue 20), seed 13 #4: an edge point 2.7 from the
// plate's corner with s_l 9 made the corner's triangle out of a 2.7 edge
// and a 6.3 one (23.5 degrees). Closer to a CAD vertex than half its local
// size, as a face point is to an edge, it is that vertex, with a warning.
TEST(MeshSurface, AnEdgePointCloserToAVertexThanHalfItsSizeIsThatVertex) {
  SizingRequest sizing;
  sizing.global_size = 6;
  sizing.curvature_segments = 0;
  const LocalControl c = testing::control(SourceKind::kEdgePoint, {2.72711, 100, 0}, 9, 9);
  LocalControl fine = c;  // the same place with a size it is more than half of away: kept inside the edge
  fine.location = {2.72711, 0, 0}, fine.local_size = 5, fine.radius = 5;
  sizing.local_controls = {c, fine};
  Meshed m = mesh_request("plate.msh", sizing);
  ASSERT_TRUE(m.prepared);
  ASSERT_EQ(m.prepared->warnings.size(), 1u);
  EXPECT_EQ(m.prepared->warnings[0].field, "sizing.local_controls[0]");
  EXPECT_NE(m.prepared->warnings[0].message.find("meshed as a vertex control at (0, 100, 0)"), std::string::npos)
      << m.prepared->warnings[0].message;
  EXPECT_EQ(m.prepared->virtual_geometry.sources[0].kind, SourceKind::kFaceVertex);
  EXPECT_EQ(m.prepared->virtual_geometry.sources[1].kind, SourceKind::kEdgePoint);
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_GE(m.faces[0].quality.triangle.min_angle_deg.min, 25.0);
}

// Random requests (issue 20), seed 13 #26: an edge point on the bracket's
// slot 3.3 before the slot's rounded end (radius 4, three chords without
// curvature sizing) with R 10. Its side ran round the end, which turns 73
// degrees away from the face while every chord turned under 30 and the
// view from the source stayed under 30: the rows beside it were sheared and
// the residual put a node 0.35 from an arc node (8.8 degrees). A side whose
// boundary turns away from the face by more than 45 degrees makes the
// chamber yield; plate_hole's hole of radius 15 (19 degrees within R 5)
// keeps its chamber.
TEST(MeshSurface, AnEdgeChamberRunningRoundASlotsEndYields) {
  SizingRequest sizing;
  sizing.global_size = 10;
  sizing.curvature_segments = 0;
  sizing.local_controls = {testing::control(SourceKind::kEdgePoint, {71.7198, 44, 0}, 2, 10)};
  Meshed slot = mesh_request("cad/bracket_small_holes.msh", sizing);
  ASSERT_EQ(slot.faces.size(), 1u);
  EXPECT_EQ(slot.faces[0].quality.chamber_elements, 0u);
  EXPECT_GE(slot.faces[0].quality.triangle.min_angle_deg.min, 30.0);
  Meshed hole = mesh_sample("plate_hole.msh", 6, {}, ElementType::kTriangle,
                            {testing::control(SourceKind::kEdgePoint, {60, 55, 0}, 0.5, 5)});
  ASSERT_EQ(hole.faces.size(), 1u);
  EXPECT_GT(hole.faces[0].quality.chamber_elements, 300u);
}

// Random requests (issue 20), seed 16 #100: a vertex control of s_l 1.6
// with R 16 on the tube's rim (radius 8), a coarsening one of 12 at the same
// vertex and a face point near it. The chamber's sides followed the rim
// round, which bends towards the face in the tube's chart, until the view
// from the source reached 30 degrees (58 degrees of arc): the rows beside
// them sheared, and the face kept triangles of 13.7 and 18.8 degrees at
// the sides' ends. Past 45 degrees of bend either way the chamber yields.
TEST(MeshSurface, AChamberAlongATubesRimYields) {
  Meshed m = mesh_sample("cad/tube.msh", 8, {}, ElementType::kTriangle,
                         {testing::control(SourceKind::kFacePoint, {1.93444, -7.72128, 30.1866}, 2.4, 8),
                          testing::control(SourceKind::kFaceVertex, {8, 0, 40}, 1.6, 16),
                          testing::control(SourceKind::kFaceVertex, {8, 0, 40}, 12, 24)});
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0].quality.inverted, 0u);
  EXPECT_GE(m.faces[0].quality.triangle.min_angle_deg.min, 35.0);
}

// Random requests (issue 20), seed 10 #147: a face point of s_l 3 with R 10
// beside the bracket's hole of radius 1.5, whose curvature sizing (0.59 on
// the hole, graded at beta) is finer than 3 over much of the zone. The
// lattice was laid there at 3 and met the graded residual with 22.7-degree
// triangles. Chamber triangles are kept only where the geometric sizes are
// at least 0.8 of theirs too.
TEST(MeshSurface, AFacePointsLatticeIsNotLaidWhereTheGeometryIsFiner) {
  Meshed m = mesh_sample("cad/bracket_small_holes.msh", 10, {}, ElementType::kTriangle,
                         {testing::control(SourceKind::kEdgePoint, {100, 38.1295, 0}, 3, 10),
                          testing::control(SourceKind::kFacePoint, {26.3684, 5.85406, 0}, 3, 10)});
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_GT(m.faces[0].quality.chamber_elements, 50u);
  EXPECT_GE(m.faces[0].quality.triangle.min_angle_deg.min, 30.0);
}

// The quad route's split can fold a quad where the smoothing would open it;
// with smoothing off (options.smoothing false) the corpus wedge at s_g 8
// was INTERNAL ("all-quad split left quad 79 inverted"). The folded quads'
// own nodes are moved now. Then the split's node 0.005 from a boundary node
// (random requests: quads of SJ 0.34 with smoothing, refused as thin
// without) came from the coarse front: a point 0.11 over a boundary segment
// 14.8 long, a 0.8-degree triangle; such points are not inserted now.
TEST(MeshSurface, AQuadFaceWithoutSmoothingIsNeverLeftFolded) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/cad/acute_wedge.msh");
  ASSERT_TRUE(surface.ok()) << surface.status();
  SizingRequest sizing;
  sizing.global_size = 8;
  sizing.element_type = ElementType::kQuad;
  sizing.curvature_segments = 0;
  MeshOptions options;
  options.smoothing = false;
  auto prepared = prepare_surface(*surface, sizing, options, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  std::vector<FaceResult> faces;
  const absl::Status st =
      mesh_all_faces(**prepared, 1, nullptr, [&](FaceResult&& f) { faces.push_back(std::move(f)); });
  EXPECT_TRUE(st.ok()) << st;
  for (const FaceResult& f : faces) EXPECT_EQ(f.quality.inverted, 0u);
  // Smoothed, every quad away from the 12-degree tip is fair.
  Meshed m = mesh_sample("cad/acute_wedge.msh", 8, {}, ElementType::kQuad);
  ASSERT_EQ(m.faces.size(), 1u);
  const FaceMesh& mesh = m.faces[0].mesh;
  double worst = 1;
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    bool at_tip = false;
    std::array<Vec3, 4> q;
    for (int k = 0; k < 4; ++k) {
      q[k] = mesh.nodes[mesh.elements[4 * e + k]];
      at_tip |= q[k].norm() < 0.01;
    }
    if (!at_tip) worst = std::min(worst, quad_metrics(q, Vec3::UnitZ()).scaled_jacobian);
  }
  EXPECT_GE(worst, 0.6);
}

TEST(MeshSurface, ElementBudgetIsEnforcedBeforeMeshing) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/plate.msh");
  ASSERT_TRUE(surface.ok());
  SizingRequest sizing;
  sizing.global_size = 0.5;  // about 92,000 triangles
  MeshOptions options;
  options.element_budget = 10000;
  auto prepared = prepare_surface(*surface, sizing, options, PipelineLimits{});
  EXPECT_EQ(prepared.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(prepared.status().message().find("92"), std::string::npos) << prepared.status();
}

// random_cad_requests seed 9 #153: box.msh at s_g 1 with a 0.1 face control
// 1.2 from an edge: a quadrature leaf of that edge's size law hid the law's
// step, Newton placed node 56 at 50.92 after node 55 at 53.26, and the call
// was INTERNAL. Such a leaf's nodes now take the linear guess.
TEST(MeshSurface, AnEdgeLawWhoseStepHidesInALeafStillPlacesItsNodesInOrder) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/box.msh");
  ASSERT_TRUE(surface.ok());
  SizingRequest sizing;
  sizing.global_size = 1;
  LocalControl c;
  c.location = Vec3(50.1156, 40, 1.19506);
  c.local_size = 0.1;
  c.radius = 0.5;
  sizing.local_controls.push_back(c);
  MeshOptions options;
  options.discretize_only = true;
  auto prepared = prepare_surface(*surface, sizing, options, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  for (const EdgeDiscretization& d : (*prepared)->boundary.edges)
    for (std::size_t i = 1; i < d.arc.size(); ++i) EXPECT_GT(d.arc[i], d.arc[i - 1]);
}

TEST(MeshSurface, CancelledTokenStopsTheFace) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/plate.msh");
  ASSERT_TRUE(surface.ok());
  SizingRequest sizing;
  sizing.global_size = 0.5;
  auto prepared = prepare_surface(*surface, sizing, {}, PipelineLimits{});
  ASSERT_TRUE(prepared.ok());
  CancelToken cancel;
  cancel.cancel();
  EXPECT_EQ(mesh_face(**prepared, 0, &cancel).status().code(), absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace bicameral

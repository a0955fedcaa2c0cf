// File: measure_test.cpp
// The measuring stick of cad_corpus.py and random_cad_requests.py, on cases
// whose answer is known by construction: a mesh equal to its input, one node
// moved by d, a corner cut off, a seam of duplicated nodes, a flipped
// element, a cylinder's curvature size and a strip's width.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "tests/bench/measure/fidelity_report.h"
#include "tests/bench/measure/input_features.h"
#include "tests/bench/measure/mesh_fidelity.h"
#include "tests/bench/measure/reference_size.h"

namespace bicameral::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

// An nx x ny grid of w x h rectangles in the plane z = 0, each split into two
// triangles; face id 1 left of x = split, 2 right of it (split <= 0: one face).
Surface grid_surface(int nx, int ny, double w = 1, double h = 1, double split = 0) {
  Surface s;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) s.nodes.emplace_back(i * w, j * h, 0);
  auto at = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int id = split > 0 && (i + 0.5) * w > split ? 2 : 1;
      s.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      s.face_ids.push_back(id), s.face_ids.push_back(id);
    }
  return s;
}

MeshFile mesh_of(const Surface& s) {
  MeshFile m;
  m.nodes = s.nodes;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) m.tags.push_back(static_cast<std::int64_t>(i) + 1);
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    m.elements.push_back({s.face_ids.empty() ? 1 : s.face_ids[t], 3,
                          {s.triangles[t][0], s.triangles[t][1], s.triangles[t][2], 0}});
  return m;
}

Fidelity measure(const Surface& input, const MeshFile& mesh, double sg = 2) {
  const InputFeatures f = find_input_features(input, 30);
  ReferenceOptions ro;
  ro.global_size = sg;
  FidelityOptions fo;
  fo.global_size = sg;
  return measure_fidelity(input, f, reference_sizes(input, f, ro), mesh, fo);
}

TEST(BenchMeasure, MeshEqualToItsInputDeviatesNowhere) {
  const Surface s = grid_surface(10, 10);
  const Fidelity f = measure(s, mesh_of(s));
  EXPECT_EQ(f.elements, 200u);
  EXPECT_LT(f.surface_mesh_to_input, 1e-12);
  EXPECT_LT(f.surface_input_to_mesh, 1e-12);
  EXPECT_EQ(f.boundary_mesh_to_input.max_distance, 0);
  EXPECT_EQ(f.boundary_input_to_mesh.max_distance, 0);
  EXPECT_EQ(f.boundary_mesh_to_input.violations + f.boundary_input_to_mesh.violations, 0u);
  EXPECT_EQ(f.corners, 4u);
  EXPECT_EQ(f.missing_corners, 0u);
  EXPECT_EQ(f.free_edges, 40u);
  EXPECT_EQ(f.nonconforming_edges, 0u);
  EXPECT_EQ(f.inverted + f.flipped_entities + f.degenerate, 0u);
  EXPECT_NEAR(f.min_angle_deg.min, 45, 1e-9);
  EXPECT_NEAR(f.min_angle_deg.mean, 45, 1e-9);
  // Unit edges against s_g 2: the 200 axis edges at 0.5 fall short, the 100
  // diagonals at 0.71 are in.
  EXPECT_EQ(f.far_edges, 320u);
  EXPECT_EQ(f.far_conforming, 100u);
}

// A 12-degree tip and an equilateral triangle on its far side: the tip's
// triangle holds the corner's angle and leaves the percentiles taken away
// from sharp corners; the square corners of a grid are not sharp.
TEST(BenchMeasure, ElementsAtASharpCornerAreLeftOutOfTheOffSharpPercentiles) {
  Surface s;
  const double a = 12 * kPi / 180;
  const Vec3 p(10, 0, 0), q(10 * std::cos(a), 10 * std::sin(a), 0);
  const Vec3 out = Vec3(std::cos(a / 2), std::sin(a / 2), 0);
  s.nodes = {Vec3(0, 0, 0), p, q, 0.5 * (p + q) + std::sqrt(0.75) * (q - p).norm() * out};
  s.triangles = {{0, 1, 2}, {1, 3, 2}};
  const Fidelity f = measure(s, mesh_of(s), 10);
  EXPECT_NEAR(f.min_angle_deg.min, 12, 1e-9);
  EXPECT_EQ(f.min_angle_off_sharp.count, 1u);
  EXPECT_NEAR(f.min_angle_off_sharp.min, 60, 1e-9);
  EXPECT_EQ(measure(grid_surface(4, 4), mesh_of(grid_surface(4, 4))).min_angle_off_sharp.count, 32u);
}

TEST(BenchMeasure, OneNodeMovedByDIsDOffTheInput) {
  const Surface s = grid_surface(10, 10);
  MeshFile m = mesh_of(s);
  const double d = 0.25;
  m.nodes[5 * 11 + 5].z() += d;
  const Fidelity f = measure(s, m);
  EXPECT_NEAR(f.surface_mesh_to_input, d, 1e-12);
  // The input node under it is nearer to the tent's slopes than d.
  EXPECT_GT(f.surface_input_to_mesh, 0.5 * d);
  EXPECT_LT(f.surface_input_to_mesh, d);
  EXPECT_EQ(f.boundary_mesh_to_input.max_distance, 0);
}

TEST(BenchMeasure, CutCornerIsMissingAndHalfADiagonalOff) {
  const Surface s = grid_surface(10, 10);
  MeshFile m = mesh_of(s);
  // The top-right square's two triangles become one that leaves out (10, 10).
  m.elements.resize(m.elements.size() - 2);
  m.elements.push_back({1, 3, {9 * 11 + 9, 9 * 11 + 10, 10 * 11 + 9, 0}});
  const Fidelity f = measure(s, m);
  EXPECT_EQ(f.missing_corners, 1u);
  EXPECT_NEAR(f.worst_corner_distance, 1.0, 1e-12);  // the nearest node, (10, 9) or (9, 10)
  EXPECT_NEAR(f.boundary_input_to_mesh.max_distance, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(f.surface_input_to_mesh, std::sqrt(0.5), 1e-12);
  EXPECT_GE(f.boundary_input_to_mesh.violations, 1u);
  EXPECT_EQ(f.nonconforming_edges, 0u);  // the cut edge ends on the open boundary
}

TEST(BenchMeasure, DuplicatedNodesOnASharedEdgeDoNotConform) {
  const Surface s = grid_surface(10, 4, 1, 1, 5);
  EXPECT_EQ(measure(s, mesh_of(s)).nonconforming_edges, 0u);
  MeshFile m = mesh_of(s);
  // Face 2 gets its own copies of the nodes on x = 5.
  std::map<int, int> copy;
  for (auto& e : m.elements) {
    if (e.entity != 2) continue;
    for (int k = 0; k < 3; ++k) {
      if (m.nodes[e.nodes[k]].x() != 5) continue;
      if (!copy.count(e.nodes[k])) {
        copy[e.nodes[k]] = static_cast<int>(m.nodes.size());
        m.nodes.push_back(m.nodes[e.nodes[k]]);
        m.tags.push_back(static_cast<std::int64_t>(m.nodes.size()));
      }
      e.nodes[k] = copy[e.nodes[k]];
    }
  }
  const Fidelity f = measure(s, m);
  EXPECT_EQ(f.nonconforming_edges, 2u * 4u);  // four edges up x = 5, once on each side
}

TEST(BenchMeasure, FlippedElementIsInvertedAndAFlippedFaceIsFlipped) {
  const Surface s = grid_surface(6, 6);
  MeshFile m = mesh_of(s);
  std::swap(m.elements[7].nodes[1], m.elements[7].nodes[2]);
  Fidelity f = measure(s, m);
  EXPECT_EQ(f.inverted, 1u);
  EXPECT_EQ(f.flipped_entities, 0u);
  for (auto& e : m.elements) std::swap(e.nodes[1], e.nodes[2]);
  f = measure(s, m);  // now only element 7 agrees with the input
  EXPECT_EQ(f.flipped_entities, 1u);
  EXPECT_EQ(f.inverted, 1u);
}

// An open cylinder of radius r: n nodes round, rings every `pitch`, height h.
Surface cylinder(double r, int n, double h, int rings) {
  Surface s;
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * (i + 0.5 * (j % 2)) / n;
      s.nodes.emplace_back(r * std::cos(a), r * std::sin(a), h * j / rings);
    }
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * n + i, b = j * n + (i + 1) % n, c = (j + 1) * n + i, d = (j + 1) * n + (i + 1) % n;
      if (j % 2 == 0) {
        s.triangles.push_back({a, b, c});
        s.triangles.push_back({b, d, c});
      } else {
        s.triangles.push_back({a, d, c});
        s.triangles.push_back({a, b, d});
      }
    }
  s.face_ids.assign(s.triangles.size(), 1);
  return s;
}

TEST(BenchMeasure, CurvatureSizeOfACylinderIsTwoRSinPiOverN) {
  const double r = 8;
  const Surface s = cylinder(r, 48, 20, 19);
  const InputFeatures f = find_input_features(s, 30);
  EXPECT_EQ(f.count(EdgeKind::kOpen), 2u * 48u);
  ReferenceOptions o;
  o.global_size = 100;
  o.proximity = false;
  const ReferenceSizes sizes = reference_sizes(s, f, o);
  const double expected = 2 * r * std::sin(kPi / 16);
  // The rims: the circle through three nodes of a regular 48-gon is the circle.
  EXPECT_NEAR(sizes.curve_curvature[0], expected, 1e-9);
  // The face: the normal-cycle tensor of a regular tessellation, within 5 %.
  const int middle = 10 * 48 + 7;
  EXPECT_NEAR(sizes.face_curvature[middle], expected, 0.05 * expected);
  EXPECT_NEAR(sizes.graded[middle], expected, 0.05 * expected);
  o.curvature_segments = 0;
  EXPECT_EQ(reference_sizes(s, f, o).graded[middle], 100);
}

TEST(BenchMeasure, ProximityIsTheWidthOfAStripAndGradesOutAtLnBeta) {
  // Faces 1 (x < 0.3: a strip 0.3 wide) and 2 beside it, 20 x 10 in all.
  Surface s = grid_surface(1, 10, 0.3, 1, 0);
  const Surface wide = grid_surface(20, 10, 1, 1, 0);
  const int base = static_cast<int>(s.nodes.size());
  for (const Vec3& p : wide.nodes) s.nodes.push_back(p + Vec3(0.3, 0, 0));
  for (const auto& t : wide.triangles) s.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  s.face_ids.resize(s.triangles.size(), 2);
  // The strip's right side and the wide face's left side: one node each.
  for (auto& t : s.triangles)
    for (int& v : t)
      if (v >= base && std::abs(s.nodes[v].x() - 0.3) < 1e-12) v = (v - base) / 21 * 2 + 1;
  const InputFeatures f = find_input_features(s, 30);
  ReferenceOptions o;
  o.global_size = 8;
  const ReferenceSizes sizes = reference_sizes(s, f, o);
  EXPECT_NEAR(sizes.proximity[5 * 2], 0.3, 1e-12);      // (0, 5) across the strip
  EXPECT_GE(sizes.proximity[base + 5 * 21 + 20], 20 - 1e-9);  // (20.3, 5): the wide face's far side
  // (10.3, 5) is 10 from the strip: 0.3 + ln(1.4)·10, within the rounding of
  // the nearest source.
  const double graded = sizes.graded[base + 5 * 21 + 10];
  EXPECT_NEAR(graded, 0.3 + std::log(1.4) * 10, 1e-9);
}

TEST(BenchMeasure, ReportReadsMshFilesAndCountsQuads) {
  const std::string dir = ::testing::TempDir();
  const std::string input = dir + "/bench_measure_square.msh", mesh = dir + "/bench_measure_quads.msh";
  {
    std::ofstream in(input);
    in << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n"
          "0 0 0\n2 0 0\n2 2 0\n0 2 0\n$EndNodes\n$Elements\n1 2 1 2\n2 1 2 2\n1 1 2 3\n2 1 3 4\n$EndElements\n";
    std::ofstream out(mesh);
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 9 1 9\n2 1 0 9\n1\n2\n3\n4\n5\n6\n7\n8\n9\n"
           "0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n0 2 0\n1 2 0\n2 2 0\n$EndNodes\n"
           "$Elements\n1 4 1 4\n2 1 3 4\n1 1 2 5 4\n2 2 3 6 5\n3 4 5 8 7\n4 5 6 9 8\n$EndElements\n";
  }
  ReferenceOptions ro;
  ro.global_size = 1;
  FidelityOptions fo;
  fo.global_size = 1;
  auto report = fidelity_report(input, mesh, ro, fo);
  ASSERT_TRUE(report.ok()) << report.status();
  const auto& m = (*report)["mesh"];
  EXPECT_EQ(m["quads"], 4);
  EXPECT_EQ(m["triangles"], 0);
  EXPECT_EQ(m["missing_corners"], 0);
  EXPECT_EQ(m["nonconforming_edges"], 0);
  EXPECT_DOUBLE_EQ(m["scaled_jacobian"]["min"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(m["surface_mesh_to_input"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(m["far_field"]["share"].get<double>(), 1.0);
  std::remove(input.c_str());
  std::remove(mesh.c_str());
}

}  // namespace
}  // namespace bicameral::bench

// File: transition_rows_test.cpp
// Transition rows beyond R (LocalControl::transition_layers) through the real
// pipeline, about face points of the plate (s_g 8, s_l 0.5, R 5): the rows
// are the chamber's own elements, each row at most beta times as thick as
// the one before, and the zone reaches the last row. Each case prints the
// largest size ratio across the chamber's rim (a chamber element against
// its residual neighbour, sizes as sqrt of area scaled to an edge length).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "tests/core/chamber/chamber_test_support.h"

namespace bicameral {
namespace {

using testing::control;

// Edge length of the regular element of the same area.
double element_size(const FaceMesh& m, std::size_t e, int npe) {
  const Vec3& a = m.nodes[m.elements[npe * e]];
  const Vec3& b = m.nodes[m.elements[npe * e + 1]];
  const Vec3& c = m.nodes[m.elements[npe * e + 2]];
  if (npe == 3) return std::sqrt((b - a).cross(c - a).norm() * 2 / std::sqrt(3.0));
  const Vec3& d = m.nodes[m.elements[npe * e + 3]];
  return std::sqrt(0.5 * (c - a).cross(d - b).norm());
}

// The largest size ratio between a chamber element and a residual element
// sharing an edge with it.
double rim_ratio(const FaceMesh& m) {
  const int npe = m.element_type == ElementType::kQuad ? 4 : 3;
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_edge;
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int k = 0; k < npe; ++k) {
      const int u = m.elements[npe * e + k], v = m.elements[npe * e + (k + 1) % npe];
      by_edge[{std::min(u, v), std::max(u, v)}].push_back(e);
    }
  double worst = 1;
  for (const auto& [edge, es] : by_edge) {
    if (es.size() != 2 || (m.zones[es[0]] == Zone::kChamber) == (m.zones[es[1]] == Zone::kChamber)) continue;
    const double a = element_size(m, es[0], npe), b = element_size(m, es[1], npe);
    worst = std::max(worst, std::max(a / b, b / a));
  }
  return worst;
}

struct QuadStats {
  std::size_t quads = 0;
  double min_sj = 1;
  double share_length = 0;  // sides in [0.8, 1.25] s_l, quads inside R
  double half_width = 0;    // of the box: the largest |dx|, |dy| of a chamber node from the source
};

QuadStats quad_stats(const FaceMesh& f, const Vec3& source, double radius, double target) {
  QuadStats s;
  std::size_t edges = 0, sized = 0;
  for (std::size_t e = 0; e < f.element_count(); ++e) {
    if (f.zones[e] != Zone::kChamber) continue;
    Vec3 centroid = Vec3::Zero();
    for (int k = 0; k < 4; ++k) {
      const Vec3 d = f.nodes[f.elements[4 * e + k]] - source;
      s.half_width = std::max({s.half_width, std::abs(d.x()), std::abs(d.y())});
      centroid += 0.25 * d;
    }
    const bool inside = std::max(std::abs(centroid.x()), std::abs(centroid.y())) < radius;
    const Vec3 n = (f.nodes[f.elements[4 * e + 2]] - f.nodes[f.elements[4 * e]])
                       .cross(f.nodes[f.elements[4 * e + 3]] - f.nodes[f.elements[4 * e + 1]])
                       .normalized();
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = f.nodes[f.elements[4 * e + k]];
      const Vec3 a = f.nodes[f.elements[4 * e + (k + 1) % 4]] - p, b = f.nodes[f.elements[4 * e + (k + 3) % 4]] - p;
      s.min_sj = std::min(s.min_sj, a.cross(b).dot(n) / (a.norm() * b.norm()));
      const double l = a.norm() / target;
      if (inside) ++edges, sized += l >= 0.8 && l <= 1.25;
    }
    ++s.quads;
  }
  if (edges > 0) s.share_length = static_cast<double>(sized) / edges;
  return s;
}

// A square box of 10 rings (cells of 1, split 2 x 2) gets one ring of cells
// per row: the first as thick as the law asks at R (a cell of 2 s_l), each
// next at most beta (1.4) times the one before; inside R the box is as it was.
TEST(TransitionRows, QuadBoxWidensByOneRingOfCellsPerRow) {
  const Vec3 source(50, 50, 0);
  std::vector<double> half_widths;
  for (int rows : {0, 1, 2}) {
    LocalControl c = control(SourceKind::kFacePoint, source, 0.5, 5);
    c.transition_layers = rows;
    auto m = testing::run(testing::sample("plate.msh"), 8.0, {c}, ElementType::kQuad);
    ASSERT_EQ(m.faces.size(), 1u);
    const FaceMesh& f = m.faces[0].mesh;
    EXPECT_EQ(m.faces[0].quality.triangles, 0u);
    EXPECT_EQ(m.faces[0].quality.inverted, 0u);
    EXPECT_GE(m.faces[0].quality.quad.scaled_jacobian.min, 0.75);
    const QuadStats s = quad_stats(f, source, c.radius, 0.5);
    const double ratio = rim_ratio(f);
    std::printf("[transition rows] quads, %d rows: %zu chamber quads, SJ min %.3f, sides in [0.8, 1.25] s_l inside R "
                "%.3f, box half-width %.3f, rim ratio %.3f; face SJ min %.3f\n",
                rows, s.quads, s.min_sj, s.share_length, s.half_width, ratio,
                m.faces[0].quality.quad.scaled_jacobian.min);
    const std::size_t side = 20 + 4 * rows;  // quads across the box
    EXPECT_EQ(s.quads, side * side) << rows;
    EXPECT_GE(s.min_sj, 0.99) << rows;
    EXPECT_EQ(s.share_length, 1.0) << rows;
    half_widths.push_back(s.half_width);
  }
  ASSERT_EQ(half_widths.size(), 3u);
  EXPECT_NEAR(half_widths[0], 5.0, 1e-9);
  const double first = half_widths[1] - half_widths[0], second = half_widths[2] - half_widths[1];
  EXPECT_NEAR(first, 1.0, 1e-6);  // 2 s_l: the law is s_l at R
  EXPECT_GE(second, first - 1e-9);
  EXPECT_LE(second, 1.4 * first + 1e-9);
}

// Triangles: an even lattice and Fibonacci layers (rows of their own
// spacing) keep their near-ideal share with the rows, and the zone reaches
// past R by the rows' thickness.
TEST(TransitionRows, TriangleChambersKeepTheirShareAndReachPastR) {
  for (bool fibonacci : {false, true}) {
    for (int rows : {0, 1, 2}) {
      LocalControl c = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, fibonacci ? 10 : 5);
      if (fibonacci) c.layer_function = LayerFunction::kFibonacci, c.layer_count = 6;
      c.transition_layers = rows;
      auto m = testing::run(testing::sample("plate.msh"), 8.0, {c});
      ASSERT_EQ(m.faces.size(), 1u);
      const FaceMesh& f = m.faces[0].mesh;
      EXPECT_EQ(m.faces[0].quality.inverted, 0u);
      const auto s = testing::chamber_stats(f, {50, 50, 0}, [](const Vec3&) { return 0.5; });
      const double ratio = rim_ratio(f);
      std::printf("[transition rows] triangles, %s, %d rows: %s, rim ratio %.3f\n",
                  fibonacci ? "fibonacci:6 R 10" : "lattice R 5", rows, testing::describe(s).c_str(), ratio);
      EXPECT_GE(s.share_50, 0.95) << rows;
      if (rows > 0) {
        EXPECT_GT(s.reach, c.radius + 0.5 * rows * 0.5) << rows;
      }
      testing::maybe_write_svg(f, std::string("transition_tri_") + (fibonacci ? "fib_" : "lattice_") +
                                      std::to_string(rows), {36, 36}, {64, 64});
    }
  }
}

// About a boundary source in a triangle face the rows' sides are the
// boundary's next nodes beyond R (the edge law's spacing, graded by beta):
// the lattice at an edge point stays all equilateral, Fibonacci layers keep
// their share, and each row adds elements and reach.
TEST(TransitionRows, BoundarySourcesInTriangleFacesTakeTheBoundarysNextNodes) {
  struct Case {
    const char* name;
    LocalControl control;
    double share;
  };
  LocalControl lattice = control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 5);
  LocalControl fibonacci = control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 10);
  fibonacci.layer_function = LayerFunction::kFibonacci, fibonacci.layer_count = 6;
  LocalControl corner = control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5);
  for (const Case& k : {Case{"lattice at an edge point", lattice, 1.0}, Case{"fibonacci:6 at an edge point", fibonacci, 0.95},
                        Case{"lattice at a 90-degree corner", corner, 0.95}}) {
    std::size_t elements = 0;
    double reach = 0;
    for (int rows : {0, 1, 2}) {
      LocalControl c = k.control;
      c.transition_layers = rows;
      auto m = testing::run(testing::sample("plate.msh"), 8.0, {c});
      ASSERT_EQ(m.faces.size(), 1u);
      const FaceMesh& f = m.faces[0].mesh;
      EXPECT_EQ(m.faces[0].quality.inverted, 0u);
      const auto s = testing::chamber_stats(f, c.location, [](const Vec3&) { return 0.5; });
      std::printf("[transition rows] triangles, %s, %d rows: %s, rim ratio %.3f, face min angle %.2f\n", k.name, rows,
                  testing::describe(s).c_str(), rim_ratio(f), m.faces[0].quality.triangle.min_angle_deg.min);
      EXPECT_GE(s.share_50, k.share) << k.name << ", " << rows << " rows";
      if (rows > 0) {
        EXPECT_GT(s.elements, elements) << k.name << ", " << rows << " rows";
        EXPECT_GT(s.reach, reach + 0.4) << k.name << ", " << rows << " rows";
      }
      elements = s.elements, reach = s.reach;
    }
  }
}

// Not built: rows about vertex and edge sources in quad faces (a row of
// cells spans two boundary nodes, graded beta^2), and about graded quad
// chambers (polar rings).
TEST(TransitionRows, QuadBoundarySourcesAndGradedQuadsAreUnimplementedNamingTheField) {
  SizingRequest sizing;
  sizing.global_size = 8;
  sizing.element_type = ElementType::kQuad;
  LocalControl edge = control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 5);
  edge.transition_layers = 1;
  LocalControl graded = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 10);
  graded.layer_function = LayerFunction::kFibonacci;
  graded.transition_layers = 1;
  for (const LocalControl& c : {edge, graded}) {
    sizing.local_controls = {c};
    auto p = prepare_surface(testing::sample("plate.msh"), sizing, {}, PipelineLimits{});
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.status().code(), absl::StatusCode::kUnimplemented);
    EXPECT_NE(p.status().message().find("sizing.local_controls[0].transition_layers"), std::string::npos)
        << p.status();
  }
}

}  // namespace
}  // namespace bicameral

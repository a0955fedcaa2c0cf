// Layered chambers about vertex and edge sources (the paper's "fourth
// control option" at corners and weld lines): the boundary stage spaces the
// edges at the source by the layer law, so the chamber's fronts meet the
// boundary at its nodes, and the chamber keeps its targets.
#include <gtest/gtest.h>

#include "core/sizing/chamber_size_field.h"
#include "tests/core/chamber/chamber_test_support.h"

namespace bicameral {
namespace {

using testing::chamber_stats;
using testing::control;
using testing::describe;

const Surface& plate() {
  static const Surface s = testing::sample("plate.msh");
  return s;
}

LocalControl layered(SourceKind kind, Vec3 at, LayerFunction f, int count = 0) {
  LocalControl c = control(kind, at, 0.5, 10);
  c.layer_function = f;
  c.layer_count = count;
  return c;
}

// The boundary nodes of the face within R of the source along the x axis
// (the plate's edge y = 0), as distances from the source, sorted.
std::vector<double> edge_node_distances(const FaceMesh& m, const Vec3& source, double radius) {
  std::vector<double> d;
  for (const Vec3& p : m.nodes)
    if (std::abs(p.y()) < 1e-12 && std::abs(p.x() - source.x()) <= radius * (1 + 1e-9) &&
        std::abs(p.x() - source.x()) > 0)
      d.push_back(std::abs(p.x() - source.x()));
  std::sort(d.begin(), d.end());
  d.erase(std::unique(d.begin(), d.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), d.end());
  return d;
}

TEST(LayeredBoundaryChambers, TheEdgesAtTheSourceCarryTheFronts) {
  for (SourceKind kind : {SourceKind::kFaceVertex, SourceKind::kEdgePoint}) {
    const Vec3 at = kind == SourceKind::kFaceVertex ? Vec3(100, 0, 0) : Vec3(50, 0, 0);
    const LocalControl c = layered(kind, at, LayerFunction::kFibonacci, 6);
    auto m = testing::run(plate(), 8, {c});
    ASSERT_EQ(m.faces.size(), 1u);
    auto layers = control_layers(c, ElementType::kTriangle);
    ASSERT_TRUE(layers.ok());
    const ChamberFronts fronts = chamber_fronts(*layers, false);
    // Fibonacci: a core of two fronts inside r_1 = 0.5, then steps of about 1.3.
    EXPECT_NEAR(fronts.radii[0], 0.25, 1e-12);
    EXPECT_NEAR(fronts.radii[1], 0.5, 1e-12);
    EXPECT_NEAR(fronts.radii.back(), 10, 1e-12);
    const std::vector<double> d = edge_node_distances(m.faces[0].mesh, at, 10);
    ASSERT_EQ(d.size(), fronts.radii.size());
    for (std::size_t k = 0; k < d.size(); ++k) EXPECT_NEAR(d[k], fronts.radii[k], 1e-9) << k;
    // Every layer radius is a front (eq. 8's ring thicknesses).
    for (double r : layers->radii)
      EXPECT_TRUE(std::any_of(d.begin(), d.end(), [&](double x) { return std::abs(x - r) < 1e-9; })) << r;
  }
}

TEST(LayeredBoundaryChambers, FibonacciAtACornerAndAnEdgePointAreStaggeredRays) {
  struct Expect {
    SourceKind kind;
    Vec3 at;
    double share;
  };
  // The 90° corner's fan at the source is one 45-45-90 triangle (two of
  // 45-67.5-67.5 made it 94.6 %, worst 39.8 degrees).
  for (const Expect& e : {Expect{SourceKind::kEdgePoint, {50, 0, 0}, 0.98}, Expect{SourceKind::kFaceVertex, {100, 0, 0}, 0.95}}) {
    const LocalControl c = layered(e.kind, e.at, LayerFunction::kFibonacci, 6);
    auto m = testing::run(plate(), 8, {c});
    ASSERT_EQ(m.faces.size(), 1u);
    testing::expect_valid_face(*m.prepared, m.faces[0]);
    const auto s = chamber_stats(m.faces[0].mesh, e.at, [](const Vec3&) { return 1.0; });
    std::printf("[layered] fibonacci %s: %s\n", e.kind == SourceKind::kEdgePoint ? "edge" : "corner",
                describe(s).c_str());
    EXPECT_GE(s.share_50, e.share);
    EXPECT_GE(s.min_angle, 42.0);
    EXPECT_GE(s.reach, 9.0);
    EXPECT_LE(s.reach, 12.0);  // a triangle centred inside R reaches one step past it
  }
}

TEST(LayeredBoundaryChambers, ShapedFunctionsAtAnEdgePointKeepTheirTargets) {
  for (LayerFunction f : {LayerFunction::kRamp, LayerFunction::kSinusoidal, LayerFunction::kParabolic}) {
    const Vec3 at(50, 0, 0);
    auto m = testing::run(plate(), 8, {layered(SourceKind::kEdgePoint, at, f)});
    ASSERT_EQ(m.faces.size(), 1u);
    testing::expect_valid_face(*m.prepared, m.faces[0]);
    const auto s = chamber_stats(m.faces[0].mesh, at, [](const Vec3&) { return 1.0; });
    std::printf("[layered] function %d at an edge point: %s\n", static_cast<int>(f), describe(s).c_str());
    EXPECT_GE(s.share_50, 0.9);
    EXPECT_GE(s.min_angle, 35.0);
  }
}

TEST(LayeredBoundaryChambers, ConstantLayersAtAnEdgePointAreALattice) {
  // constant:3 over R 6: the edge carries fronts 2, 4, 6 and the chamber is
  // the 60-degree lattice on them (90 % near-ideal, worst 39 degrees, while
  // the edge carried staggered fronts 1, 2, 3.03, 4, 6).
  const Vec3 at(50, 0, 0);
  LocalControl c = control(SourceKind::kEdgePoint, at, 0.5, 6);
  c.layer_count = 3;
  auto m = testing::run(plate(), 8, {c});
  ASSERT_EQ(m.faces.size(), 1u);
  testing::expect_valid_face(*m.prepared, m.faces[0]);
  const std::vector<double> d = edge_node_distances(m.faces[0].mesh, at, 6);
  ASSERT_EQ(d.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d[k], 2.0 * (k + 1), 1e-9) << k;
  const auto s = chamber_stats(m.faces[0].mesh, at, [](const Vec3&) { return 1.0; });
  std::printf("[layered] constant:3 at an edge point: %s\n", describe(s).c_str());
  EXPECT_GE(s.elements, 20u);
  EXPECT_GE(s.share_50, 0.95);
  EXPECT_GE(s.min_angle, 50.0);
}

TEST(LayeredBoundaryChambers, TwoShapedLayersAtAnEdgePointAreRowsOfFairTriangles) {
  // s_l 1 over R 4: ramp, sinusoidal and parabolic are two layers 1 and 3
  // thick. One row each left a chamber of two 45-degree triangles; the
  // second layer is now split into staggered rows.
  for (LayerFunction f : {LayerFunction::kRamp, LayerFunction::kSinusoidal, LayerFunction::kParabolic}) {
    const Vec3 at(50, 0, 0);
    LocalControl c = control(SourceKind::kEdgePoint, at, 1, 4);
    c.layer_function = f;
    auto m = testing::run(plate(), 8, {c});
    ASSERT_EQ(m.faces.size(), 1u);
    testing::expect_valid_face(*m.prepared, m.faces[0]);
    const auto s = chamber_stats(m.faces[0].mesh, at, [](const Vec3&) { return 1.0; });
    std::printf("[layered] two layers of function %d at an edge point: %s\n", static_cast<int>(f), describe(s).c_str());
    EXPECT_GE(s.elements, 40u);
    EXPECT_GE(s.share_50, 0.95);
    EXPECT_GE(s.reach, 3.5);
  }
}

}  // namespace
}  // namespace bicameral

// File: mesh_planar_domain_robustness_test.cpp
// The front mesher on awkward inputs: random star-shaped loops with holes,
// coordinates far from the origin or tiny, sizes far larger or smaller than
// the features, near-collinear boundary nodes. Every result must be valid.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/front/mesh_planar_domain.h"
#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

using testing::check_mesh;

void expect_valid(const PlanarDomain& d, const SizeField2& h, const char* what) {
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, FrontOptions{});
  ASSERT_TRUE(m.ok()) << what << ": " << m.status();
  EXPECT_EQ(check_mesh(*m, d), "") << what;
}

TEST(MeshPlanarDomainRobustness, RandomStarShapedLoopsWithHoles) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int seed = 0; seed < 25; ++seed) {
    PlanarDomain d;
    const int n = 8 + static_cast<int>(u(rng) * 60);
    std::vector<int> outer;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * testing::kPi * (k + 0.3 * u(rng)) / n;
      const double r = 40 + 20 * u(rng);
      outer.push_back(static_cast<int>(d.points.size()));
      d.points.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    d.loops.push_back(outer);
    testing::add_circle_loop(&d, {3 * u(rng), 3 * u(rng)}, 5 + 10 * u(rng), 6 + static_cast<int>(20 * u(rng)), true);
    UniformSizeField2 h(1.0 + 6 * u(rng));
    expect_valid(d, h, "random star");
  }
}

TEST(MeshPlanarDomainRobustness, FarFromTheOrigin) {
  UniformSizeField2 h(1.0);
  PlanarDomain d = testing::square_with_hole(20, 5, h);
  for (Vec2& p : d.points) p += Vec2(1e7 + 0.125, -3e7);
  expect_valid(d, h, "offset 1e7");
}

TEST(MeshPlanarDomainRobustness, TinyScale) {
  UniformSizeField2 h(1e-7);
  UniformSizeField2 h_boundary(1e-7);
  PlanarDomain d = testing::l_shape(1e-5, h_boundary);
  expect_valid(d, h, "tiny L");
}

TEST(MeshPlanarDomainRobustness, SizeMuchLargerThanTheDomain) {
  PlanarDomain d;
  d.points = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  d.loops = {{0, 1, 2, 3}};
  UniformSizeField2 h(1000.0);
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, FrontOptions{});
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(check_mesh(*m, d), "");
  EXPECT_EQ(m->triangles.size(), 2u);
}

TEST(MeshPlanarDomainRobustness, SizeMuchSmallerThanTheBoundarySpacing) {
  // Boundary nodes every 10, size 1: the front must still close, with small
  // triangles inside and long boundary edges kept.
  UniformSizeField2 coarse(10.0), fine(1.0);
  expect_valid(testing::square_domain(50, coarse), fine, "coarse boundary, fine size");
}

TEST(MeshPlanarDomainRobustness, ThinStrip) {
  PlanarDomain d;
  UniformSizeField2 h(2.0);
  testing::add_polygon_loop(&d, {{0, 0}, {100, 0}, {100, 0.5}, {0, 0.5}}, h);
  expect_valid(d, h, "thin strip");
}

TEST(MeshPlanarDomainRobustness, NearlyCollinearBoundaryNodes) {
  // Nodes along y = x/3 wobbling by 1e-13: nearly degenerate turns.
  PlanarDomain d;
  std::vector<int> loop;
  for (int k = 0; k <= 50; ++k) {
    loop.push_back(static_cast<int>(d.points.size()));
    d.points.emplace_back(2.0 * k, 2.0 * k / 3 + ((k % 2) ? 1e-13 : -1e-13));
  }
  loop.push_back(static_cast<int>(d.points.size()));
  d.points.emplace_back(0, 30);
  d.loops.push_back(loop);
  UniformSizeField2 h(2.0);
  expect_valid(d, h, "near collinear");
}

TEST(MeshPlanarDomainRobustness, ManySmallHoles) {
  UniformSizeField2 h(1.5);
  PlanarDomain d = testing::square_domain(60, h);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) testing::add_circle_loop(&d, {6.0 + 12 * i, 6.0 + 12 * j}, 2.0 + 0.5 * ((i + j) % 3), 9, true);
  expect_valid(d, h, "many holes");
}

}  // namespace
}  // namespace bicameral

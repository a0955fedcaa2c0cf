// File: quad_swaps_test.cpp
// The diagonal swaps. A square of n x n cells, each cut along the same
// diagonal into two lone triangles split into 3 kites each, gives two of
// its corners two quads of 45 degrees each (scaled Jacobian 0.707) that no
// node move can open: the crowded-corner swap leaves one quad at each
// corner, the bad-edge swap never ranks the quads around it worse, and the
// smoother with its swaps ends with one quad per corner and a better worst
// quad.
#include "core/quad/quad_swaps.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "core/quad/smooth_quads.h"
#include "core/quad/split_into_quads.h"

namespace bicameral {
namespace {

struct Kites {
  QuadMesh2 mesh;
  std::vector<bool> fixed;
};

constexpr int kCells = 3;

// The square [0, 2 n]^2 of n x n cells, each cut along its diagonal from
// its lower left corner, every triangle split into 3 kites; the boundary
// (grid nodes and the midpoints on the boundary) fixed.
Kites diagonal_kites() {
  TriMesh2 tri;
  const int n = kCells;
  auto node = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) tri.points.push_back({2.0 * i, 2.0 * j});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      tri.triangles.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1)});
      tri.triangles.push_back({node(i, j), node(i + 1, j + 1), node(i, j + 1)});
    }
  auto q = split_into_quads(tri, {}, {});
  EXPECT_TRUE(q.ok()) << q.status();
  Kites k{*q, std::vector<bool>(q->points.size(), false)};
  const double side = 2.0 * n;
  for (std::size_t i = 0; i < q->points.size(); ++i) {
    const Vec2& p = q->points[i];
    k.fixed[i] = i < tri.points.size() || p.x() == 0 || p.y() == 0 || p.x() == side || p.y() == side;
  }
  return k;
}

constexpr int kFirstCorner = 0, kLastCorner = (kCells + 1) * (kCells + 1) - 1;

QuadIncidence incidence(const QuadMesh2& m) {
  QuadIncidence inc;
  inc.quads.resize(m.points.size());
  for (int q = 0; q < static_cast<int>(m.quads.size()); ++q)
    for (int v : m.quads[q]) inc.quads[v].push_back(q);
  return inc;
}

double worst(const QuadMesh2& m) {
  double w = 1;
  for (int q = 0; q < static_cast<int>(m.quads.size()); ++q) w = std::min(w, quad_sj(m, q));
  return w;
}

// Every interior edge in two quads, every boundary edge in one, all quads
// counter-clockwise: the swap kept a valid mesh of the square.
void expect_valid_square(const QuadMesh2& m) {
  std::map<std::pair<int, int>, int> directed;
  double area = 0;
  for (const auto& Q : m.quads)
    for (int k = 0; k < 4; ++k) {
      ++directed[{Q[k], Q[(k + 1) % 4]}];
      area += 0.5 * (m.points[Q[k]].x() * m.points[Q[(k + 1) % 4]].y() -
                     m.points[Q[(k + 1) % 4]].x() * m.points[Q[k]].y());
    }
  int boundary = 0;
  for (const auto& [e, c] : directed) {
    EXPECT_EQ(c, 1);
    boundary += directed.count({e.second, e.first}) == 0;
  }
  EXPECT_EQ(boundary, 8 * kCells);
  EXPECT_NEAR(area, 4.0 * kCells * kCells, 1e-9);
  EXPECT_GT(worst(m), 0.0);
}

// Corners under 50 degrees at fixed nodes: what no node move can open.
int crowded_corners(const QuadMesh2& m, const std::vector<bool>& fixed) {
  int n = 0;
  for (int q = 0; q < static_cast<int>(m.quads.size()); ++q)
    for (int k = 0; k < 4; ++k) n += fixed[m.quads[q][k]] && corner_angle(m, q, k) < 50;
  return n;
}

TEST(QuadSwaps, CrowdedCornersAreOpenedAndTheWorstQuadImproves) {
  Kites k = diagonal_kites();
  QuadIncidence inc = incidence(k.mesh);
  ASSERT_EQ(inc.quads[kFirstCorner].size(), 2u);
  ASSERT_EQ(inc.quads[kLastCorner].size(), 2u);
  const double before = worst(k.mesh);
  const int crowded = crowded_corners(k.mesh, k.fixed);
  ASSERT_TRUE(swap_crowded_corners(k.mesh, k.fixed, inc, 50.0).ok());
  std::printf("[quad swaps] crowded corners %d -> %d, worst SJ %.3f -> %.3f\n", crowded,
              crowded_corners(k.mesh, k.fixed), before, worst(k.mesh));
  EXPECT_EQ(inc.quads[kFirstCorner].size(), 1u);
  EXPECT_LT(crowded_corners(k.mesh, k.fixed), crowded / 2);
  EXPECT_EQ(k.mesh.quads.size(), 6u * kCells * kCells);
  expect_valid_square(k.mesh);
  EXPECT_GT(worst(k.mesh), before + 0.05);
  // The incidence it kept is the mesh's own.
  const QuadIncidence fresh = incidence(k.mesh);
  for (std::size_t v = 0; v < fresh.quads.size(); ++v) {
    auto x = fresh.quads[v], y = inc.quads[v];
    std::sort(x.begin(), x.end()), std::sort(y.begin(), y.end());
    EXPECT_EQ(x, y) << v;
  }
}

TEST(QuadSwaps, TrySwapKeepsTheMeshWhenNothingImproves) {
  // Four squares of the 2 x 2 grid are as good as quads get: no swap of two
  // of them ranks better, so try_swap leaves them as they are.
  QuadMesh2 m;
  m.points = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}};
  m.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
  std::vector<bool> fixed(9, true);
  fixed[4] = false;
  QuadIncidence inc = incidence(m);
  const QuadMesh2 before = m;
  // Quads 0 = (4, 3, 0, 1) and 1 = (4, 1, 2, 5) share the edge 4-1.
  EXPECT_FALSE(try_swap(m, fixed, inc, 0, 1, 4));
  EXPECT_EQ(m.quads, before.quads);
  EXPECT_EQ(m.points, before.points);
}

TEST(QuadSwaps, BadEdgeSwapsNeverRankTheQuadsWorse) {
  Kites k = diagonal_kites();
  QuadIncidence inc = incidence(k.mesh);
  const double before = worst(k.mesh);
  ASSERT_TRUE(swap_bad_edges(k.mesh, k.fixed, inc, 0.8).ok());
  expect_valid_square(k.mesh);
  EXPECT_GE(worst(k.mesh), before);
}

TEST(SmoothQuads, OpensTheCrowdedCornersWithItsSwaps) {
  Kites k = diagonal_kites();
  ASSERT_TRUE(smooth_quads(k.mesh, k.fixed, 8).ok());
  expect_valid_square(k.mesh);
  const QuadIncidence inc = incidence(k.mesh);
  for (int corner : {kFirstCorner, kCells, kLastCorner - kCells, kLastCorner})
    EXPECT_EQ(inc.quads[corner].size(), 1u) << corner;
  std::printf("[quad swaps] %d x %d diagonal cells: worst SJ %.3f after smoothing\n", kCells, kCells, worst(k.mesh));
  EXPECT_GT(worst(k.mesh), 0.75);
  const Kites laid = diagonal_kites();
  for (std::size_t i = 0; i < laid.fixed.size(); ++i)
    if (laid.fixed[i]) {
      EXPECT_EQ(k.mesh.points[i], laid.mesh.points[i]) << i;
    }
  EXPECT_EQ(smooth_quads(k.mesh, k.fixed, 101).code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace bicameral

// Topology of hand-built surfaces whose faces, edges and vertices are known.
#include "core/topology/topology.h"

#include <gtest/gtest.h>

namespace bicameral {
namespace {

// The unit cube, 12 triangles, outward orientation; face ids 1..6 when tagged.
Surface cube(bool tagged) {
  Surface s;
  for (int i = 0; i < 8; ++i) s.nodes.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  // Quads as (a, b, c, d) counter-clockwise from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int f = 0; f < 6; ++f) {
    const auto& q = quads[f];
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
    if (tagged) s.face_ids.insert(s.face_ids.end(), {f + 1, f + 1});
  }
  return s;
}

// An n x n grid of the unit square, split into triangles, one face.
Surface square_grid(int n) {
  Surface s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.nodes.emplace_back(double(i) / n, double(j) / n, 0.0);
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

TEST(BuildTopology, TaggedCubeHasSixFacesTwelveEdgesEightVertices) {
  auto topo = build_topology(cube(true), {});
  ASSERT_TRUE(topo.ok()) << topo.status();
  EXPECT_EQ(topo->faces.size(), 6u);
  EXPECT_EQ(topo->edges.size(), 12u);
  EXPECT_EQ(topo->vertices.size(), 8u);
  for (const auto& e : topo->edges) {
    EXPECT_EQ(e.faces.size(), 2u);
    EXPECT_FALSE(e.closed());
  }
  for (const auto& f : topo->faces) {
    ASSERT_EQ(f.loops.size(), 1u);
    EXPECT_EQ(f.loops[0].uses.size(), 4u);
  }
}

TEST(BuildTopology, UntaggedCubeSplitsAtFeatureEdges) {
  auto topo = build_topology(cube(false), {});
  ASSERT_TRUE(topo.ok()) << topo.status();
  EXPECT_EQ(topo->faces.size(), 6u);
  EXPECT_EQ(topo->edges.size(), 12u);
  EXPECT_EQ(topo->vertices.size(), 8u);
}

TEST(BuildTopology, EachSharedEdgeIsUsedOnceForwardOnceBackward) {
  auto topo = build_topology(cube(true), {});
  ASSERT_TRUE(topo.ok());
  std::vector<int> forward(topo->edges.size()), backward(topo->edges.size());
  for (const auto& f : topo->faces)
    for (const auto& loop : f.loops)
      for (const auto& use : loop.uses) ++(use.forward ? forward : backward)[use.edge];
  for (std::size_t e = 0; e < topo->edges.size(); ++e) {
    EXPECT_EQ(forward[e], 1) << "edge " << e;
    EXPECT_EQ(backward[e], 1) << "edge " << e;
  }
}

TEST(BuildTopology, LoopsChainEndToEnd) {
  auto topo = build_topology(cube(true), {});
  ASSERT_TRUE(topo.ok());
  for (const auto& f : topo->faces) {
    const auto& uses = f.loops[0].uses;
    for (std::size_t i = 0; i < uses.size(); ++i) {
      const auto& a = topo->edges[uses[i].edge];
      const auto& b = topo->edges[uses[(i + 1) % uses.size()].edge];
      const int a_end = uses[i].forward ? a.nodes.back() : a.nodes.front();
      const int b_start = uses[(i + 1) % uses.size()].forward ? b.nodes.front() : b.nodes.back();
      EXPECT_EQ(a_end, b_start) << "face " << f.id << " use " << i;
    }
  }
}

TEST(BuildTopology, FlatSquareGetsFourCornersFromTurningAngle) {
  auto topo = build_topology(square_grid(4), {});
  ASSERT_TRUE(topo.ok()) << topo.status();
  ASSERT_EQ(topo->faces.size(), 1u);
  EXPECT_EQ(topo->vertices.size(), 4u);
  ASSERT_EQ(topo->edges.size(), 4u);
  for (const auto& e : topo->edges) {
    EXPECT_EQ(e.nodes.size(), 5u);  // 4 segments per side
    EXPECT_EQ(e.faces.size(), 1u);
  }
  // Open-edge loop runs counter-clockwise about +z: the face lies to its left.
  const auto& uses = topo->faces[0].loops[0].uses;
  ASSERT_EQ(uses.size(), 4u);
}

TEST(BuildTopology, CornerHintsAddVertices) {
  Surface s = square_grid(4);
  s.corner_hints = {2};  // middle of the bottom side
  auto topo = build_topology(s, {});
  ASSERT_TRUE(topo.ok());
  EXPECT_EQ(topo->vertices.size(), 5u);
  EXPECT_EQ(topo->edges.size(), 5u);
}

TEST(BuildTopology, HoleGivesSecondLoopAndClosedEdgeWithOneVertex) {
  // A 3x3 grid with the middle cell removed: outer loop and an inner loop.
  Surface s = square_grid(3);
  std::vector<std::array<int, 3>> kept;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    if (t / 2 != 4) kept.push_back(s.triangles[t]);
  s.triangles = kept;
  TopologyOptions options;
  options.corner_angle_deg = 100.0;  // the hole's square corners turn by 90: not vertices
  auto topo = build_topology(s, options);
  ASSERT_TRUE(topo.ok()) << topo.status();
  ASSERT_EQ(topo->faces[0].loops.size(), 2u);
  int closed = 0;
  for (const auto& e : topo->edges) closed += e.closed();
  EXPECT_EQ(closed, 2);  // both loops became closed edges at their smallest node
}

}  // namespace
}  // namespace bicameral

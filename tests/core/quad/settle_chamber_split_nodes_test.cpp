// File: settle_chamber_split_nodes_test.cpp
// The split nodes of a polar chamber's kite core settle where more quads
// reach 0.9; a square's stay at the vertex average.
#include "core/quad/settle_chamber_split_nodes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/quad/split_into_quads.h"
#include "core/quality/quad_metrics.h"

namespace bicameral {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The core of a polar quad chamber alone: four kites about S, split into
// 16 quads, the midpoints on its rim fixed. At the vertex averages one quad
// per kite reaches 0.9, settled two (in a whole chamber the rim midpoints
// move with the next ring and three do: quad_chambers_test); the fixed
// nodes stay and nothing falls under 0.5. A square's split nodes (all its
// quads at 1) do not move.
TEST(SettleChamberSplitNodes, KiteCoreGainsAQuadAtPointNinePerKite) {
  TriMesh2 tri;
  tri.points.push_back({0, 0});
  for (int j = 0; j < 8; ++j) {
    const double r = j % 2 ? 0.5 * 1.037 : 0.5, t = j * kPi / 4;
    tri.points.push_back({r * std::cos(t), r * std::sin(t)});
  }
  std::vector<int> partner;
  for (int i = 0; i < 4; ++i) {
    const int a = 1 + 2 * i, tip = 2 + 2 * i, b = 1 + (2 * i + 2) % 8;
    tri.triangles.push_back({0, a, tip});
    tri.triangles.push_back({0, tip, b});
    partner.push_back(2 * i + 1), partner.push_back(2 * i);
  }
  auto q = split_into_quads(tri, partner, {});
  ASSERT_TRUE(q.ok()) << q.status();
  ASSERT_EQ(q->quads.size(), 16u);
  // Movable: the split's nodes off the outer polygon (kite centres, midpoints of S's edges).
  std::vector<bool> movable(q->points.size(), false);
  for (std::size_t i = tri.points.size(); i < q->points.size(); ++i) movable[i] = q->points[i].norm() < 0.4;
  auto good = [&] {
    int n = 0;
    for (const auto& Q : q->quads) n += quad_scaled_jacobian2({q->points[Q[0]], q->points[Q[1]], q->points[Q[2]], q->points[Q[3]]}) >= 0.9;
    return n;
  };
  EXPECT_EQ(good(), 4);
  const std::vector<Vec2> before = q->points;
  ASSERT_TRUE(settle_chamber_split_nodes(*q, movable, 6).ok());
  EXPECT_EQ(good(), 8);
  for (std::size_t i = 0; i < q->points.size(); ++i)
    if (!movable[i]) {
      EXPECT_EQ(q->points[i], before[i]) << i;
    }
  for (const auto& Q : q->quads)
    EXPECT_GT(quad_scaled_jacobian2({q->points[Q[0]], q->points[Q[1]], q->points[Q[2]], q->points[Q[3]]}), 0.5);

  TriMesh2 square;
  square.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  auto sq = split_into_quads(square, {1, 0}, {});
  ASSERT_TRUE(sq.ok());
  const std::vector<Vec2> laid = sq->points;
  ASSERT_TRUE(settle_chamber_split_nodes(*sq, std::vector<bool>(sq->points.size(), true), 6).ok());
  EXPECT_EQ(sq->points, laid);
  // Argument errors.
  EXPECT_EQ(settle_chamber_split_nodes(*sq, std::vector<bool>(sq->points.size(), true), 101).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(settle_chamber_split_nodes(*sq, {true}, 1).code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace bicameral

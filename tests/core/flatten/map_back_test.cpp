// map_back: a planar face mesh on the surface. Nodes with an exact origin
// keep that position, the others go through the chart; shared nodes keep
// their global ids and every other node gets the next id of the face's
// range, in point order; elements, zones and the element type pass through.
#include "core/flatten/map_back.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bicameral {
namespace {

// The plane z = 5, stretched 2x along x, as a chart.
class LiftChart final : public FaceChart {
 public:
  Vec2 to_2d(const Vec3& p) const override { return {p.x() / 2, p.y()}; }
  Vec3 to_3d(const Vec2& q) const override { return {2 * q.x(), q.y(), 5}; }
  Vec3 normal_at(const Vec3&) const override { return Vec3::UnitZ(); }
  double stretch_at(const Vec2&) const override { return 2; }
};

TEST(MapBack, ExactNodesKeepTheirPositionTheOthersGoThroughTheChart) {
  PlanarFaceMesh planar;
  planar.element_type = ElementType::kQuad;
  planar.points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0.5, 0.5), Vec2(2, 2)};
  // Two shared boundary nodes (exact, with ids), a source (exact, no id),
  // a chart node with an origin entry, and two nodes past the origins.
  planar.origins = {{70, true, Vec3(0.1, 0.2, 0.3)},
                    {12, true, Vec3(9, 9, 9)},
                    {-1, false, Vec3(4, 4, 4)},
                    {-1, true, Vec3(-1, -2, -3)}};
  planar.elements = {0, 1, 2, 3, 3, 2, 5, 4};
  planar.zones = {Zone::kChamber, Zone::kResidual};
  const FaceMesh m = map_back(17, planar, LiftChart(), 1000);
  EXPECT_EQ(m.face_id, 17);
  EXPECT_EQ(m.element_type, ElementType::kQuad);
  EXPECT_EQ(m.node_ids, (std::vector<std::int64_t>{70, 12, 1000, 1001, 1002, 1003}));
  ASSERT_EQ(m.nodes.size(), 6u);
  EXPECT_EQ(m.nodes[0], Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(m.nodes[1], Vec3(9, 9, 9));
  EXPECT_EQ(m.nodes[2], Vec3(2, 1, 5));  // not exact: through the chart, its stored point ignored
  EXPECT_EQ(m.nodes[3], Vec3(-1, -2, -3));
  EXPECT_EQ(m.nodes[4], Vec3(1, 0.5, 5));
  EXPECT_EQ(m.nodes[5], Vec3(4, 2, 5));
  EXPECT_EQ(m.elements, planar.elements);
  EXPECT_EQ(m.zones, planar.zones);
  EXPECT_EQ(m.element_count(), 2u);
}

// A boundary node the output moves (onto its curve) takes the chart's nodes
// near it along, by 1 - distance / (the longest edge at the moved node): a
// node 0.01 from it nearly all the way, one farther than that edge not at
// all; nodes beside unmoved exact nodes stay where the chart puts them.
TEST(MapBack, ChartNodesBesideAMovedBoundaryNodeFollowIt) {
  PlanarFaceMesh planar;
  planar.element_type = ElementType::kQuad;
  // A sliver quad 0-1-2-3 with node 3 0.01 from node 0, and a square 1-4-5-2.
  planar.points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0.01, 0), Vec2(2, 0), Vec2(2, 1)};
  const Vec3 move(0, -0.05, 0);
  planar.origins = {{7, true, Vec3(0, -0.05, 5), move}, {8, true, Vec3(2, 0, 5)}};
  planar.elements = {0, 1, 2, 3, 1, 4, 5, 2};
  planar.zones = {Zone::kResidual, Zone::kResidual};
  const FaceMesh m = map_back(1, planar, LiftChart(), 100);
  // The longest edge at node 0 is 0 -> 1, of length 1.
  EXPECT_EQ(m.nodes[0], Vec3(0, -0.05, 5));
  EXPECT_EQ(m.nodes[1], Vec3(2, 0, 5));
  EXPECT_TRUE(m.nodes[3].isApprox(Vec3(0.02, 0, 5) + 0.99 * move, 1e-12)) << m.nodes[3].transpose();
  EXPECT_EQ(m.nodes[2], Vec3(2, 1, 5));  // sqrt(2) from node 0
  EXPECT_EQ(m.nodes[4], Vec3(4, 0, 5));  // beside the unmoved node 1 only
  EXPECT_EQ(m.nodes[5], Vec3(4, 1, 5));
}

TEST(MapBack, WithoutOriginsEveryNodeIsNewFromTheFirstId) {
  PlanarFaceMesh planar;
  planar.points = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  planar.elements = {0, 1, 2};
  planar.zones = {Zone::kResidual};
  const std::int64_t first = std::int64_t{3} << 40;
  const FaceMesh m = map_back(2, planar, LiftChart(), first);
  EXPECT_EQ(m.element_type, ElementType::kTriangle);
  EXPECT_EQ(m.node_ids, (std::vector<std::int64_t>{first, first + 1, first + 2}));
  EXPECT_EQ(m.nodes[1], Vec3(2, 0, 5));
}

}  // namespace
}  // namespace bicameral

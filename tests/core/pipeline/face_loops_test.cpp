// face_loops, to its contract in face_loops.h: a face's loops in its chart,
// the outer loop (the largest) first and counter-clockwise, holes
// clockwise; loop nodes keep their ids, output 3D points (their curve
// points; the chart takes the points on the input) and input order;
// each face-interior source of this face follows as an embedded node that
// no loop uses (boundary() drops them); Internal for a loop of fewer than 3
// nodes, FailedPrecondition for a loop oriented against the face.
#include "core/pipeline/face_loops.h"

#include <gtest/gtest.h>

namespace bicameral {
namespace {

// The plane z = 0, x and y swapped: a mirror, so that orientation in the
// chart is the chart's, not the input's.
class PlaneChart final : public FaceChart {
 public:
  explicit PlaneChart(bool mirror = false) : mirror_(mirror) {}
  Vec2 to_2d(const Vec3& p) const override { return mirror_ ? Vec2(p.y(), p.x()) : Vec2(p.x(), p.y()); }
  Vec3 to_3d(const Vec2& q) const override { return mirror_ ? Vec3(q.y(), q.x(), 0) : Vec3(q.x(), q.y(), 0); }
  Vec3 normal_at(const Vec3&) const override { return Vec3::UnitZ(); }
  double stretch_at(const Vec2&) const override { return 1; }
  bool planar() const override { return true; }

 private:
  bool mirror_;
};

std::vector<LoopNode> loop(std::initializer_list<Vec2> points, std::int64_t first_id) {
  std::vector<LoopNode> out;
  // The curve point lifted off the plane, so that the test tells which one
  // the chart takes.
  for (const Vec2& p : points) out.push_back({first_id++, Vec3(p.x(), p.y(), 0), Vec3(p.x(), p.y(), 0.5)});
  return out;
}

double area(const PlanarDomain& d, const std::vector<int>& l) {
  double twice = 0;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const Vec2 &p = d.points[l[i]], &q = d.points[l[(i + 1) % l.size()]];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

const std::vector<LoopNode> kOuter = loop({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 100);  // counter-clockwise
const std::vector<LoopNode> kHole = loop({{4, 4}, {4, 6}, {6, 6}, {6, 4}}, 200);       // clockwise

TopoFace face7() {
  TopoFace f;
  f.id = 7;
  return f;
}

SourcePoint source(SourceKind kind, int face, Vec3 at) {
  SourcePoint s;
  s.kind = kind;
  s.face = face;
  s.position = at;
  return s;
}

TEST(FaceLoops, TheOuterLoopComesFirstCounterClockwiseAndHolesClockwise) {
  // The hole given first: the outer loop is found by its area.
  auto f = face_loops(face7(), 3, PlaneChart(), {kHole, kOuter}, VirtualGeometry{});
  ASSERT_TRUE(f.ok()) << f.status();
  ASSERT_EQ(f->domain.loops.size(), 2u);
  EXPECT_DOUBLE_EQ(area(f->domain, f->domain.loops[0]), 100);
  EXPECT_DOUBLE_EQ(area(f->domain, f->domain.loops[1]), -4);
  // Nodes in input order: the hole's four, then the outer loop's.
  EXPECT_EQ(f->node_ids, (std::vector<std::int64_t>{200, 201, 202, 203, 100, 101, 102, 103}));
  EXPECT_EQ(f->boundary_nodes, 8u);
  ASSERT_EQ(f->points3.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    const LoopNode& expected = i < 4 ? kHole[i] : kOuter[i - 4];
    EXPECT_EQ(f->points3[i], expected.curve_point);
    EXPECT_EQ(f->domain.points[i], Vec2(expected.point.x(), expected.point.y()));
  }
  EXPECT_TRUE(f->embedded_source.empty());
  EXPECT_EQ(f->boundary().points.size(), 8u);
}

TEST(FaceLoops, FacePointSourcesOfThisFaceAreEmbeddedNodes) {
  VirtualGeometry vg;
  vg.sources = {source(SourceKind::kFacePoint, 3, Vec3(2, 2, 0)), source(SourceKind::kFacePoint, 1, Vec3(5, 5, 0)),
                source(SourceKind::kEdgePoint, 3, Vec3(5, 0, 0)), source(SourceKind::kFaceVertex, 3, Vec3(0, 0, 0)),
                source(SourceKind::kFacePoint, 3, Vec3(8, 7, 0))};
  auto f = face_loops(face7(), 3, PlaneChart(), {kOuter, kHole}, vg);
  ASSERT_TRUE(f.ok()) << f.status();
  EXPECT_EQ(f->embedded_source, (std::vector<int>{0, 4}));
  ASSERT_EQ(f->domain.points.size(), 10u);
  EXPECT_EQ(f->domain.points[8], Vec2(2, 2));
  EXPECT_EQ(f->domain.points[9], Vec2(8, 7));
  EXPECT_EQ(f->node_ids.size(), 8u);  // embedded nodes have no boundary id
  for (const auto& l : f->domain.loops)
    for (int v : l) EXPECT_LT(v, 8);
  // The loops alone.
  const PlanarDomain b = f->boundary();
  EXPECT_EQ(b.points.size(), 8u);
  EXPECT_EQ(b.loops, f->domain.loops);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(b.points[i], f->domain.points[i]);
}

TEST(FaceLoops, OrientationIsTheChartsOwn) {
  // In a mirrored chart the input's counter-clockwise outer loop runs
  // clockwise: oriented against the face.
  auto f = face_loops(face7(), 3, PlaneChart(/*mirror=*/true), {kOuter, kHole}, VirtualGeometry{});
  EXPECT_EQ(f.status().code(), absl::StatusCode::kFailedPrecondition) << f.status();
}

TEST(FaceLoops, LoopsOrientedAgainstTheFaceAreFailedPrecondition) {
  std::vector<LoopNode> cw_outer(kOuter.rbegin(), kOuter.rend()), ccw_hole(kHole.rbegin(), kHole.rend());
  EXPECT_EQ(face_loops(face7(), 3, PlaneChart(), {cw_outer, kHole}, VirtualGeometry{}).status().code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(face_loops(face7(), 3, PlaneChart(), {kOuter, ccw_hole}, VirtualGeometry{}).status().code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(face_loops(face7(), 3, PlaneChart(), {cw_outer}, VirtualGeometry{}).status().code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST(FaceLoops, ALoopOfFewerThanThreeNodesIsInternal) {
  const auto two = loop({{4, 4}, {5, 5}}, 300);
  EXPECT_EQ(face_loops(face7(), 3, PlaneChart(), {kOuter, two}, VirtualGeometry{}).status().code(),
            absl::StatusCode::kInternal);
}

}  // namespace
}  // namespace bicameral

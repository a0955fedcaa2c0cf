// Virtual geometry and edge discretization on the sample plates: soft points
// where the paper puts them, node spacing against the analytic law, one
// soft point for overlapping zones, parity, and the error cases.
#include "core/boundary/build_virtual_geometry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "absl/strings/str_format.h"
#include "core/boundary/discretize_boundary.h"
#include "core/boundary/edge_polylines.h"
#include "core/boundary/loop_segments.h"
#include "core/io/read_surface.h"

namespace bicameral {
namespace {

using ::testing::HasSubstr;

struct Sample {
  Surface surface;
  Topology topology;
  std::vector<Polyline3> lines;
};

Sample load(const std::string& name) {
  Sample s;
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/" + name);
  EXPECT_TRUE(surface.ok()) << surface.status();
  s.surface = *surface;
  auto topo = build_topology(s.surface, {});
  EXPECT_TRUE(topo.ok()) << topo.status();
  s.topology = *topo;
  auto lines = edge_polylines(s.surface, s.topology);
  EXPECT_TRUE(lines.ok());
  s.lines = *lines;
  return s;
}

LocalControl control(SourceKind kind, Vec3 at, double size, double radius) {
  LocalControl c;
  c.kind = kind;
  c.location = at;
  c.local_size = size;
  c.radius = radius;
  return c;
}

SizingRequest request(double global, std::vector<LocalControl> controls) {
  SizingRequest r;
  r.global_size = global;
  r.local_controls = std::move(controls);
  return r;
}

// Exactly one soft point lies on the edge y = 0 between x_lo and x_hi: at
// x, shared by two controls' zones.
void expect_one_shared_soft_point(const Sample& s, const SizingRequest& sizing, double x_lo, double x_hi, double x) {
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, sizing);
  ASSERT_TRUE(vg.ok()) << vg.status();
  int found = 0;
  for (const SoftPoint& sp : vg->soft_points) {
    const Vec3 p = s.lines[sp.edge].point_at(sp.arc);
    if (std::abs(p.y()) > 1e-9 || p.x() < x_lo || p.x() > x_hi) continue;
    ++found;
    EXPECT_NEAR(p.x(), x, 1e-9);
    EXPECT_EQ(sp.controls.size(), 2u);
  }
  EXPECT_EQ(found, 1);
}

// Arc position of the corner (100, 0, 0) along edge e: 0 or its length.
bool edge_starts_at(const Sample& s, int e, const Vec3& p) {
  return (s.surface.nodes[s.topology.edges[e].nodes.front()] - p).norm() < 1e-9;
}

// The paper's Fig. 19 case: s_g 8, s_l 0.5 at the corner (100,0,0), R 5.
class Fig19 : public ::testing::Test {
 protected:
  void SetUp() override {
    s_ = load("plate.msh");
    sizing_ = request(8.0, {control(SourceKind::kFaceVertex, corner_, 0.5, 5.0)});
    auto vg = build_virtual_geometry(s_.surface, s_.topology, s_.lines, sizing_);
    ASSERT_TRUE(vg.ok()) << vg.status();
    vg_ = *vg;
    auto d = discretize_boundary(s_.surface, s_.topology, s_.lines, vg_.profiles, {});
    ASSERT_TRUE(d.ok()) << d.status();
    boundary_ = *d;
  }
  const Vec3 corner_{100, 0, 0};
  Sample s_;
  SizingRequest sizing_;
  VirtualGeometry vg_;
  BoundaryDiscretization boundary_;
};

TEST_F(Fig19, SoftPointsAtRadiusOnBothIncidentEdges) {
  ASSERT_EQ(vg_.soft_points.size(), 2u);
  for (const SoftPoint& sp : vg_.soft_points) {
    const double length = s_.lines[sp.edge].length();
    const double from_corner = edge_starts_at(s_, sp.edge, corner_) ? sp.arc : length - sp.arc;
    EXPECT_NEAR(from_corner, 5.0, 1e-9 * length);
    EXPECT_EQ(sp.controls, std::vector<int>{0});
  }
}

TEST_F(Fig19, SpacingFollowsTheLawOnBothIncidentEdges) {
  int incident = 0;
  for (std::size_t e = 0; e < s_.topology.edges.size(); ++e) {
    const EdgeDiscretization& d = boundary_.edges[e];
    const bool from_start = edge_starts_at(s_, static_cast<int>(e), corner_);
    const bool touches = from_start || (s_.surface.nodes[s_.topology.edges[e].nodes.back()] - corner_).norm() < 1e-9;
    if (!touches) {
      EXPECT_EQ(d.arc.size(), 14u);  // 100 / 8 = 12.5 → 13 segments... rounded: 12 or 13
      continue;
    }
    ++incident;
    const double length = d.arc.back();
    double integral = 0;
    for (std::size_t i = 1; i < d.arc.size(); ++i) {
      const double a = from_start ? d.arc[i - 1] : length - d.arc[i];
      const double b = from_start ? d.arc[i] : length - d.arc[i - 1];
      const double spacing = b - a, mid = 0.5 * (a + b);
      const EdgeSizeLaw& law = vg_.laws[0];
      // Away from the soft point (x = 5) and the kinks, within 10% of the law.
      if (std::abs(mid - 5.0) > 1.0) {
        EXPECT_NEAR(spacing / law.size_at(mid), 1.0, 0.10) << "x = " << mid;
      }
      if (b <= 5.0 + 1e-9) {
        EXPECT_NEAR(spacing, 0.5, 0.05) << "x = " << mid;
      }
      if (a >= 27.0) {
        EXPECT_NEAR(spacing, 8.0, 0.8) << "x = " << mid;
      }
      // ∫ 1/h by the midpoint rule on fine pieces.
      for (int k = 0; k < 200; ++k) integral += spacing / 200 / law.size_at(a + (k + 0.5) * spacing / 200);
    }
    // Node count = the rounded integral, per sub-edge (one soft point here).
    EXPECT_NEAR(static_cast<double>(d.arc.size() - 1), integral, 1.0);
    // A node sits exactly on the soft point.
    ASSERT_EQ(d.virtual_vertex_nodes.size(), 1u);
    const double at = d.arc[d.virtual_vertex_nodes[0]];
    EXPECT_NEAR(from_start ? at : length - at, 5.0, 1e-9);
    // The size reaches s_g / 2 at 15 and s_g beyond 15 + 4 / ln(1.4).
    EXPECT_NEAR(vg_.laws[0].size_at(15.0), 4.0, 1e-9);
    EXPECT_NEAR(vg_.laws[0].reaches_global_at(), 15.0 + 4.0 / std::log(1.4), 1e-9);
  }
  EXPECT_EQ(incident, 2);
}

TEST(VirtualGeometry, TwoVertexZonesOverlappingOnAShortEdgeGiveOneSoftPointInTheMiddle) {
  // The plate_hole outer loop: edge from (0,0) to (120,0). Zones of 70 from
  // each end overlap on [50, 70]: one soft point at 60.
  expect_one_shared_soft_point(load("plate_hole.msh"),
                               request(8.0, {control(SourceKind::kFaceVertex, {0, 0, 0}, 1.0, 70.0),
                                             control(SourceKind::kFaceVertex, {120, 0, 0}, 1.0, 70.0)}),
                               0, 120, 60.0);
}

// Random requests (issue 20): a vertex zone of R 1.5 at the end of the
// corpus strip 0.8 wide. The strip's end edge lies in the zone from the
// source, and from its far vertex (0.8 away) the zone reached back 0.7:
// a soft point 0.1 from the source, and 16-degree triangles there. Soft
// points lie only where the zone ends: 0.7 down the strip's far side and
// along the plate's edge beyond it, 1.5 down the near side.
TEST(VirtualGeometry, AZoneReachingAShortEdgeFromBothEndsEndsNowhereOnIt) {
  Sample s = load("cad/narrow_faces.msh");
  SizingRequest sizing = request(3.0, {control(SourceKind::kFaceVertex, {70.3, 30, 0}, 1.5, 1.5)});
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, sizing);
  ASSERT_TRUE(vg.ok()) << vg.status();
  ASSERT_FALSE(vg->soft_points.empty());
  for (const SoftPoint& sp : vg->soft_points) {
    const Vec3 p = s.lines[sp.edge].point_at(sp.arc);
    SCOPED_TRACE(absl::StrFormat("soft point at (%g, %g)", p.x(), p.y()));
    EXPECT_FALSE(std::abs(p.y() - 30) < 1e-9 && p.x() > 70.3 && p.x() < 71.1);
    const double along = std::abs(p.y() - 30) < 1e-9 ? std::abs(p.x() - 70.3) : 0.8 * (p.x() > 70.7) + 30 - p.y();
    EXPECT_NEAR(along, 1.5, 1e-9);
  }
}

// Random requests (issue 20): on the box's vertical edge x = 0, y = 40 an
// edge point at z 1.5316 with R 1.5 ended its zone 0.03 above the corner
// (0, 40, 0): a segment of 0.03 beside ones of 1.5, triangles of 3 degrees.
// A zone ending within half the law's size at R of a vertex or a source
// ends at that node instead: no soft point there.
TEST(VirtualGeometry, AZoneEndingJustShortOfAVertexEndsAtIt) {
  Sample s = load("box.msh");
  SizingRequest sizing = request(1.0, {control(SourceKind::kEdgePoint, {0, 40, 1.5316}, 1.5, 1.5)});
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, sizing);
  ASSERT_TRUE(vg.ok()) << vg.status();
  for (const SoftPoint& sp : vg->soft_points) {
    const double length = s.lines[sp.edge].length();
    EXPECT_GE(std::min(sp.arc, length - sp.arc), 0.75) << "soft point at arc " << sp.arc << " of " << length;
  }
  for (const auto& on_edge : vg->virtual_vertices)
    for (const VirtualVertex& v : on_edge) {
      if (v.kind == VirtualVertex::Kind::kSoftPoint) {
        EXPECT_GT((s.lines[v.edge].point_at(v.arc) - Vec3(0, 40, 0)).norm(), 0.75);
      }
    }
}

// Random requests (issue 20), seed 14 #98: a vertex control's zone ended
// 0.04 before an edge point's zone began on the corpus strip's edge; the
// two soft points made 8-degree triangles. Zone ends of two controls closer
// than half the finer law's size at R are one soft point of both.
TEST(VirtualGeometry, TwoZonesEndingCloseTogetherShareOneSoftPoint) {
  expect_one_shared_soft_point(load("plate.msh"),
                               request(8.0, {control(SourceKind::kFaceVertex, {0, 0, 0}, 4, 10),
                                             control(SourceKind::kEdgePoint, {26.04, 0, 0}, 0.8, 16)}),
                               5, 15, 10.02);
}

TEST(VirtualGeometry, EdgePointSourceIsANodeWithSoftPointsOnBothSides) {
  Sample s = load("plate.msh");
  SizingRequest sizing = request(8.0, {control(SourceKind::kEdgePoint, {40, 0.2, 0}, 0.5, 5.0)});
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, sizing);
  ASSERT_TRUE(vg.ok()) << vg.status();
  ASSERT_EQ(vg->sources.size(), 1u);
  const SourcePoint& src = vg->sources[0];
  EXPECT_NEAR((src.position - Vec3(40, 0, 0)).norm(), 0.0, 1e-9);
  ASSERT_EQ(vg->soft_points.size(), 2u);
  std::vector<double> xs;
  for (const SoftPoint& sp : vg->soft_points) xs.push_back(s.lines[sp.edge].point_at(sp.arc).x());
  std::sort(xs.begin(), xs.end());
  EXPECT_NEAR(xs[0], 35.0, 1e-9);
  EXPECT_NEAR(xs[1], 45.0, 1e-9);
  auto d = discretize_boundary(s.surface, s.topology, s.lines, vg->profiles, {});
  ASSERT_TRUE(d.ok());
  const EdgeDiscretization& e = d->edges[src.edge];
  ASSERT_EQ(e.virtual_vertex_nodes.size(), 3u);  // soft point, source, soft point
  EXPECT_NEAR((e.points[e.virtual_vertex_nodes[1]] - Vec3(40, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_EQ(sub_edges(src.edge, e).size(), 4u);
}

TEST(VirtualGeometry, StageTwoLawsAllEndAtHalfTheGlobalSize) {
  Sample s = load("plate.msh");
  for (StageTwoKind law : {StageTwoKind::kParabolic, StageTwoKind::kLinear, StageTwoKind::kGeometric}) {
    LocalControl c = control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5.0);
    c.stage_two = law;
    auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, request(8.0, {c}));
    ASSERT_TRUE(vg.ok());
    EXPECT_NEAR(vg->laws[0].size_at(5.0), 0.5, 1e-12);
    EXPECT_NEAR(vg->laws[0].size_at(15.0), 4.0, 1e-9);
    EXPECT_LT(vg->laws[0].size_at(10.0), 4.0);
    EXPECT_GT(vg->laws[0].size_at(10.0), 0.5);
  }
  // Linear is 2.25 at the middle; parabolic and geometric are below it.
  LocalControl lin = control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5.0);
  lin.stage_two = StageTwoKind::kLinear;
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, request(8.0, {lin}));
  EXPECT_NEAR(vg->laws[0].size_at(10.0), 2.25, 1e-9);
}

TEST(VirtualGeometry, ReverseVariationGrowsTowardTheGlobalSizeFromAbove) {
  Sample s = load("plate.msh");
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines,
                                   request(2.0, {control(SourceKind::kFacePoint, {50, 50, 0}, 8.0, 20.0)}));
  ASSERT_TRUE(vg.ok()) << vg.status();
  const EdgeSizeLaw& law = vg->laws[0];
  EXPECT_DOUBLE_EQ(law.size_at(10.0), 8.0);
  double previous = 8.0;
  for (double x = 20; x < 80; x += 1) {
    const double h = law.size_at(x);
    EXPECT_LE(h, previous + 1e-12);
    EXPECT_GE(h, 2.0 - 1e-12);
    previous = h;
  }
  EXPECT_DOUBLE_EQ(law.size_at(200.0), 2.0);
  // Face sources give no soft point on the boundary.
  EXPECT_TRUE(vg->soft_points.empty());
}

TEST(VirtualGeometry, ImmediateSchemeGrowsStraightAfterTheRadius) {
  Sample s = load("plate.msh");
  LocalControl c = control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5.0);
  c.transition = TransitionKind::kImmediate;
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, request(8.0, {c}));
  ASSERT_TRUE(vg.ok());
  EXPECT_NEAR(vg->laws[0].size_at(6.0), 0.5 + std::log(1.4), 1e-9);
  EXPECT_NEAR(vg->laws[0].reaches_global_at(), 5.0 + 7.5 / std::log(1.4), 1e-9);
}

TEST(VirtualGeometry, EvenParityGivesEvenSegmentsOnEverySubEdge) {
  Sample s = load("plate.msh");
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines,
                                   request(8.0, {control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5.0)}));
  ASSERT_TRUE(vg.ok());
  DiscretizeOptions options;
  options.even_segments = true;
  auto d = discretize_boundary(s.surface, s.topology, s.lines, vg->profiles, options);
  ASSERT_TRUE(d.ok());
  for (std::size_t e = 0; e < d->edges.size(); ++e)
    for (const SubEdge& sub : sub_edges(static_cast<int>(e), d->edges[e]))
      EXPECT_EQ((sub.last_node - sub.first_node) % 2, 0u) << "edge " << e;
}

TEST(VirtualGeometry, SharedEdgeOfLBracketIsDiscretizedOnceForBothFaces) {
  Sample s = load("l_bracket.msh");
  // A point inside the shared edge (the x axis from 0 to 80).
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines,
                                   request(5.0, {control(SourceKind::kEdgePoint, {40, 0, 0}, 0.5, 4.0)}));
  ASSERT_TRUE(vg.ok()) << vg.status();
  const int edge = vg->sources[0].edge;
  EXPECT_EQ(s.topology.edges[edge].faces.size(), 2u);
  auto d = discretize_boundary(s.surface, s.topology, s.lines, vg->profiles, {});
  ASSERT_TRUE(d.ok());
  // Both faces walk the same node ids on that edge.
  std::vector<std::vector<std::int64_t>> seen;
  for (const TopoFace& face : s.topology.faces) {
    auto loops = face_loop_nodes(face, *d);
    ASSERT_TRUE(loops.ok());
    std::vector<std::int64_t> ids;
    for (const auto& loop : *loops)
      for (const LoopNode& n : loop)
        if (n.edge == edge) ids.push_back(n.id);
    std::sort(ids.begin(), ids.end());
    seen.push_back(ids);
  }
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], seen[1]);
  EXPECT_GT(seen[0].size(), 20u);
}

TEST(VirtualGeometry, LoopSegmentOfACornerRunsAlongBothEdgesToTheSoftPoints) {
  Sample s = load("plate.msh");
  const SizingRequest sizing = request(8.0, {control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5.0)});
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, sizing);
  ASSERT_TRUE(vg.ok());
  auto d = discretize_boundary(s.surface, s.topology, s.lines, vg->profiles, {});
  ASSERT_TRUE(d.ok());
  auto loops = face_loop_nodes(s.topology.faces[0], *d);
  ASSERT_TRUE(loops.ok());
  const auto segments = find_loop_segments(0, *loops, *d, *vg, sizing.local_controls);
  ASSERT_EQ(segments.size(), 1u);
  const LoopSegment& seg = segments[0];
  EXPECT_FALSE(seg.whole_loop);
  EXPECT_EQ(seg.nodes.size(), 21u);  // 10 segments on each side plus the corner
  const auto& loop = (*loops)[seg.loop];
  EXPECT_NEAR((loop[seg.nodes.front()].point - Vec3(100, 0, 0)).norm(), 5.0, 1e-9);
  EXPECT_NEAR((loop[seg.nodes.back()].point - Vec3(100, 0, 0)).norm(), 5.0, 1e-9);
  EXPECT_NEAR((loop[seg.nodes[10]].point - Vec3(100, 0, 0)).norm(), 0.0, 1e-9);
}

TEST(VirtualGeometry, FacePointGivesAOnePointLoop) {
  Sample s = load("plate.msh");
  const SizingRequest sizing = request(8.0, {control(SourceKind::kFacePoint, {40, 50, 0.3}, 0.5, 5.0)});
  auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, sizing);
  ASSERT_TRUE(vg.ok()) << vg.status();
  EXPECT_NEAR((vg->sources[0].position - Vec3(40, 50, 0)).norm(), 0.0, 1e-9);
  auto d = discretize_boundary(s.surface, s.topology, s.lines, vg->profiles, {});
  auto loops = face_loop_nodes(s.topology.faces[0], *d);
  const auto segments = find_loop_segments(0, *loops, *d, *vg, sizing.local_controls);
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(segments[0].loop, -1);
}

struct ErrorCase {
  LocalControl control;
  std::string field;
};

TEST(VirtualGeometry, SourcesOffTheSurfaceAreInvalidArgumentNamingTheControl) {
  Sample s = load("plate.msh");
  LocalControl far_vertex = control(SourceKind::kFaceVertex, {50, 50, 0}, 0.5, 5.0);  // no corner there
  LocalControl above = control(SourceKind::kFacePoint, {50, 50, 3}, 0.5, 5.0);
  LocalControl edge_far = control(SourceKind::kEdgePoint, {50, 50, 0}, 0.5, 5.0);
  LocalControl edge_on_vertex = control(SourceKind::kEdgePoint, {100, 0, 0}, 0.5, 5.0);
  LocalControl bad_ref = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5.0);
  bad_ref.topology_ref = 77;
  // A face point on the face's boundary, or closer to it than half its size.
  LocalControl face_on_edge = control(SourceKind::kFacePoint, {50, 0, 0}, 0.5, 5.0);
  LocalControl face_near_edge = control(SourceKind::kFacePoint, {50, 0.2, 0}, 0.5, 5.0);
  for (const auto& [c, text] : std::vector<std::pair<LocalControl, std::string>>{
           {far_vertex, "sizing.local_controls[1].location"},
           {above, "sizing.local_controls[1].location"},
           {edge_far, "sizing.local_controls[1].location"},
           {edge_on_vertex, "FACE_VERTEX"},
           {bad_ref, "sizing.local_controls[1].topology_ref = 77"},
           {face_on_edge, "sizing.local_controls[1].location (50, 0, 0) is 0 from the boundary of face 1"},
           {face_near_edge, "SOURCE_KIND_EDGE_POINT"}}) {
    const SizingRequest sizing = request(8.0, {control(SourceKind::kFaceVertex, {0, 0, 0}, 1.0, 5.0), c});
    auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, sizing);
    EXPECT_EQ(vg.status().code(), absl::StatusCode::kInvalidArgument) << text;
    EXPECT_THAT(std::string(vg.status().message()), HasSubstr(text));
  }
  // Half its size from the boundary is still inside.
  const SizingRequest inside = request(8.0, {control(SourceKind::kFacePoint, {50, 0.25, 0}, 0.5, 5.0)});
  EXPECT_TRUE(build_virtual_geometry(s.surface, s.topology, s.lines, inside).ok());
}

// Two face points closer than half the smaller local size (the same point
// was "points 68 and 69 coincide" from the mesher): refused naming both.
TEST(VirtualGeometry, FacePointsCloserThanHalfTheirSizeAreInvalidArgumentNamingBoth) {
  Sample s = load("plate.msh");
  for (double x : {50.0, 50.2}) {
    const SizingRequest sizing = request(8.0, {control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 4.0),
                                               control(SourceKind::kFacePoint, {x, 50, 0}, 1.0, 9.0)});
    auto vg = build_virtual_geometry(s.surface, s.topology, s.lines, sizing);
    EXPECT_EQ(vg.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(std::string(vg.status().message()),
                HasSubstr("sizing.local_controls[1].location (" + absl::StrFormat("%g", x) +
                          ", 50, 0) is " + absl::StrFormat("%g", x - 50) + " from the face point of "
                          "sizing.local_controls[0]"));
  }
  // Just over half the smaller size apart is allowed.
  const SizingRequest apart = request(8.0, {control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 4.0),
                                            control(SourceKind::kFacePoint, {50.26, 50, 0}, 1.0, 9.0)});
  EXPECT_TRUE(build_virtual_geometry(s.surface, s.topology, s.lines, apart).ok())
      << build_virtual_geometry(s.surface, s.topology, s.lines, apart).status();
}

}  // namespace
}  // namespace bicameral

// Faces inside faces and across them: creases split a tagged face (a coarse
// fillet does not), closed faces are cut into pieces that flatten, narrow
// faces are merged into a neighbour; every output keeps its CAD face id.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/io/read_surface.h"
#include "core/topology/cut_closed_faces.h"
#include "core/topology/face_regions.h"
#include "core/topology/merge_narrow_faces.h"
#include "core/topology/topology.h"
#include "tests/core/flatten/test_surfaces.h"
#include "tests/core/topology/test_sheets.h"

namespace bicameral {
namespace {

Surface read_cad(const std::string& name) {
  auto s = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/cad/" + name);
  EXPECT_TRUE(s.ok()) << s.status();
  return s.ok() ? *s : Surface{};
}

int sharp_edges(const Surface& s, double feature_angle_deg) {
  const TriangleAdjacency adj(s);
  const double cos_limit = std::cos(feature_angle_deg * M_PI / 180);
  int sharp = 0;
  for (const auto& e : adj.edges()) {
    if (e.uses.size() != 2) continue;
    auto normal = [&](int t) {
      const auto& tri = s.triangles[t];
      return (s.nodes[tri[1]] - s.nodes[tri[0]]).cross(s.nodes[tri[2]] - s.nodes[tri[0]]).normalized();
    };
    sharp += normal(e.uses[0].triangle).dot(normal(e.uses[1].triangle)) < cos_limit;
  }
  return sharp;
}

int crease_count(const Surface& s, double feature_angle_deg) {
  const TriangleAdjacency adj(s);
  const std::vector<bool> crease = crease_edges(s, adj, feature_angle_deg);
  return static_cast<int>(std::count(crease.begin(), crease.end(), true));
}

// Edges whose faces all carry the same CAD id: creases or cuts inside one output face.
std::vector<const TopoEdge*> inner_edges(const Topology& topo) {
  std::vector<const TopoEdge*> out;
  for (const TopoEdge& e : topo.edges)
    if (e.faces.size() == 2 && topo.faces[e.faces[0]].id == topo.faces[e.faces[1]].id) out.push_back(&e);
  return out;
}

TEST(Creases, ABentSheetUnderOneTagIsThreePanelsOfOneFace) {
  for (int tag : {1, 0}) {  // tagged, and found by feature angle
    const Surface s = test::bent_sheet(2.0, tag);
    auto topo = build_topology(s, {});
    ASSERT_TRUE(topo.ok()) << topo.status();
    EXPECT_EQ(topo->faces.size(), 3u) << "tag " << tag;
    ASSERT_EQ(topo->groups.size(), tag ? 1u : 3u);
    if (tag) {
      EXPECT_EQ(topo->groups[0].face_ids, std::vector<int>{1});
      EXPECT_EQ(topo->groups[0].faces.size(), 3u);
      const auto creases = inner_edges(*topo);
      ASSERT_EQ(creases.size(), 2u);  // at 90 and at 45 degrees
      for (const TopoEdge* e : creases) {
        EXPECT_FALSE(e->seam);
        EXPECT_EQ(e->nodes.size(), 31u);  // the whole 60 long crease at 2 per segment
        EXPECT_NEAR(std::abs(s.nodes[e->nodes.front()].x() - s.nodes[e->nodes.back()].x()), 60.0, 1e-9);
      }
    }
  }
}

TEST(Creases, TheCorpusBentSheetKeepsBothCreases) {
  const Surface s = read_cad("bent_sheet_one_tag.msh");
  auto topo = build_topology(s, {});
  ASSERT_TRUE(topo.ok()) << topo.status();
  EXPECT_EQ(topo->faces.size(), 3u);
  ASSERT_EQ(topo->groups.size(), 1u);
  EXPECT_EQ(topo->groups[0].face_ids, std::vector<int>{topo->faces[0].id});
  EXPECT_EQ(inner_edges(*topo).size(), 2u);
  // Every crease node is an input node on one of the two fold lines (y = 0, z = 0 and y = 30, z = 0).
  for (const TopoEdge* e : inner_edges(*topo))
    for (int n : e->nodes) {
      const Vec3& p = s.nodes[n];
      EXPECT_NEAR(p.z(), 0.0, 1e-9);
      EXPECT_TRUE(std::abs(p.y()) < 1e-9 || std::abs(p.y() - 30) < 1e-9) << p.transpose();
    }
  // Above the feature angle of its flange (45 degrees) only the 90 degree crease splits it.
  TopologyOptions wide;
  wide.feature_angle_deg = 60;
  auto two = build_topology(s, wide);
  ASSERT_TRUE(two.ok());
  EXPECT_EQ(two->faces.size(), 2u);
}

TEST(Creases, ACoarseFilletIsOneFaceNotStrips) {
  // Two chords per quarter circle: a 45 degree fold between 22.5 degree ones.
  for (int tag : {1, 0}) {
    const Surface s = test::coarse_fillet_sheet(2.0, 2, 2.0, tag);
    ASSERT_GT(sharp_edges(s, 30), 0) << "no fold above the feature angle: the case tests nothing";
    EXPECT_EQ(crease_count(s, 30), 0);
    auto topo = build_topology(s, {});
    ASSERT_TRUE(topo.ok()) << topo.status();
    EXPECT_EQ(topo->faces.size(), 1u) << "tag " << tag;
  }
  // Three chords (30 degree folds, 15 at the tangent lines) at a feature angle of 25.
  TopologyOptions fine;
  fine.feature_angle_deg = 25;
  const Surface s = test::coarse_fillet_sheet(3.0, 3, 2.0);
  ASSERT_GT(sharp_edges(s, 25), 0);
  auto topo = build_topology(s, fine);
  ASSERT_TRUE(topo.ok());
  EXPECT_EQ(topo->faces.size(), 1u);
}

TEST(Creases, AChamferOneStripWideKeepsItsTwoCreases) {
  // One chord: two 45 degree folds with flat panels beyond each.
  const Surface s = test::coarse_fillet_sheet(2.0, 1, 2.0);
  ASSERT_GT(sharp_edges(s, 30), 0);
  EXPECT_EQ(crease_count(s, 30), sharp_edges(s, 30));
  auto topo = build_topology(s, {});
  ASSERT_TRUE(topo.ok());
  EXPECT_EQ(topo->faces.size(), 3u);
}

TEST(Creases, ABoxOfTwelveTrianglesStillHasSixFaces) {
  // Parallel 90 degree folds one triangle apart are a prism's corners, not a fillet.
  Surface s;
  for (int i = 0; i < 8; ++i) s.nodes.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) s.triangles.push_back({q[0], q[1], q[2]}), s.triangles.push_back({q[0], q[2], q[3]});
  auto topo = build_topology(s, {});
  ASSERT_TRUE(topo.ok());
  EXPECT_EQ(topo->faces.size(), 6u);
}

TEST(ClosedFaces, ASphereIsCutIntoTwoCapsThatFlattenAndKeepItsId) {
  Surface s = test::sphere_zone(10, M_PI, 1.5);
  auto whole = build_topology(s, {});
  ASSERT_TRUE(whole.ok());
  EXPECT_EQ(whole->faces.size(), 1u);  // build_topology leaves it whole
  auto topo = build_cut_topology(&s, {});
  ASSERT_TRUE(topo.ok()) << topo.status();
  ASSERT_EQ(topo->faces.size(), 2u);
  ASSERT_EQ(topo->groups.size(), 1u);
  EXPECT_EQ(topo->groups[0].face_ids, std::vector<int>{1});
  for (const TopoFace& f : topo->faces) {
    EXPECT_EQ(f.id, 1);
    EXPECT_EQ(f.loops.size(), 1u);
    EXPECT_TRUE(region_shape(s, TriangleAdjacency(s), f.triangles).flattens());
  }
  ASSERT_EQ(topo->edges.size(), 1u);
  const TopoEdge& seam = topo->edges[0];
  EXPECT_TRUE(seam.seam);
  EXPECT_TRUE(seam.closed());
  // A great circle, exactly on the sphere: the cut is a plane through the centre.
  const Vec3 a = s.nodes[seam.nodes[0]], b = s.nodes[seam.nodes[seam.nodes.size() / 3]];
  const Vec3 normal = a.cross(b).normalized();
  for (int n : seam.nodes) {
    EXPECT_NEAR(s.nodes[n].norm(), 10.0, 0.05);  // on the input (chords of a 1.5 tessellation sag < 0.03)
    EXPECT_NEAR(s.nodes[n].dot(normal), 0.0, 0.3);  // on the plane, or a snapped node within 15% of an edge
  }
}

TEST(ClosedFaces, ATorusIsCutAlongItsEquatorIntoTwoFlatRings) {
  Surface s = test::torus(12, 4, 48, 16);
  auto topo = build_cut_topology(&s, {});
  ASSERT_TRUE(topo.ok()) << topo.status();
  ASSERT_EQ(topo->faces.size(), 2u);
  ASSERT_EQ(topo->groups.size(), 1u);
  for (const TopoFace& f : topo->faces) {
    EXPECT_EQ(f.loops.size(), 2u);  // an annulus
    EXPECT_TRUE(region_shape(s, TriangleAdjacency(s), f.triangles).flattens());
  }
  ASSERT_EQ(topo->edges.size(), 2u);
  for (const TopoEdge& e : topo->edges) {
    EXPECT_TRUE(e.seam);
    for (int n : e.nodes) EXPECT_NEAR(s.nodes[n].z(), 0.0, 0.3) << "cut off the equator plane";
  }
}

TEST(ClosedFaces, TheCorpusSphereAndTorusAndAnUntaggedSphereAreCut) {
  for (const std::string name : {"sphere.msh", "torus.msh"}) {
    Surface s = read_cad(name);
    const std::size_t triangles = s.triangles.size(), nodes = s.nodes.size();
    auto topo = build_cut_topology(&s, {});
    ASSERT_TRUE(topo.ok()) << name << ": " << topo.status();
    EXPECT_GT(s.triangles.size(), triangles) << name << ": the plane split no triangle";
    EXPECT_GT(s.nodes.size(), nodes) << name;
    EXPECT_EQ(s.face_ids.size(), s.triangles.size());
    EXPECT_GE(topo->faces.size(), 2u) << name;
    EXPECT_EQ(topo->groups.size(), 1u) << name;
    for (const TopoEdge& e : topo->edges) EXPECT_TRUE(e.seam) << name;
    for (const TopoFace& f : topo->faces) EXPECT_TRUE(region_shape(s, TriangleAdjacency(s), f.triangles).flattens());
  }
  Surface soup = test::sphere_zone(10, M_PI, 1.5);
  soup.face_ids.clear();
  auto topo = build_cut_topology(&soup, {});
  ASSERT_TRUE(topo.ok());
  EXPECT_EQ(topo->faces.size(), 2u);
  EXPECT_EQ(topo->faces[0].id, topo->faces[1].id);
  EXPECT_EQ(soup.face_ids.size(), soup.triangles.size());
}

TEST(ClosedFaces, TheCutKeepsClearOfAControlOnItsPath) {
  // A control where the plain cut would run moves the plane off it, so its
  // chamber lies in one piece.
  Surface plain = read_cad("sphere.msh");
  auto first = build_cut_topology(&plain, {});
  ASSERT_TRUE(first.ok());
  ASSERT_FALSE(first->edges.empty());
  const Vec3 on_cut = plain.nodes[first->edges[0].nodes[first->edges[0].nodes.size() / 2]];
  Surface s = read_cad("sphere.msh");
  TopologyOptions options;
  options.cut_clearance.push_back({on_cut, 2.5});
  auto topo = build_cut_topology(&s, options);
  ASSERT_TRUE(topo.ok());
  ASSERT_EQ(topo->groups.size(), 1u);
  double nearest = 1e9;
  for (const TopoEdge& e : topo->edges) {
    EXPECT_TRUE(e.seam);
    for (int n : e.nodes) nearest = std::min(nearest, (s.nodes[n] - on_cut).norm());
  }
  EXPECT_GE(nearest, 2.5 - 0.3);  // a node snapped within 15% of an input edge may stand nearer
  for (const TopoFace& f : topo->faces) EXPECT_TRUE(region_shape(s, TriangleAdjacency(s), f.triangles).flattens());
}

TEST(ClosedFaces, AClosedSurfaceOfSeveralFacesIsNotCut) {
  auto box = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/box.msh");
  ASSERT_TRUE(box.ok());
  Surface s = *box;
  auto topo = build_cut_topology(&s, {});
  ASSERT_TRUE(topo.ok());
  EXPECT_EQ(s.triangles.size(), box->triangles.size());
  EXPECT_EQ(s.nodes.size(), box->nodes.size());
  EXPECT_EQ(topo->faces.size(), 6u);
  EXPECT_EQ(topo->groups.size(), 6u);
  for (const TopoEdge& e : topo->edges) EXPECT_FALSE(e.seam);
}

TEST(ClosedFaces, ACutThatCrossesAnEarlierCutSplitsTheTrianglesBesideIt) {
  // A piece cut again: the triangles of the neighbour piece on a crossed
  // seam edge are split too, so the surface stays conforming.
  Surface s = test::sphere_zone(10, M_PI, 1.5);
  std::vector<int> all(s.triangles.size());
  for (std::size_t t = 0; t < all.size(); ++t) all[t] = static_cast<int>(t);
  std::vector<std::pair<int, int>> seams;
  const PlaneCut first = cut_region(s, all, seams);
  ASSERT_GT(first.positive, 0);
  ASSERT_GT(first.negative, 0);
  const TriangleAdjacency adj(s);
  for (const auto& e : adj.edges())
    if (e.uses.size() == 2 && first.side[e.uses[0].triangle] * first.side[e.uses[1].triangle] < 0)
      seams.emplace_back(e.a, e.b);
  const std::size_t seam_segments = seams.size();
  std::vector<int> positive;
  for (std::size_t t = 0; t < first.side.size(); ++t)
    if (first.side[t] > 0) positive.push_back(static_cast<int>(t));
  cut_region(s, positive, seams);
  EXPECT_GT(seams.size(), seam_segments);  // crossed seam segments became two halves
  const TriangleAdjacency after(s);
  for (const auto& e : after.edges()) EXPECT_EQ(e.uses.size(), 2u) << "a T-junction at " << e.a << "-" << e.b;
}

// Plates 10 wide either side of a strip `width` wide, three face ids.
Surface strip_plate(double width) {
  std::vector<double> xs = {0, 2, 4, 6, 8, 10, 10 + width};
  for (int i = 1; i <= 5; ++i) xs.push_back(10 + width + 2 * i);
  Surface s;
  const int ny = 6;
  for (double x : xs)
    for (int j = 0; j <= ny; ++j) s.nodes.emplace_back(x, 10.0 * j / ny, 0);
  auto id = [&](int i, int j) { return i * (ny + 1) + j; };
  for (int i = 0; i + 1 < static_cast<int>(xs.size()); ++i)
    for (int j = 0; j < ny; ++j) {
      const int face = i < 5 ? 1 : (i == 5 ? 2 : 3);
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      s.face_ids.insert(s.face_ids.end(), {face, face});
    }
  return s;
}

TEST(NarrowFaces, TheWidthTestSeesTheLargestInscribedCircle) {
  const Surface s = strip_plate(0.3);
  const TriangleAdjacency adj(s);
  const FaceRegions regions = face_regions(s, adj, crease_edges(s, adj, 30), {});
  const auto members = region_triangles(regions.region_of_triangle, regions.count());
  ASSERT_EQ(members.size(), 3u);
  EXPECT_TRUE(narrower_than(s, adj, members[1], 0.31));
  EXPECT_FALSE(narrower_than(s, adj, members[1], 0.29));
  EXPECT_FALSE(narrower_than(s, adj, members[0], 5.0));  // 10 x 10
  EXPECT_TRUE(narrower_than(s, adj, members[0], 10.5));
}

TEST(NarrowFaces, AStripUnderTheToleranceIsMergedAndKeepsItsIdOnItsTriangles) {
  const Surface s = strip_plate(0.3);
  TopologyOptions options;
  options.small_feature_tolerance = 0.5;
  auto topo = build_topology(s, options);
  ASSERT_TRUE(topo.ok()) << topo.status();
  ASSERT_EQ(topo->faces.size(), 2u);  // the strip joined the plate before it (equal shared lengths: lower index)
  ASSERT_EQ(topo->groups.size(), 2u);
  EXPECT_EQ(topo->groups[0].face_ids, (std::vector<int>{1, 2}));
  EXPECT_EQ(topo->groups[1].face_ids, (std::vector<int>{3}));
  EXPECT_EQ(topo->faces[0].id, 1);  // its largest input face
  for (std::size_t t = 0; t < s.triangles.size(); ++t) EXPECT_EQ(topo->triangle_face_id[t], s.face_ids[t]);
  // The edge between plate and strip is gone: no edge bounds the merged face twice.
  for (const TopoEdge& e : topo->edges) EXPECT_TRUE(e.faces.size() == 1 || e.faces[0] != e.faces[1]);
  EXPECT_EQ(topo->faces[0].loops.size(), 1u);
  options.small_feature_tolerance = 0.2;
  auto kept = build_topology(s, options);
  ASSERT_TRUE(kept.ok());
  EXPECT_EQ(kept->faces.size(), 3u);
  EXPECT_EQ(kept->groups.size(), 3u);
}

TEST(NarrowFaces, TheCorpusStripsMergeByTheirWidth) {
  const Surface s = read_cad("narrow_faces.msh");
  TopologyOptions options;
  auto all = build_topology(s, options);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->faces.size(), 5u);
  options.small_feature_tolerance = 0.5;  // the 0.3 strip, not the 0.8 one
  auto half = build_topology(s, options);
  ASSERT_TRUE(half.ok());
  EXPECT_EQ(half->faces.size(), 4u);
  std::vector<std::vector<int>> merged;
  for (const FaceGroup& g : half->groups)
    if (g.face_ids.size() > 1) merged.push_back(g.face_ids);
  EXPECT_EQ(merged, (std::vector<std::vector<int>>{{1, 2}}));
  // The strip's corner points (MSH point entities) were vertices only for the vanished edge.
  for (const TopoVertex& v : half->vertices) EXPECT_GT(std::abs(s.nodes[v.node].x() - 40.0), 1e-6);
  options.small_feature_tolerance = 1.0;  // both
  auto both = build_topology(s, options);
  ASSERT_TRUE(both.ok());
  EXPECT_EQ(both->faces.size(), 3u);
}

}  // namespace
}  // namespace bicameral

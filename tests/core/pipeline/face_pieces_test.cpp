// File: face_pieces_test.cpp
// A large face cut into pieces: the pieces tile the face, share their chord
// nodes, keep clear of chambers and holes; a small face stays whole; and a
// face meshed in pieces is the same mesh, byte for byte, on 1, 2 and 8 threads.
#include "core/pipeline/face_pieces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/geom/polygon_area.h"
#include "core/pipeline/mesh_surface.h"
#include "tests/core/chamber/chamber_test_support.h"

namespace bicameral {
namespace {

// The square [0, side]^2 with nodes every h on its sides (counter-clockwise),
// and optionally a square hole of half-side r about `hole` (clockwise).
FaceLoops square_loops(double side, double h, bool with_hole = false, Vec2 hole = Vec2::Zero(), double r = 0) {
  FaceLoops f;
  const int n = static_cast<int>(std::lround(side / h));
  const Vec2 corners[4] = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  std::vector<int> outer;
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < n; ++k) {
      outer.push_back(static_cast<int>(f.domain.points.size()));
      f.domain.points.push_back(corners[s] + (corners[(s + 1) % 4] - corners[s]) * (static_cast<double>(k) / n));
    }
  f.domain.loops.push_back(outer);
  if (with_hole) {
    const Vec2 hc[4] = {hole + Vec2(-r, -r), hole + Vec2(-r, r), hole + Vec2(r, r), hole + Vec2(r, -r)};
    const int m = std::max(1, static_cast<int>(std::lround(2 * r / h)));
    std::vector<int> loop;
    for (int s = 0; s < 4; ++s)
      for (int k = 0; k < m; ++k) {
        loop.push_back(static_cast<int>(f.domain.points.size()));
        f.domain.points.push_back(hc[s] + (hc[(s + 1) % 4] - hc[s]) * (static_cast<double>(k) / m));
      }
    f.domain.loops.push_back(loop);
  }
  f.boundary_nodes = f.domain.points.size();
  return f;
}

LocalChamber face_chamber(const Vec2& at, double radius, double size) {
  LocalChamber c;
  c.source = at;
  c.radius = radius;
  c.size = size;
  return c;
}

double piece_area(const FacePieces::Piece& p) {
  double a = 0;
  for (const auto& loop : p.loops.domain.loops) a += loop_signed_area(p.loops.domain.points, loop);
  return a;
}

// Every piece segment (by merged node ids) and how many pieces hold it.
std::map<std::pair<int, int>, int> piece_segments(const FacePieces& pieces) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& p : pieces.pieces)
    for (const auto& loop : p.loops.domain.loops)
      for (std::size_t i = 0; i < loop.size(); ++i) {
        int a = p.merged[loop[i]], b = p.merged[loop[(i + 1) % loop.size()]];
        if (a > b) std::swap(a, b);
        ++count[{a, b}];
      }
  return count;
}

TEST(FacePieces, ALargeSquareIsCutIntoPiecesThatTileItAndShareTheirChords) {
  const FaceLoops face = square_loops(100, 1);
  std::vector<LocalChamber> chambers = {face_chamber({30, 30}, 4, 0.5), face_chamber({50, 50}, 4, 0.5),
                                        face_chamber({75, 20}, 4, 0.5)};
  const UniformSizeField2 size(1.0);
  SplitOptions options;
  options.max_piece_elements = 4000;  // the square holds about 23,000 triangles of size 1
  const FacePieces pieces = *split_face(face, chambers, size, 1.0, std::log(1.4), options);
  ASSERT_GE(pieces.pieces.size(), 5u);
  double area = 0;
  std::size_t chambers_held = 0;
  for (const auto& p : pieces.pieces) {
    EXPECT_GT(loop_signed_area(p.loops.domain.points, p.loops.domain.loops[0]), 0.0);  // counter-clockwise
    area += piece_area(p);
    for (std::size_t i = 0; i < p.loops.boundary_nodes; ++i) {
      const int m = p.merged[i];
      const Vec2& expected = m < static_cast<int>(face.boundary_nodes)
                                 ? face.domain.points[m]
                                 : pieces.chord_points[m - face.boundary_nodes];
      EXPECT_EQ(p.loops.domain.points[i], expected);
    }
    chambers_held += p.chambers.size();
  }
  EXPECT_NEAR(area, 100.0 * 100.0, 1e-6);
  EXPECT_EQ(chambers_held, chambers.size());
  // The face's own segments belong to one piece, every chord segment to two.
  std::map<std::pair<int, int>, int> own;
  for (const auto& loop : face.domain.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) own[std::minmax(loop[i], loop[(i + 1) % loop.size()])] = 1;
  for (const auto& [segment, count] : piece_segments(pieces))
    EXPECT_EQ(count, own.count(segment) ? 1 : 2) << segment.first << "-" << segment.second;
  // A square is cut by one chord per cut, each one segment longer than its nodes.
  EXPECT_EQ(piece_segments(pieces).size() - own.size(), pieces.chord_points.size() + pieces.pieces.size() - 1);
  // Chord nodes keep clear of every chamber's zone.
  for (const Vec2& q : pieces.chord_points)
    for (const LocalChamber& c : chambers) EXPECT_GT((q - c.source).norm(), c.radius + 2.0);
  // Each piece holds at most the bound (in triangles of the uniform size,
  // area / (sqrt(3) / 4)) and not far under half of it.
  for (const auto& p : pieces.pieces) {
    EXPECT_LT(piece_area(p) / 0.433, 1.15 * options.max_piece_elements);
    EXPECT_GT(piece_area(p) / 0.433, 0.35 * options.max_piece_elements);
  }
}

TEST(FacePieces, ASmallFaceStaysWhole) {
  const FaceLoops face = square_loops(20, 1);
  const UniformSizeField2 size(1.0);
  EXPECT_TRUE(split_face(face, {}, size, 1.0, std::log(1.4), SplitOptions{})->pieces.empty());
  SplitOptions never;
  never.max_piece_elements = 0;
  EXPECT_TRUE(split_face(square_loops(100, 1), {}, size, 1.0, std::log(1.4), never)->pieces.empty());
}

TEST(FacePieces, AHoleGoesWholeToThePieceThatHoldsIt) {
  const FaceLoops face = square_loops(100, 1, true, {50, 50}, 10);
  const UniformSizeField2 size(1.0);
  SplitOptions options;
  options.max_piece_elements = 6000;
  const FacePieces pieces = *split_face(face, {}, size, 1.0, std::log(1.4), options);
  ASSERT_GE(pieces.pieces.size(), 3u);
  int holders = 0;
  double area = 0;
  for (const auto& p : pieces.pieces) {
    holders += static_cast<int>(p.loops.domain.loops.size()) - 1;
    area += piece_area(p);
  }
  EXPECT_EQ(holders, 1);
  EXPECT_NEAR(area, 100.0 * 100.0 - 20.0 * 20.0, 1e-6);
  for (const Vec2& q : pieces.chord_points) EXPECT_FALSE(std::abs(q.x() - 50) < 10 && std::abs(q.y() - 50) < 10);
}

// The plate of the samples at a size that makes about 14,000 triangles,
// with a face point, cut into pieces of 2,000 (0: whole).
struct MeshedPlate {
  std::vector<FaceMesh> faces;
  double mean_min_angle = 0;
};

MeshedPlate mesh_plate(int threads, double max_piece_elements) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/plate.msh");
  EXPECT_TRUE(surface.ok()) << surface.status();
  SizingRequest sizing;
  sizing.global_size = 1.0;
  sizing.local_controls.push_back(testing::control(SourceKind::kFacePoint, {30, 40, 0}, 0.3, 3));
  MeshOptions options;
  options.max_piece_elements = max_piece_elements;
  auto prepared = prepare_surface(*surface, sizing, options, PipelineLimits{});
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  MeshedPlate out;
  absl::Status st = mesh_all_faces(**prepared, threads, nullptr, [&](FaceResult&& f) {
    EXPECT_EQ(f.quality.inverted, 0u);
    EXPECT_EQ(f.quality.degenerate, 0u);
    EXPECT_GE(f.quality.triangle.min_angle_deg.min, 30.0);
    EXPECT_GE(f.quality.triangle.min_angle_deg.mean, 54.0);
    out.mean_min_angle = f.quality.triangle.min_angle_deg.mean;
    out.faces.push_back(std::move(f.mesh));
  });
  EXPECT_TRUE(st.ok()) << st;
  return out;
}

bool same(const std::vector<FaceMesh>& a, const std::vector<FaceMesh>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t f = 0; f < a.size(); ++f)
    if (a[f].node_ids != b[f].node_ids || a[f].nodes != b[f].nodes || a[f].elements != b[f].elements ||
        a[f].zones != b[f].zones)
      return false;
  return true;
}

// How a triangle mesh's edges are used: by one triangle (the boundary), by
// more than two (none in a conforming mesh); its nodes no triangle uses;
// V - E + F; its area.
struct EdgeUse {
  std::size_t open = 0, overused = 0, unused_nodes = 0;
  long euler = 0;
  double area = 0;
};

EdgeUse edge_use(const FaceMesh& m) {
  EdgeUse u;
  std::map<std::pair<int, int>, int> count;
  std::vector<char> used(m.nodes.size(), 0);
  for (std::size_t e = 0; e < m.element_count(); ++e) {
    const int* t = &m.elements[3 * e];
    for (int k = 0; k < 3; ++k) {
      ++count[std::minmax(t[k], t[(k + 1) % 3])];
      used[t[k]] = 1;
    }
    u.area += 0.5 * (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]).norm();
  }
  for (const auto& [edge, n] : count) u.open += n == 1, u.overused += n > 2;
  for (char c : used) u.unused_nodes += !c;
  u.euler = static_cast<long>(m.nodes.size()) - static_cast<long>(count.size()) + static_cast<long>(m.element_count());
  return u;
}

TEST(FacePieces, AFaceMeshedInPiecesConformsAndIsTheSameMeshOnOneTwoAndEightThreads) {
  const MeshedPlate one = mesh_plate(1, 2000), whole = mesh_plate(1, 0);
  ASSERT_EQ(one.faces.size(), 1u);
  ASSERT_EQ(whole.faces.size(), 1u);
  EXPECT_GT(one.faces[0].element_count(), 10000u);
  EXPECT_FALSE(same(one.faces, whole.faces)) << "the face was not cut into pieces";
  // One sheet over the same boundary: every edge inside it shared by two
  // triangles (the seams too), the same boundary edges, the same area.
  const EdgeUse pieces = edge_use(one.faces[0]), single = edge_use(whole.faces[0]);
  EXPECT_EQ(pieces.overused, 0u);
  EXPECT_EQ(pieces.open, single.open);
  EXPECT_EQ(pieces.unused_nodes, 0u);
  EXPECT_EQ(pieces.euler, 1);
  EXPECT_NEAR(pieces.area, single.area, 1e-9 * single.area);
  // The seams cost little, even in 17 pieces this small: the mean smallest
  // angle within a degree (58.67 whole, 57.84 in pieces).
  EXPECT_GT(one.mean_min_angle, whole.mean_min_angle - 1.0);
  // The within-face pool's threads change nothing.
  EXPECT_TRUE(same(one.faces, mesh_plate(2, 2000).faces));
  EXPECT_TRUE(same(one.faces, mesh_plate(8, 2000).faces));
}

}  // namespace
}  // namespace bicameral

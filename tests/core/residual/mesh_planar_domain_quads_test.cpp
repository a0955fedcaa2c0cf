// File: mesh_planar_domain_quads_test.cpp
// The all-quad mesher: quads only, CCW, area conserved, domain points kept,
// every boundary segment split at its exact midpoint, no inverted quad, and
// issue 5's quality targets on its cases (square at boundary spacing 8 and 2,
// square with a square hole, L-shape). Prints the numbers it measures.
#include "core/residual/mesh_planar_domain_quads.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/mesh/cancel.h"
#include "core/residual/split_into_quads.h"
#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {
constexpr double kPi = 3.14159265358979323846;

// Appends a polygon loop with an even number of segments on every side,
// spaced about `spacing`.
void add_even_loop(PlanarDomain* d, const std::vector<Vec2>& corners, double spacing) {
  std::vector<int> loop;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    int n = std::max(2, static_cast<int>(std::lround((b - a).norm() / spacing)));
    if (n % 2 != 0) ++n;
    for (int k = 0; k < n; ++k) {
      loop.push_back(static_cast<int>(d->points.size()));
      d->points.push_back(a + (b - a) * (static_cast<double>(k) / n));
    }
  }
  d->loops.push_back(loop);
}

struct QuadStats {
  double min_sj = 1, p1_sj = 1, mean_sj = 0, min_angle = 180, max_angle = 0;
  int inverted = 0;
  double area = 0;
};

QuadStats measure_quads(const QuadMesh2& m) {
  QuadStats s;
  std::vector<double> sj;
  for (const auto& Q : m.quads) {
    const std::array<Vec2, 4> q = {m.points[Q[0]], m.points[Q[1]], m.points[Q[2]], m.points[Q[3]]};
    const double j = quad_scaled_jacobian2(q);
    if (!(j > 0)) ++s.inverted;
    sj.push_back(j);
    for (int k = 0; k < 4; ++k) {
      const Vec2 e1 = q[(k + 1) % 4] - q[k], e2 = q[(k + 3) % 4] - q[k];
      const double ang = std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2)) * 180 / kPi;
      s.min_angle = std::min(s.min_angle, ang);
      s.max_angle = std::max(s.max_angle, ang);
    }
    const Vec2 d1 = q[2] - q[0], d2 = q[3] - q[1];
    s.area += 0.5 * (d1.x() * d2.y() - d1.y() * d2.x());
  }
  std::sort(sj.begin(), sj.end());
  s.min_sj = sj.front();
  s.p1_sj = sj[sj.size() / 100];
  for (double j : sj) s.mean_sj += j;
  s.mean_sj /= sj.size();
  return s;
}

// Quads only, the domain's nodes first and unchanged, each boundary segment
// split once at its midpoint, every interior edge shared by two quads.
void expect_valid(const QuadMesh2& m, const PlanarDomain& d) {
  ASSERT_GE(m.points.size(), d.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i) EXPECT_EQ(m.points[i], d.points[i]);
  std::map<std::pair<int, int>, int> directed;
  for (const auto& Q : m.quads) {
    for (int k = 0; k < 4; ++k) {
      ASSERT_GE(Q[k], 0);
      ASSERT_LT(Q[k], static_cast<int>(m.points.size()));
      ++directed[{Q[k], Q[(k + 1) % 4]}];
    }
  }
  int boundary_half_edges = 0;
  for (const auto& [e, c] : directed) {
    EXPECT_EQ(c, 1);
    if (directed.count({e.second, e.first}) == 0) ++boundary_half_edges;
  }
  std::size_t segments = 0;
  for (const auto& loop : d.loops) segments += loop.size();
  EXPECT_EQ(boundary_half_edges, static_cast<int>(2 * segments));
  for (const auto& loop : d.loops) {
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int a = loop[k], b = loop[(k + 1) % loop.size()];
      // a -> mid -> b must be two boundary edges, mid the exact midpoint.
      bool found = false;
      for (const auto& [e, c] : directed) {
        if (e.first != a) continue;
        const int mid = e.second;
        if (directed.count({mid, b}) && m.points[mid] == 0.5 * (d.points[a] + d.points[b])) found = true;
      }
      EXPECT_TRUE(found) << "segment " << a << "->" << b;
    }
  }
}

QuadStats run_case(const char* name, const PlanarDomain& d, double spacing, double expected_area) {
  const UniformSizeField2 quad_size(spacing / 2);
  absl::StatusOr<QuadMesh2> m = mesh_planar_domain_quads(d, quad_size, QuadOptions{});
  EXPECT_TRUE(m.ok()) << m.status();
  if (!m.ok()) return {};
  expect_valid(*m, d);
  const QuadStats s = measure_quads(*m);
  EXPECT_NEAR(s.area, expected_area, 1e-9 * expected_area);
  std::printf("[quads] %-16s quads %7zu  SJ min %.3f p1 %.3f mean %.3f  angle min %.1f max %.1f  inverted %d\n",
              name, m->quads.size(), s.min_sj, s.p1_sj, s.mean_sj, s.min_angle, s.max_angle, s.inverted);
  EXPECT_EQ(s.inverted, 0);
  return s;
}

// Issue 5's all-quad targets (Gmsh's Blossom gives about 0.71 / 47° / 135°
// on the same plates).
void expect_issue5_quad_targets(const QuadStats& s) {
  EXPECT_GE(s.min_sj, 0.75);
  EXPECT_GE(s.min_angle, 50);
  EXPECT_LE(s.max_angle, 130);
}

TEST(MeshPlanarDomainQuads, SquareSpacing8) {
  PlanarDomain d;
  add_even_loop(&d, {{0, 0}, {100, 0}, {100, 100}, {0, 100}}, 8);
  const QuadStats s = run_case("square h=8", d, 8, 1e4);
  expect_issue5_quad_targets(s);
}

TEST(MeshPlanarDomainQuads, SquareSpacing2) {
  PlanarDomain d;
  add_even_loop(&d, {{0, 0}, {100, 0}, {100, 100}, {0, 100}}, 2);
  const QuadStats s = run_case("square h=2", d, 2, 1e4);
  expect_issue5_quad_targets(s);
}

TEST(MeshPlanarDomainQuads, SquareWithSquareHole) {
  PlanarDomain d;
  add_even_loop(&d, {{0, 0}, {100, 0}, {100, 100}, {0, 100}}, 8);
  add_even_loop(&d, {{30, 30}, {30, 70}, {70, 70}, {70, 30}}, 8);  // clockwise
  const QuadStats s = run_case("square hole h=8", d, 8, 1e4 - 1600);
  expect_issue5_quad_targets(s);
}

TEST(MeshPlanarDomainQuads, LShape) {
  PlanarDomain d;
  add_even_loop(&d, {{0, 0}, {100, 0}, {100, 50}, {50, 50}, {50, 100}, {0, 100}}, 8);
  const QuadStats s = run_case("L-shape h=8", d, 8, 7500);
  expect_issue5_quad_targets(s);
}

// The quad two adjacent triangles make, or 0 if they share no edge.
double pair_sj(const TriMesh2& m, int s, int t) {
  const auto& S = m.triangles[s];
  const auto& T = m.triangles[t];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (S[(i + 1) % 3] == T[(j + 2) % 3] && S[(i + 2) % 3] == T[(j + 1) % 3])
        return quad_scaled_jacobian2({m.points[S[i]], m.points[S[(i + 1) % 3]], m.points[T[j]], m.points[S[(i + 2) % 3]]});
  return 0;
}

// After the greedy pass, leftovers two pairs apart are joined by augmenting
// paths: no lone triangle s keeps a neighbour t1 (paired with p1) such that
// p1 has another lone neighbour t2 and both new pairs (s, t1), (p1, t2)
// reach SJ 0.7. An equilateral front on a plate with a hole leaves many
// leftovers to the greedy pass alone.
TEST(PairTriangles, LeavesNoShortAugmentingPath) {
  const UniformSizeField2 h(3);
  const PlanarDomain d = testing::square_with_hole(100, 15, h);
  FrontOptions front;
  front.optimal_delaunay_smoothing = false;
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, front);
  ASSERT_TRUE(m.ok()) << m.status();
  const int nt = static_cast<int>(m->triangles.size());
  const std::vector<int> partner = pair_triangles(*m, std::vector<int>(nt, 0), 0.5);
  std::map<std::pair<int, int>, int> by_edge;
  std::vector<std::vector<int>> nbrs(nt);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = m->triangles[t][k], b = m->triangles[t][(k + 1) % 3];
      auto it = by_edge.find({b, a});
      if (it == by_edge.end()) {
        by_edge[{a, b}] = t;
      } else {
        nbrs[t].push_back(it->second);
        nbrs[it->second].push_back(t);
      }
    }
  int lone = 0;
  for (int s = 0; s < nt; ++s) {
    if (partner[s] >= 0) continue;
    ++lone;
    for (int t1 : nbrs[s]) {
      if (partner[t1] < 0 || pair_sj(*m, s, t1) < 0.7) continue;
      const int p1 = partner[t1];
      for (int t2 : nbrs[p1])
        EXPECT_FALSE(t2 != s && t2 != t1 && partner[t2] < 0 && pair_sj(*m, p1, t2) >= 0.7)
            << "lone " << s << " and " << t2 << " through the pair " << t1 << ", " << p1;
    }
  }
  std::printf("[pairing] %d triangles, %d left over\n", nt, lone);
  EXPECT_LT(lone, nt / 10);
}

// A paired quad with a 135° corner between pinned sides splits into 7, the
// corner in two quads, its side midpoints kept (so it conforms with what
// the 4-split of a neighbour makes), every quad counter-clockwise and the
// area conserved; unpinned, it splits into 4.
TEST(SplitIntoQuads, WideCornerBetweenPinnedSidesGetsTwoQuads) {
  TriMesh2 tri;
  const double c = std::cos(kPi / 4), sn = std::sin(kPi / 4);
  tri.points = {{0, 0}, {4, 0}, {4 - 4 * c + 4, 4 * sn}, {-4 * c, 4 * sn}};  // 135° at node 0
  tri.triangles = {{0, 1, 2}, {0, 2, 3}};
  const std::vector<int> partner = {1, 0};
  for (bool pin : {false, true}) {
    const std::vector<bool> pinned = {pin, pin, false, pin};
    auto q = split_into_quads(tri, partner, {}, pinned);
    ASSERT_TRUE(q.ok()) << q.status();
    ASSERT_EQ(q->quads.size(), pin ? 7u : 4u);
    int at_corner = 0;
    double area = 0;
    for (const auto& Q : q->quads) {
      double a = 0;
      for (int k = 0; k < 4; ++k) a += 0.5 * (q->points[Q[k]].x() * q->points[Q[(k + 1) % 4]].y() -
                                              q->points[Q[(k + 1) % 4]].x() * q->points[Q[k]].y());
      EXPECT_GT(quad_scaled_jacobian2({q->points[Q[0]], q->points[Q[1]], q->points[Q[2]], q->points[Q[3]]}), 0.0);
      area += a;
      at_corner += std::count(Q.begin(), Q.end(), 0);
    }
    EXPECT_EQ(at_corner, pin ? 2 : 1);
    const double expected = 0.5 * std::abs((tri.points[2] - tri.points[0]).x() * (tri.points[1] - tri.points[3]).y() -
                                           (tri.points[2] - tri.points[0]).y() * (tri.points[1] - tri.points[3]).x());
    EXPECT_NEAR(area, expected, 1e-9);
    // The side midpoints are the exact ones, as a neighbour's split makes them.
    for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {3, 0}}) {
      const Vec2 m = 0.5 * (tri.points[a] + tri.points[b]);
      EXPECT_TRUE(std::any_of(q->points.begin(), q->points.end(), [&](const Vec2& p) { return (p - m).norm() < 1e-12; }))
          << a << "-" << b;
    }
  }
  EXPECT_EQ(split_into_quads(tri, partner, {}, {true}).status().code(), absl::StatusCode::kInvalidArgument);
}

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
    if (!movable[i]) EXPECT_EQ(q->points[i], before[i]) << i;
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

TEST(MeshPlanarDomainQuads, BadOptionsAndCancel) {
  PlanarDomain d;
  add_even_loop(&d, {{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 2);
  const UniformSizeField2 h(1);
  QuadOptions bad;
  bad.triangle_size_factor = 0;
  EXPECT_EQ(mesh_planar_domain_quads(d, h, bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad = QuadOptions{};
  bad.smoothing_passes = 101;
  EXPECT_EQ(mesh_planar_domain_quads(d, h, bad).status().code(), absl::StatusCode::kInvalidArgument);
  CancelToken cancel;
  cancel.cancel();
  EXPECT_EQ(mesh_planar_domain_quads(d, h, QuadOptions{}, &cancel).status().code(), absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace bicameral

// File: smooth_mesh_test.cpp
// The guarded, size-weighted Laplacian: fixed nodes stay, nothing inverts,
// the worst element improves, and a size gradation survives; and the
// compass search after it.
#include "core/smooth/smooth_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/geom/min_angle.h"
#include "core/geom/predicates.h"

namespace bicameral {
namespace {

// A structured n x n grid of [0, L]^2 split into triangles, node x-positions
// mapped by `map` (to create a graded mesh).
template <class Map>
TriMesh2 grid(int n, double len, Map map) {
  TriMesh2 m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.points.emplace_back(map(len * i / n), len * j / n);
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

std::vector<bool> boundary_flags(const TriMesh2& m, double len) {
  std::vector<bool> f(m.points.size());
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const Vec2& p = m.points[v];
    f[v] = p.x() <= 0 || p.y() <= 0 || p.x() >= len || p.y() >= len;
  }
  return f;
}

double worst_quality(const TriMesh2& m) {
  double q = 1;
  for (const auto& t : m.triangles) {
    const Vec2 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    const double s = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
    q = std::min(q, 2 * std::sqrt(3.0) * signed_area2(a, b, c) / s);
  }
  return q;
}

bool all_positive(const TriMesh2& m) {
  for (const auto& t : m.triangles)
    if (orient2d(m.points[t[0]], m.points[t[1]], m.points[t[2]]) != Orientation::kPositive) return false;
  return true;
}

// Moves every free node by up to `amplitude` in x and y.
void shake(TriMesh2& m, const std::vector<bool>& fixed, double amplitude, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (!fixed[v]) m.points[v] += Vec2(u(rng), u(rng));
}

TEST(SmoothMesh, ImprovesAPerturbedGridWithoutMovingFixedNodes) {
  TriMesh2 m = grid(20, 20.0, [](double x) { return x; });
  const std::vector<bool> fixed = boundary_flags(m, 20.0);
  shake(m, fixed, 0.3, 2);
  ASSERT_TRUE(all_positive(m));
  const TriMesh2 before = m;
  const double q0 = worst_quality(m);
  UniformSizeField2 h(1.0);
  ASSERT_TRUE(smooth_mesh(m, fixed, h, 5).ok());
  EXPECT_TRUE(all_positive(m));
  EXPECT_GT(worst_quality(m), q0 + 0.05);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(m.points[v], before.points[v]);
    }
  }
  EXPECT_EQ(m.triangles, before.triangles);
}

// A grid graded in x (spacing growing from 0.25 to ~2) with the matching
// size field: the smoother must keep the gradation (plain Laplacian would
// pull the nodes towards the coarse side).
TEST(SmoothMesh, KeepsASizeGradation) {
  const double len = 20.0;
  const auto map = [len](double x) { return len * (std::exp(2.0 * x / len) - 1) / (std::exp(2.0) - 1); };
  TriMesh2 m = grid(16, len, map);
  const std::vector<bool> fixed = boundary_flags(m, len);
  class Graded final : public SizeField2 {
   public:
    double size_at(const Vec2& p) const override { return 0.4 + 0.15 * p.x(); }
  } h;
  // Spacing ratio last gap / first gap along the middle row.
  const auto ratio = [](const TriMesh2& g) {
    const int row = 8 * 17;
    return (g.points[row + 16].x() - g.points[row + 15].x()) / (g.points[row + 1].x() - g.points[row].x());
  };
  const double r0 = ratio(m);
  // Shake the interior nodes by up to 15% of the local spacing.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (!fixed[v]) m.points[v] += h.size_at(m.points[v]) * Vec2(u(rng), u(rng));
  ASSERT_TRUE(all_positive(m));
  const double q0 = worst_quality(m);
  // Reference: plain (unweighted) Laplacian, same number of sweeps.
  TriMesh2 plain = m;
  for (int pass = 0; pass < 10; ++pass) {
    for (int j = 1; j < 16; ++j) {
      for (int i = 1; i < 16; ++i) {
        const int v = j * 17 + i;
        // Neighbours in this triangulation: left, right, up, down and two diagonals.
        const int nb[6] = {v - 1, v + 1, v + 17, v - 17, v + 18, v - 18};
        Vec2 c(0, 0);
        for (int w : nb) c += plain.points[w];
        plain.points[v] = c / 6.0;
      }
    }
  }
  ASSERT_TRUE(smooth_mesh(m, fixed, h, 10).ok());
  EXPECT_TRUE(all_positive(m));
  std::printf("[ figures  ] gradation ratio: initial %.2f, smoothed %.2f, plain Laplacian %.2f\n", r0, ratio(m),
              ratio(plain));
  EXPECT_GT(ratio(m), 0.8 * r0);
  EXPECT_GT(worst_quality(m), q0);
  EXPECT_GT(ratio(m), ratio(plain) + 0.5);
}

TEST(SmoothMesh, FlatStarNodesNeverInvert) {
  // A node whose star is strongly non-convex: every accepted move keeps the
  // star positive.
  TriMesh2 m;
  m.points = {{0, 0}, {4, 0}, {4, 4}, {2, 0.5}, {0, 4}, {2, 1.0}};
  m.triangles = {{0, 3, 5}, {3, 1, 5}, {1, 2, 5}, {2, 4, 5}, {4, 0, 5}};
  ASSERT_TRUE(all_positive(m));
  std::vector<bool> fixed = {true, true, true, true, true, false};
  UniformSizeField2 h(2.0);
  ASSERT_TRUE(smooth_mesh(m, fixed, h, 10).ok());
  EXPECT_TRUE(all_positive(m));
}

TEST(SmoothMesh, ArgumentErrors) {
  TriMesh2 m = grid(2, 1.0, [](double x) { return x; });
  UniformSizeField2 h(0.5);
  EXPECT_EQ(smooth_mesh(m, std::vector<bool>(3, false), h, 1).code(), absl::StatusCode::kInvalidArgument);
  const std::vector<bool> fixed(m.points.size(), false);
  EXPECT_EQ(smooth_mesh(m, fixed, h, -1).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(smooth_mesh(m, fixed, h, 101).code(), absl::StatusCode::kInvalidArgument);
  UniformSizeField2 zero(0.0);
  EXPECT_EQ(smooth_mesh(m, fixed, zero, 1).code(), absl::StatusCode::kInvalidArgument);
  TriMesh2 bad = m;
  bad.triangles[0][1] = 99;
  EXPECT_EQ(smooth_mesh(bad, fixed, h, 1).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(smooth_mesh(m, fixed, h, 0).ok());
}

int count_at_least_50(const TriMesh2& m) {
  int good = 0;
  for (const auto& t : m.triangles) good += min_angle_deg(m.points[t[0]], m.points[t[1]], m.points[t[2]]) >= 50.0 - 1e-9;
  return good;
}

// An equilateral lattice with its interior nodes shaken: the search raises
// the count of triangles at 50° or more and never lowers it, moves no fixed
// node, inverts nothing and keeps every node within a quarter edge.
TEST(PolishBadTriangles, RaisesTheShareAt50DegreesWithinAQuarterEdge) {
  TriMesh2 m;
  const int n = 16;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.points.emplace_back(i + 0.5 * (j % 2), j * std::sqrt(3.0) / 2);
  const auto id = [](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (j % 2 == 0) {
        m.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        if (i + 1 < n) m.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      }
    }
  std::vector<bool> fixed(m.points.size(), false);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) fixed[id(i, j)] = i == 0 || j == 0 || i == n || j == n;
  shake(m, fixed, 0.18, 7);
  ASSERT_TRUE(all_positive(m));
  const TriMesh2 before = m;
  const int good0 = count_at_least_50(m);
  ASSERT_LT(good0, static_cast<int>(m.triangles.size()) * 9 / 10);
  ASSERT_TRUE(polish_bad_triangles(m, fixed, 2).ok());
  EXPECT_TRUE(all_positive(m));
  EXPECT_EQ(m.triangles, before.triangles);
  const int good1 = count_at_least_50(m);
  std::printf("[polish] %zu triangles: %d -> %d at 50 degrees or more\n", m.triangles.size(), good0, good1);
  EXPECT_GT(good1, good0 + static_cast<int>(m.triangles.size()) / 10);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(m.points[v], before.points[v]);
    }
    EXPECT_LE((m.points[v] - before.points[v]).norm(), 0.25 * 1.2);  // a quarter of a star edge (about 1)
  }
}

TEST(PolishBadTriangles, ArgumentErrors) {
  TriMesh2 m = grid(2, 1.0, [](double x) { return x; });
  EXPECT_EQ(polish_bad_triangles(m, std::vector<bool>(3, false), 1).code(), absl::StatusCode::kInvalidArgument);
  const std::vector<bool> fixed(m.points.size(), false);
  EXPECT_EQ(polish_bad_triangles(m, fixed, -1).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(polish_bad_triangles(m, fixed, 101).code(), absl::StatusCode::kInvalidArgument);
  TriMesh2 bad = m;
  bad.triangles[0][1] = 99;
  EXPECT_EQ(polish_bad_triangles(bad, fixed, 1).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(polish_bad_triangles(m, fixed, 0).ok());
}

}  // namespace
}  // namespace bicameral

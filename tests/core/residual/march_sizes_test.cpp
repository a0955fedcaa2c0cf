// march_sizes, the geodesic fast march: from one fine source node, sizes
// grow by ln(beta) per unit of distance inside the domain, around a hole
// and never through it (compared with the exact shortest path around the
// hole's corners); never above the bounds given, never steeper than
// ln(beta) along an edge; the lower of two cones wins; the errors.
#include "core/residual/march_sizes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <queue>

#include "core/residual/background_mesh.h"
#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

const double kG = std::log(1.4);

// Whether the open segment p-q passes through the open square (lo, hi)^2.
bool crosses_box(const Vec2& p, const Vec2& q, double lo, double hi) {
  double t0 = 0, t1 = 1;
  const Vec2 d = q - p;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (p[k] <= lo || p[k] >= hi) return false;
      continue;
    }
    double a = (lo - p[k]) / d[k], b = (hi - p[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a), t1 = std::min(t1, b);
  }
  return (t1 - t0) * d.norm() > 1e-9;
}

// The shortest path from s to x in [0, 100]^2 minus the hole (lo, hi)^2:
// straight, or through the hole's corners (a visibility graph).
double geodesic(const Vec2& s, const Vec2& x, double lo, double hi) {
  const std::vector<Vec2> nodes = {s, {lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}, x};
  std::vector<double> dist(nodes.size(), INFINITY);
  dist[0] = 0;
  std::vector<char> done(nodes.size(), 0);
  for (std::size_t round = 0; round < nodes.size(); ++round) {
    int v = -1;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (!done[i] && (v < 0 || dist[i] < dist[v])) v = static_cast<int>(i);
    done[v] = 1;
    for (std::size_t w = 0; w < nodes.size(); ++w)
      if (!done[w] && !crosses_box(nodes[v], nodes[w], lo, hi))
        dist[w] = std::min(dist[w], dist[v] + (nodes[w] - nodes[v]).norm());
  }
  return dist.back();
}

struct Holed {
  PlanarDomain domain;
  BackgroundMesh mesh;
};

// [0, 100]^2 with the hole [30, 70]^2, loops spaced 4, background spacing 5.
const Holed& holed() {
  static const Holed* h = [] {
    auto* h = new Holed;
    h->domain = testing::square_domain(100, UniformSizeField2(4));
    testing::add_polygon_loop(&h->domain, {{30, 30}, {30, 70}, {70, 70}, {70, 30}}, UniformSizeField2(4));
    auto m = build_background_mesh(h->domain, std::vector<double>(h->domain.points.size(), 4.0), UniformSizeField2(5),
                                   nullptr);
    EXPECT_TRUE(m.ok()) << m.status();
    h->mesh = *m;
    return h;
  }();
  return *h;
}

int nearest_point(const BackgroundMesh& m, const Vec2& p) {
  int best = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if ((m.points[i] - p).norm() < (m.points[best] - p).norm()) best = static_cast<int>(i);
  return best;
}

// Sizes along the mesh's edges only (Dijkstra on the edge graph), the
// march's result without its triangle updates.
std::vector<double> edge_graph_sizes(const BackgroundMesh& m, int source, double h0) {
  std::vector<std::vector<int>> next(m.points.size());
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) next[t[k]].push_back(t[(k + 1) % 3]), next[t[(k + 1) % 3]].push_back(t[k]);
  std::vector<double> h(m.points.size(), INFINITY);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  h[source] = h0;
  heap.emplace(h0, source);
  while (!heap.empty()) {
    const auto [hv, v] = heap.top();
    heap.pop();
    if (hv > h[v]) continue;
    for (int w : next[v]) {
      const double c = hv + kG * (m.points[w] - m.points[v]).norm();
      if (c < h[w]) h[w] = c, heap.emplace(c, w);
    }
  }
  return h;
}

TEST(MarchSizes, SizesGrowByLnBetaPerUnitOfGeodesicDistanceAroundAHole) {
  const BackgroundMesh& m = holed().mesh;
  const int source = nearest_point(m, {50, 0});
  const Vec2 s = m.points[source];
  const double h0 = 0.5;
  std::vector<double> h(m.points.size(), 1e6);
  h[source] = h0;
  ASSERT_TRUE(march_sizes(m, kG, &h).ok());
  const std::vector<double> graph = edge_graph_sizes(m, source, h0);
  double worst_over = 0, worst_under = 0, mean_march = 0, mean_graph = 0;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const double exact = h0 + kG * geodesic(s, m.points[v], 30, 70);
    worst_over = std::max(worst_over, h[v] / exact - 1);
    worst_under = std::max(worst_under, 1 - h[v] / exact);
    mean_march += (h[v] / exact - 1) / m.points.size();
    mean_graph += (graph[v] / exact - 1) / m.points.size();
    EXPECT_LE(h[v], graph[v] * (1 + 1e-12)) << v;
  }
  std::printf("[ figures  ] march around the hole, %zu vertices, against h0 + ln(beta) d_geodesic: worst +%.4f / "
              "-%.2g, mean +%.4f (edges alone: mean +%.4f)\n",
              m.points.size(), worst_over, worst_under, mean_march, mean_graph);
  // Paths inside the mesh are never shorter than the geodesic; the worst
  // excess is near the point source (7 from it), where a linear front is
  // coarsest; the triangle updates cut the edge graph's mean excess by more
  // than half (measured 0.021 against 0.064).
  EXPECT_LT(worst_under, 1e-9);
  EXPECT_LT(worst_over, 0.08);
  EXPECT_LT(mean_march, 0.5 * mean_graph);
  // Right behind the hole the straight line would cross it: the march goes
  // round (98.4 against 80).
  const int behind = nearest_point(m, {50, 80});
  const double straight = h0 + kG * (m.points[behind] - s).norm();
  EXPECT_GT(h[behind], straight * 1.15);
  EXPECT_NEAR(h[behind], h0 + kG * geodesic(s, m.points[behind], 30, 70), 0.03 * h[behind]);
}

// With a scale (a curved face's chart stretch) sizes grow by ln(beta) per
// unit of surface length: on [0, 100]^2 with scale e^(x/50) (an annulus
// chart's kind of stretch, along x), from a source at (0, 50), the surface
// distance along y = 50 is 50 (e^(x/50) - 1), and the sizes are surface
// sizes. A scale of 1 everywhere is the plain march, to the bit.
TEST(MarchSizes, WithAScaleSizesGrowByLnBetaPerUnitOfSurfaceLength) {
  const PlanarDomain d = testing::square_domain(100, UniformSizeField2(2.5));
  auto built = build_background_mesh(d, std::vector<double>(d.points.size(), 2.5), UniformSizeField2(2.5), nullptr);
  ASSERT_TRUE(built.ok()) << built.status();
  const BackgroundMesh& m = *built;
  const int source = nearest_point(m, {0, 50});
  const double h0 = 0.5;
  std::vector<double> plain(m.points.size(), 1e6), ones(m.points.size(), 1.0), scale(m.points.size());
  plain[source] = h0;
  for (std::size_t v = 0; v < m.points.size(); ++v) scale[v] = std::exp(m.points[v].x() / 50);
  std::vector<double> unit = plain, surface = plain;
  ASSERT_TRUE(march_sizes(m, kG, &plain).ok());
  ASSERT_TRUE(march_sizes(m, kG, &unit, nullptr, &ones).ok());
  EXPECT_EQ(unit, plain);
  ASSERT_TRUE(march_sizes(m, kG, &surface, nullptr, &scale).ok());
  int checked = 0;
  double worst = 0;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const Vec2& p = m.points[v];
    if (std::abs(p.y() - 50) > 2 || p.x() < 10) continue;
    const double exact = h0 + kG * 50 * (std::exp(p.x() / 50) - 1);
    worst = std::max(worst, std::abs(surface[v] / exact - 1));
    EXPECT_LT(surface[v], plain[v] * std::exp(p.x() / 50));  // grown on the surface, not in the plane
    ++checked;
  }
  std::printf("[ figures  ] march with scale e^(x/50): %d vertices along y = 50, worst relative error %.4f\n", checked,
              worst);
  EXPECT_GT(checked, 10);
  EXPECT_LT(worst, 0.05);
  std::vector<double> bad = ones;
  bad[3] = 0;
  std::vector<double> h = std::vector<double>(m.points.size(), 1.0);
  EXPECT_EQ(march_sizes(m, kG, &h, nullptr, &bad).code(), absl::StatusCode::kInvalidArgument);
}

TEST(MarchSizes, NeverAboveTheBoundsNorSteeperThanLnBeta) {
  const BackgroundMesh& m = holed().mesh;
  std::vector<double> h0(m.points.size());
  for (std::size_t v = 0; v < h0.size(); ++v)
    h0[v] = 2 + 10 * (0.5 + 0.5 * std::sin(0.37 * m.points[v].x()) * std::cos(0.23 * m.points[v].y()));
  std::vector<double> h = h0;
  ASSERT_TRUE(march_sizes(m, kG, &h).ok());
  int limited = 0;
  for (std::size_t v = 0; v < h.size(); ++v) {
    EXPECT_LE(h[v], h0[v]);
    limited += h[v] < h0[v];
  }
  EXPECT_GT(limited, 0);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      EXPECT_LE(std::abs(h[a] - h[b]), kG * (m.points[a] - m.points[b]).norm() * (1 + 1e-12) + 1e-12);
    }
}

// A structured n x n grid of unit squares (march_sizes reads points and
// triangles only).
BackgroundMesh grid(int n) {
  BackgroundMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.points.emplace_back(i, j);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int p = j * (n + 1) + i;
      m.triangles.push_back({p, p + 1, p + n + 2});
      m.triangles.push_back({p, p + n + 2, p + n + 1});
    }
  return m;
}

TEST(MarchSizes, TheLowerConeWins) {
  const BackgroundMesh m = grid(40);
  std::vector<double> h(m.points.size(), 100);
  const int a = 0, b = 40;  // (0, 0) and (40, 0)
  h[a] = 1, h[b] = 3;
  ASSERT_TRUE(march_sizes(m, 0.2, &h).ok());
  // Along the bottom edge the cones are exact: 1 + 0.2 x and 3 + 0.2 (40 - x)
  // meet at x = 25.
  for (int x = 0; x <= 40; ++x) EXPECT_NEAR(h[x], std::min(1 + 0.2 * x, 3 + 0.2 * (40 - x)), 1e-12) << x;
}

TEST(MarchSizes, BadInputIsInvalidArgumentAndCancellationIsHeard) {
  const BackgroundMesh m = grid(70);  // 5041 vertices: the token is polled
  const std::size_t n = m.points.size();
  std::vector<double> h(3, 1.0);
  absl::Status st = march_sizes(m, kG, &h);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(), "march_sizes: 3 sizes for " + std::to_string(n) + " points");
  h.assign(n, 1.0);
  EXPECT_EQ(march_sizes(m, 0, &h).message(), "march_sizes: gradient 0 (must be > 0)");
  EXPECT_EQ(march_sizes(m, std::nan(""), &h).code(), absl::StatusCode::kInvalidArgument);
  h[2] = -1;
  EXPECT_EQ(march_sizes(m, kG, &h).message(), "march_sizes: size -1 at point 2");
  h.assign(n, 1.0);
  CancelToken cancelled;
  cancelled.cancel();
  EXPECT_EQ(march_sizes(m, kG, &h, &cancelled).code(), absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace bicameral

// Tests for H-shock limiting (Borouchaki–Hecht–Frey) in Dijkstra order.
#include "core/sizing/hshock.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace bicameral {
namespace {

using Edges = std::vector<std::array<int, 2>>;

// The largest shock over all edges.
double worst_shock(const std::vector<Vec3>& pts, const Edges& edges, const std::vector<double>& h) {
  double worst = 1.0;
  for (const auto& e : edges) {
    if (e[0] == e[1]) continue;
    worst = std::max(worst, hshock(h[e[0]], h[e[1]], (pts[e[0]] - pts[e[1]]).norm()));
  }
  return worst;
}

// Reference: sweep every edge, cutting the larger end to the exact bound,
// until a sweep changes nothing (the O(E·D) method of the paper).
std::vector<double> brute_force(const std::vector<Vec3>& pts, const Edges& edges, std::vector<double> h,
                                double beta) {
  for (int sweep = 0; sweep < 100000; ++sweep) {
    bool changed = false;
    for (const auto& e : edges) {
      if (e[0] == e[1]) continue;
      const int small = h[e[0]] <= h[e[1]] ? e[0] : e[1];
      const int big = small == e[0] ? e[1] : e[0];
      const double bound = hshock_limit_size(h[small], (pts[e[0]] - pts[e[1]]).norm(), beta);
      if (h[big] > bound * (1 + 1e-14)) {
        h[big] = bound;
        changed = true;
      }
    }
    if (!changed) return h;
  }
  ADD_FAILURE() << "brute force did not settle";
  return h;
}

TEST(MetricLength, EqualSizesAndSeriesContinuity) {
  EXPECT_DOUBLE_EQ(metric_length(2.0, 2.0, 3.0), 1.5);
  // Closed form away from equality.
  const double ha = 1.0, hb = 3.0, len = 2.0;
  EXPECT_NEAR(metric_length(ha, hb, len), len * (ha - hb) / (ha * hb * std::log(ha / hb)), 1e-15);
  EXPECT_DOUBLE_EQ(metric_length(ha, hb, len), metric_length(hb, ha, len));
  // Across the series switch the value is smooth: the exact metric length
  // of h_a, h_a·e^t is |AB|(1 − e^{−t})/(h_a t).
  for (double t : {1e-12, 1e-8, 0.99e-4, 1.01e-4, 1e-3}) {
    const double exact = -std::expm1(-t) / t;
    EXPECT_NEAR(metric_length(1.0, std::exp(t), 1.0), exact, 1e-15) << t;
  }
}

TEST(HShock, MatchesDefinition) {
  const double ha = 1.0, hb = 3.0, len = 2.0;
  const double l = metric_length(ha, hb, len);
  EXPECT_NEAR(hshock(ha, hb, len), std::pow(3.0, 1.0 / l), 1e-12);
  EXPECT_DOUBLE_EQ(hshock(ha, hb, len), hshock(hb, ha, len));
  EXPECT_DOUBLE_EQ(hshock(2.0, 2.0, 1.0), 1.0);
  EXPECT_TRUE(std::isinf(hshock(1.0, 2.0, 0.0)));
  // Short edges: ln c ≈ |Δh|/|AB| (the Lipschitz limit).
  EXPECT_NEAR(std::log(hshock(1.0, 1.001, 0.01)), 0.1, 1e-3);
}

TEST(HShockLimitSize, BoundIsExactInTheNormalRegime) {
  for (double hs : {0.01, 0.1, 0.5, 1.0, 4.0, 100.0}) {
    for (double len : {1e-6, 0.01, 1.0, 10.0, 1000.0}) {
      for (double beta : {1.05, 1.4, 2.0}) {
        const double hb = hshock_limit_size(hs, len, beta);
        EXPECT_GE(hb, hs);
        const double c = hshock(hs, hb, len);
        const double k = len * std::log(beta) / hs;
        if (k <= 3.18) {
          // ln c can only be as exact as t = ln(hb/hs) is in doubles.
          EXPECT_NEAR(std::log(c), std::log(beta), 1e-13 + 1e-15 * hs / len) << hs << " " << len << " " << beta;
          EXPECT_GT(hshock(hs, hb * (1 + 1e-9), len), beta) << "not the largest";
        } else {
          EXPECT_LT(c, beta);  // the envelope is stricter than the raw bound
        }
      }
    }
  }
  EXPECT_DOUBLE_EQ(hshock_limit_size(2.0, 0.0, 1.4), 2.0);
}

TEST(HShockLimitSize, MonotoneEnvelopeAvoidsTheParadox) {
  // Non-decreasing in h_small over 12 decades, through the regime switch.
  double prev = 0;
  for (double hs = 1e-6; hs < 1e6; hs *= 1.01) {
    const double hb = hshock_limit_size(hs, 1.0, 1.4);
    EXPECT_GE(hb, prev * (1 - 1e-14)) << hs;
    EXPECT_LE(std::log(hshock(hs, hb, 1.0)), std::log(1.4) + 1e-13 + 1e-15 * hs) << hs;  // rounding, see header
    prev = hb;
  }
  // h_A = 0.01, |AB| = 1, beta = 1.4: the raw BHF bound would be ~3.3
  // (larger than for h_A = 0.1); the envelope gives 1.544·ln(1.4) = 0.52.
  EXPECT_NEAR(hshock(0.01, 3.2759, 1.0), 1.4, 1e-3);
  EXPECT_NEAR(hshock_limit_size(0.01, 1.0, 1.4), 1.5441386523708702 * std::log(1.4), 1e-12);
  EXPECT_LE(hshock_limit_size(0.01, 1.0, 1.4), hshock_limit_size(0.1, 1.0, 1.4));
}

TEST(HShockLimitSize, SingleGammaStepOvershootsButExactBoundDoesNot) {
  // h_A = 1, h_B = 3, |AB| = 1, beta = 1.4: the paper's h_B ← (β/c)·h_B.
  const double c = hshock(1.0, 3.0, 1.0);
  const double gamma_step = 1.4 / c * 3.0;
  EXPECT_NEAR(gamma_step, 0.687, 1e-3);
  EXPECT_LT(gamma_step, 1.0);  // below h_A: the order of the sizes flips
  const double exact = hshock_limit_size(1.0, 1.0, 1.4);
  EXPECT_NEAR(exact, 1.3389, 1e-4);
  EXPECT_NEAR(hshock(1.0, exact, 1.0), 1.4, 1e-12);
}

TEST(LimitHShock, PathGraphSpreadsFromTheSmallSize) {
  // 2001 vertices, spacing 0.01, a size 0.1 at the middle, 10 elsewhere.
  const int n = 2001;
  std::vector<Vec3> pts;
  Edges edges;
  for (int i = 0; i < n; ++i) pts.emplace_back(0.01 * i, 0, 0);
  for (int i = 0; i + 1 < n; ++i) edges.push_back({i, i + 1});
  std::vector<double> h(n, 10.0);
  h[1000] = 0.1;
  const double beta = 1.3;
  const absl::StatusOr<std::vector<double>> out = limit_hshock(pts, edges, h, beta);
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_DOUBLE_EQ((*out)[1000], 0.1);
  EXPECT_LE(worst_shock(pts, edges, *out), beta * (1 + 1e-9));
  for (int i = 0; i < n; ++i) {
    EXPECT_LE((*out)[i], h[i]);
    // Symmetric, and where limited each edge sits exactly at beta.
    EXPECT_NEAR((*out)[i], (*out)[n - 1 - i], 1e-12 * (*out)[i]);
    if (i > 1000 && (*out)[i] < 10.0) {
      EXPECT_NEAR(hshock((*out)[i - 1], (*out)[i], 0.01), beta, 1e-9);
    }
  }
  // The continuum limit: h(x) ≈ h0 + ln(beta)·|x − x0| (fine spacing).
  EXPECT_NEAR((*out)[1500], 0.1 + std::log(beta) * 5.0, 0.02);
  EXPECT_NEAR((*out)[1100], 0.1 + std::log(beta) * 1.0, 0.01);
}

TEST(LimitHShock, GradedInputIsUnchanged) {
  std::vector<Vec3> pts;
  Edges edges;
  for (int i = 0; i < 100; ++i) pts.emplace_back(i, 0, 0);
  for (int i = 0; i + 1 < 100; ++i) edges.push_back({i, i + 1});
  std::vector<double> h(100);
  for (int i = 0; i < 100; ++i) h[i] = 1.0 + 0.2 * i;  // shock ~1.2 < 1.5
  const absl::StatusOr<std::vector<double>> out = limit_hshock(pts, edges, h, 1.5);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(*out, h);
}

TEST(LimitHShock, RandomGraphsMatchBruteForceSweeps) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> coord(0.0, 10.0);
  std::uniform_real_distribution<double> logsize(std::log(0.05), std::log(20.0));
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 50 + trial * 10;
    std::vector<Vec3> pts;
    std::vector<double> h;
    for (int i = 0; i < n; ++i) {
      pts.emplace_back(coord(rng), coord(rng), trial % 2 ? coord(rng) : 0.0);
      h.push_back(std::exp(logsize(rng)));
    }
    Edges edges;
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int k = 0; k < 3 * n; ++k) edges.push_back({pick(rng), pick(rng)});  // incl. self-loops
    const double beta = 1.1 + 0.05 * trial;
    const absl::StatusOr<std::vector<double>> fast = limit_hshock(pts, edges, h, beta);
    ASSERT_TRUE(fast.ok()) << fast.status();
    const std::vector<double> ref = brute_force(pts, edges, h, beta);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR((*fast)[i], ref[i], 1e-11 * ref[i]) << "trial " << trial << " vertex " << i;
      EXPECT_LE((*fast)[i], h[i]);
    }
    EXPECT_LE(worst_shock(pts, edges, *fast), beta * (1 + 1e-9));
  }
}

TEST(LimitHShock, PlanarOverloadAgreesWith3d) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> p2;
  std::vector<Vec3> p3;
  std::vector<double> h;
  for (int i = 0; i < 200; ++i) {
    p2.emplace_back(u(rng), u(rng));
    p3.emplace_back(p2.back().x(), p2.back().y(), 0.0);
    h.push_back(0.01 + u(rng));
  }
  Edges edges;
  for (int i = 0; i < 200; ++i) edges.push_back({i, (i * 37 + 11) % 200});
  const auto a = limit_hshock(p2, edges, h, 1.2);
  const auto b = limit_hshock(p3, edges, h, 1.2);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
}

TEST(LimitHShock, RejectsBadInput) {
  const std::vector<Vec3> pts{{0, 0, 0}, {1, 0, 0}};
  const Edges e{{0, 1}};
  EXPECT_EQ(limit_hshock(pts, e, {1.0}, 1.4).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(limit_hshock(pts, e, {1.0, 0.0}, 1.4).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(limit_hshock(pts, e, {1.0, NAN}, 1.4).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(limit_hshock(pts, e, {1.0, 1.0}, 1.0).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(limit_hshock(pts, Edges{{0, 2}}, {1.0, 1.0}, 1.4).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(limit_hshock(std::vector<Vec3>{{0, NAN, 0}, {1, 0, 0}}, e, {1.0, 1.0}, 1.4).status().code(),
            absl::StatusCode::kInvalidArgument);
  // Coincident points must end up with equal sizes.
  const auto out = limit_hshock(std::vector<Vec3>{{0, 0, 0}, {0, 0, 0}}, e, {1.0, 5.0}, 1.4);
  ASSERT_TRUE(out.ok());
  EXPECT_DOUBLE_EQ((*out)[1], 1.0);
}

TEST(LimitHShock, MillionVertexGridRuns) {
  // 1000 x 1000 grid with diagonals, random sizes; no timing asserts, only
  // that it finishes and grades every edge.
  const int m = 1000;
  std::vector<Vec2> pts;
  pts.reserve(m * m);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m; ++i) pts.emplace_back(0.1 * i, 0.1 * j);
  }
  Edges edges;
  edges.reserve(3 * m * m);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m; ++i) {
      const int v = j * m + i;
      if (i + 1 < m) edges.push_back({v, v + 1});
      if (j + 1 < m) edges.push_back({v, v + m});
      if (i + 1 < m && j + 1 < m) edges.push_back({v, v + m + 1});
    }
  }
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.01, 5.0);
  std::vector<double> h(pts.size());
  for (double& x : h) x = u(rng);
  const auto out = limit_hshock(pts, edges, h, 1.3);
  ASSERT_TRUE(out.ok()) << out.status();
  double worst = 1.0;
  for (const auto& e : edges) {
    worst = std::max(worst, hshock((*out)[e[0]], (*out)[e[1]], (pts[e[0]] - pts[e[1]]).norm()));
  }
  EXPECT_LE(worst, 1.3 * (1 + 1e-9));
  for (std::size_t i = 0; i < h.size(); i += 997) EXPECT_LE((*out)[i], h[i]);
}

}  // namespace
}  // namespace bicameral

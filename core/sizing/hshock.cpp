// File: hshock.cpp
// H-shock of an edge, its exact bound, and the Dijkstra-order limiter.
#include "core/sizing/hshock.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace bicameral {
namespace {

// Below this |t| = |ln(h_b/h_a)| the closed forms lose digits to
// cancellation; the truncated series are then exact to ~t^4/720 < 1e-18.
constexpr double kSeriesBelow = 1e-4;

// The ratio exponent where the exact bound h_small·e^(t*) stops growing with
// h_small: d/dh [h e^(t*(K/h))] = 0 where ψ(t) = ψ'(t), i.e. t = 2(1 − e^(−t)).
// There ψ(t_c) = 2 t_c, and e^(t_c) ≈ 4.92 is the largest size ratio an edge
// can be asked to carry before the BHF measure turns paradoxical.
constexpr double kMonotoneT = 1.5936242600400401;
constexpr double kMonotoneK = 2.0 * kMonotoneT;

// (1 − e^(−t))/t, the metric length factor, for t >= 0 (Taylor series to t⁴
// below the switch: the next term is t⁵/720).
double one_minus_exp_over_t(double t) {
  if (t < kSeriesBelow) return 1.0 - t * (1.0 / 2 - t * (1.0 / 6 - t * (1.0 / 24 - t / 120)));
  return -std::expm1(-t) / t;
}

// ψ(t) = t²/(1 − e^(−t)) for t >= 0: ln(shock)·|AB|/h_small. The series is
// t·(1 + t/2 + t²/12 − t⁴/720 + ...), the Bernoulli generating function.
double psi(double t) {
  if (t < kSeriesBelow) return t * (1.0 + t * (0.5 + t / 12.0));
  return t * t / -std::expm1(-t);
}

// ψ'(t) for t >= 0.
double psi_prime(double t) {
  if (t < kSeriesBelow) return 1.0 + t * (1.0 + t / 4.0);
  const double d = -std::expm1(-t);
  return (2.0 * t * d - t * t * std::exp(-t)) / (d * d);
}

// Solves ψ(t) = k for t >= 0. ψ is increasing, ψ(t) >= t and ψ(t) >= t², so
// the root lies in [0, min(k, √k)]. Newton from the right end, falling back
// to bisection whenever a step leaves the bracket; the iteration count is
// bounded (quadratic convergence needs well under 10 steps in practice).
double solve_psi(double k) {
  if (!(k > 0.0)) return 0.0;
  if (std::isinf(k)) return k;
  double lo = 0.0;
  double hi = std::min(k, std::sqrt(k));
  double t = hi;
  constexpr int kMaxIterations = 200;
  for (int i = 0; i < kMaxIterations; ++i) {
    const double f = psi(t) - k;
    if (f == 0.0) return t;
    if (f > 0.0) hi = t; else lo = t;
    double next = t - f / psi_prime(t);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - t) <= 4.0 * std::numeric_limits<double>::epsilon() * t;
    t = next;
    if (converged || hi - lo <= std::numeric_limits<double>::epsilon() * hi) break;
  }
  return t;
}

template <class Point>
absl::Status check_graph(const std::vector<Point>& points, const std::vector<std::array<int, 2>>& edges,
                         const std::vector<double>& sizes, double beta) {
  if (!std::isfinite(beta) || beta <= 1.0) {
    return absl::InvalidArgumentError(absl::StrCat("limit_hshock: beta must be finite and > 1, got ", beta));
  }
  if (sizes.size() != points.size()) {
    return absl::InvalidArgumentError(absl::StrCat("limit_hshock: ", sizes.size(), " sizes for ",
                                                   points.size(), " points"));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat("limit_hshock: point ", i, " is not finite"));
    }
    if (!std::isfinite(sizes[i]) || sizes[i] <= 0.0) {
      return absl::InvalidArgumentError(
          absl::StrCat("limit_hshock: size ", i, " must be finite and > 0, got ", sizes[i]));
    }
  }
  const long long n = static_cast<long long>(points.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (int end : edges[e]) {
      if (end < 0 || end >= n) {
        return absl::InvalidArgumentError(
            absl::StrCat("limit_hshock: edge ", e, " has vertex index ", end, " outside [0, ", n, ")"));
      }
    }
  }
  return absl::OkStatus();
}

// Compressed adjacency: the neighbours of v are at [offset[v], offset[v+1]).
struct Adjacency {
  std::vector<std::size_t> offset;
  std::vector<int> neighbour;
  std::vector<double> length;
};

template <class Point>
Adjacency build_adjacency(const std::vector<Point>& points, const std::vector<std::array<int, 2>>& edges) {
  Adjacency adj;
  adj.offset.assign(points.size() + 1, 0);
  for (const auto& e : edges) {
    if (e[0] == e[1]) continue;
    ++adj.offset[e[0] + 1];
    ++adj.offset[e[1] + 1];
  }
  for (std::size_t v = 0; v < points.size(); ++v) adj.offset[v + 1] += adj.offset[v];
  adj.neighbour.resize(adj.offset.back());
  adj.length.resize(adj.offset.back());
  std::vector<std::size_t> fill(adj.offset.begin(), adj.offset.end() - 1);
  for (const auto& e : edges) {
    if (e[0] == e[1]) continue;
    const double len = (points[e[0]] - points[e[1]]).norm();
    adj.neighbour[fill[e[0]]] = e[1];
    adj.length[fill[e[0]]++] = len;
    adj.neighbour[fill[e[1]]] = e[0];
    adj.length[fill[e[1]]++] = len;
  }
  return adj;
}

template <class Point>
absl::StatusOr<std::vector<double>> limit_hshock_impl(const std::vector<Point>& points,
                                                      const std::vector<std::array<int, 2>>& edges,
                                                      std::vector<double> sizes, double beta) {
  if (absl::Status s = check_graph(points, edges, sizes, beta); !s.ok()) return s;
  const Adjacency adj = build_adjacency(points, edges);
  const std::size_t n = points.size();

  using Entry = std::pair<double, int>;  // (size when pushed, vertex)
  std::vector<Entry> initial;
  initial.reserve(n);
  for (std::size_t v = 0; v < n; ++v) initial.emplace_back(sizes[v], static_cast<int>(v));
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue(std::greater<Entry>(),
                                                                            std::move(initial));
  std::vector<char> settled(n, 0);
  // Every vertex is pushed once up front and at most once more per incident
  // edge end (a push follows a strict decrease from a settled neighbour).
  const std::size_t max_pops = n + adj.neighbour.size() + 1;
  for (std::size_t pops = 0; !queue.empty(); ++pops) {
    if (pops > max_pops) return absl::InternalError("limit_hshock: priority queue work bound exceeded");
    const auto [h, v] = queue.top();
    queue.pop();
    if (settled[v] || h != sizes[v]) continue;  // stale entry
    settled[v] = 1;
    for (std::size_t k = adj.offset[v]; k < adj.offset[v + 1]; ++k) {
      const int w = adj.neighbour[k];
      if (settled[w]) continue;
      const double bound = hshock_limit_size(h, adj.length[k], beta);
      if (sizes[w] > bound) {
        sizes[w] = bound;
        queue.emplace(bound, w);
      }
    }
  }
  return sizes;
}

}  // namespace

double metric_length(double h_a, double h_b, double length) {
  const double small = std::min(h_a, h_b);
  const double t = std::log(std::max(h_a, h_b) / small);
  return length * one_minus_exp_over_t(t) / small;
}

double hshock(double h_a, double h_b, double length) {
  const double small = std::min(h_a, h_b);
  const double t = std::log(std::max(h_a, h_b) / small);
  if (t == 0.0) return 1.0;
  if (length <= 0.0) return std::numeric_limits<double>::infinity();
  return std::exp(small / length * psi(t));
}

double hshock_limit_size(double h_small, double length, double beta) {
  if (length <= 0.0) return h_small;
  const double budget = length * std::log(beta);  // |AB| ln(beta)
  const double k = budget / h_small;
  if (k <= kMonotoneK) return h_small * std::exp(solve_psi(k));
  // Monotone envelope: for h_small below budget/K_c the exact bound would
  // grow again as h_small shrinks; hold it at its minimum instead, reached
  // at h_small = budget/K_c with ratio e^(t_c).
  return budget / kMonotoneK * std::exp(kMonotoneT);
}

absl::StatusOr<std::vector<double>> limit_hshock(const std::vector<Vec3>& points,
                                                 const std::vector<std::array<int, 2>>& edges,
                                                 std::vector<double> sizes, double beta) {
  return limit_hshock_impl(points, edges, std::move(sizes), beta);
}

absl::StatusOr<std::vector<double>> limit_hshock(const std::vector<Vec2>& points,
                                                 const std::vector<std::array<int, 2>>& edges,
                                                 std::vector<double> sizes, double beta) {
  return limit_hshock_impl(points, edges, std::move(sizes), beta);
}

}  // namespace bicameral

// File: place_nodes.cpp
// Adaptive quadrature of 1/h, rounding of the segment count, and inversion.
#include "core/sizing/place_nodes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace bicameral {
namespace {

// Accept a split when the halves agree with the whole to this relative
// accuracy: 5-point Gauss–Legendre is exact to degree 9, so smooth pieces
// reach it after a few levels.
constexpr double kRelativeTolerance = 1e-13;
// An interval is never split more than this many times (2^-50 of a piece is
// below the resolution of a double anyway) ...
constexpr int kMaxDepth = 50;
// ... and the whole integration evaluates h at most this often, so an h with
// jumps or noise costs bounded work and only loses accuracy.
constexpr long long kMaxEvaluations = 4'000'000;
// Newton steps per node; each step at least halves the bracket.
constexpr int kMaxNewtonSteps = 100;

// Calls h, remembers the first value that is not finite and > 0 and
// substitutes 1 so the numerics stay finite until the error is reported.
// Polls the cancel token by evaluations, not by nodes: one h may cost
// thousands of operations (the face pieces' chord field), so a count of
// nodes would leave seconds between polls under a sanitizer.
class CheckedSize {
 public:
  CheckedSize(const std::function<double(double)>& h, const CancelToken* cancel) : h_(h), cancel_(cancel) {}
  double operator()(double s) {
    ++evaluations_;
    if (cancel_ != nullptr && (evaluations_ & 511) == 0 && status_.ok()) status_ = cancel_->check();
    const double v = h_(s);
    if (std::isfinite(v) && v > 0.0) return v;
    if (status_.ok()) {
      status_ = absl::InvalidArgumentError(
          absl::StrCat("place_nodes: the size function returned ", v, " at s = ", s, "; sizes must be finite and > 0"));
    }
    return 1.0;
  }
  const absl::Status& status() const { return status_; }
  long long evaluations() const { return evaluations_; }

 private:
  const std::function<double(double)>& h_;
  const CancelToken* cancel_;
  absl::Status status_;
  long long evaluations_ = 0;
};

// ∫_a^b 1/h by 5-point Gauss–Legendre.
double gauss_legendre(CheckedSize& h, double a, double b) {
  static constexpr double kX[3] = {0.0, 0.5384693101056830910, 0.9061798459386639928};
  static constexpr double kW[3] = {128.0 / 225.0, 0.4786286704993664680, 0.2369268850561890875};
  const double mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  double sum = kW[0] / h(mid);
  for (int i = 1; i < 3; ++i) sum += kW[i] * (1.0 / h(mid - half * kX[i]) + 1.0 / h(mid + half * kX[i]));
  return sum * half;
}

// A sub-interval of the curve with its integral. A trusted leaf passed the
// accuracy test, so the quadrature is accurate on any part of it too; an
// untrusted one was accepted only because the work bound was reached.
struct Leaf {
  double a;
  double b;
  double integral;
  bool trusted;
};

// Adaptive bisection of [a, b]; appends the accepted leaves in order.
void integrate_piece(CheckedSize& h, double a, double b, std::vector<Leaf>& leaves) {
  struct Pending {
    double a, b, whole;
    int depth;
  };
  std::vector<Pending> stack{{a, b, gauss_legendre(h, a, b), 0}};
  // Depth-first, left half first, so leaves come out sorted; the stack never
  // holds more than kMaxDepth + 1 entries.
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const double m = 0.5 * (p.a + p.b);
    const double left = gauss_legendre(h, p.a, m);
    const double right = gauss_legendre(h, m, p.b);
    const double both = left + right;
    const bool accurate = std::abs(both - p.whole) <= kRelativeTolerance * std::abs(both);
    const bool exhausted = p.depth + 1 >= kMaxDepth || h.evaluations() >= kMaxEvaluations ||
                           !(m > p.a && m < p.b) || !h.status().ok();
    if (accurate || exhausted) {
      leaves.push_back({p.a, m, left, accurate});
      leaves.push_back({m, p.b, right, accurate});
      continue;
    }
    stack.push_back({m, p.b, right, p.depth + 1});
    stack.push_back({p.a, m, left, p.depth + 1});
  }
}

absl::Status check_options(double length, const std::function<double(double)>& h,
                           const NodePlacementOptions& options) {
  if (!std::isfinite(length) || length <= 0.0) {
    return absl::InvalidArgumentError(absl::StrCat("place_nodes: length must be finite and > 0, got ", length));
  }
  if (!h) return absl::InvalidArgumentError("place_nodes: the size function is empty");
  if (options.min_segments < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("place_nodes: min_segments must be >= 1, got ", options.min_segments));
  }
  if (options.max_segments < options.min_segments) {
    return absl::InvalidArgumentError(absl::StrCat("place_nodes: max_segments (", options.max_segments,
                                                   ") is below min_segments (", options.min_segments, ")"));
  }
  for (double b : options.breakpoints) {
    if (!std::isfinite(b)) return absl::InvalidArgumentError("place_nodes: a breakpoint is not finite");
  }
  return absl::OkStatus();
}

// The piece ends: 0, the breakpoints inside (0, L) sorted and unique, L.
std::vector<double> piece_ends(double length, const std::vector<double>& breakpoints) {
  std::vector<double> ends{0.0};
  for (double b : breakpoints) {
    if (b > 0.0 && b < length) ends.push_back(b);
  }
  ends.push_back(length);
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  return ends;
}

// n = max(min_segments, round(T)), then the parity fix.
absl::StatusOr<long long> segment_count(double total, const NodePlacementOptions& options) {
  if (!std::isfinite(total) || total > static_cast<double>(options.max_segments) + 1.0) {
    return absl::ResourceExhaustedError(absl::StrCat("place_nodes: the curve needs about ", total,
                                                     " segments, more than max_segments = ", options.max_segments));
  }
  long long n = std::max<long long>(options.min_segments, std::llround(total));
  if (options.even && n % 2 == 1) {
    const long long down = n - 1;
    const long long up = n + 1;
    const bool down_allowed = down >= 1 && down >= options.min_segments;
    const bool down_closer =
        down_allowed && std::abs(total / static_cast<double>(down) - 1.0) < std::abs(total / static_cast<double>(up) - 1.0);
    n = down_closer ? down : up;
  }
  if (n > options.max_segments) {
    return absl::ResourceExhaustedError(
        absl::StrCat("place_nodes: ", n, " segments exceed max_segments = ", options.max_segments));
  }
  return n;
}

// The s in [leaf.a, leaf.b] with ∫_{leaf.a}^{s} 1/h = target (0 <= target <= leaf.integral).
// On an untrusted leaf the quadrature of a part need not be monotone in s, so
// the linear guess is the answer there: it keeps the nodes in order.
double invert_in_leaf(CheckedSize& h, const Leaf& leaf, double target) {
  double lo = leaf.a;
  double hi = leaf.b;
  double s = leaf.integral > 0.0 ? leaf.a + (leaf.b - leaf.a) * std::clamp(target / leaf.integral, 0.0, 1.0)
                                 : 0.5 * (leaf.a + leaf.b);
  if (!leaf.trusted) return s;
  for (int i = 0; i < kMaxNewtonSteps; ++i) {
    const double f = gauss_legendre(h, leaf.a, s) - target;
    if (f == 0.0) break;
    if (f > 0.0) hi = s; else lo = s;
    double next = s - f * h(s);  // d/ds ∫ 1/h = 1/h(s)
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - s) <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(leaf.b);
    s = next;
    if (converged || !(hi > lo)) break;
  }
  return s;
}

}  // namespace

absl::StatusOr<std::vector<double>> place_nodes(double length, const std::function<double(double)>& h,
                                                const NodePlacementOptions& options) {
  if (absl::Status s = check_options(length, h, options); !s.ok()) return s;
  CheckedSize size(h, options.cancel);
  std::vector<Leaf> leaves;
  const std::vector<double> ends = piece_ends(length, options.breakpoints);
  for (std::size_t i = 0; i + 1 < ends.size(); ++i) integrate_piece(size, ends[i], ends[i + 1], leaves);
  if (!size.status().ok()) return size.status();

  std::vector<double> cumulative(leaves.size() + 1, 0.0);  // integral before leaf i
  for (std::size_t i = 0; i < leaves.size(); ++i) cumulative[i + 1] = cumulative[i] + leaves[i].integral;
  const double total = cumulative.back();
  absl::StatusOr<long long> count = segment_count(total, options);
  if (!count.ok()) return count.status();
  const long long n = *count;

  std::vector<double> nodes;
  std::vector<std::size_t> leaf_of;  // of each node placed by inversion
  nodes.reserve(static_cast<std::size_t>(n) + 1);
  nodes.push_back(0.0);
  leaf_of.push_back(0);
  std::size_t leaf = 0;
  for (long long k = 1; k < n; ++k) {
    if ((k & 255) == 0 && !size.status().ok()) return size.status();
    const double target = total * static_cast<double>(k) / static_cast<double>(n);
    // Targets increase, so the leaf pointer only moves forward.
    while (leaf + 1 < leaves.size() && cumulative[leaf + 1] <= target) ++leaf;
    nodes.push_back(invert_in_leaf(size, leaves[leaf], target - cumulative[leaf]));
    leaf_of.push_back(leaf);
  }
  nodes.push_back(length);
  if (!size.status().ok()) return size.status();
  // A leaf trusted on its halves' agreement can still hide a jump of h (a
  // size law's step between breakpoints): the quadrature of its parts is then
  // not monotone and Newton lands out of order (an edge of box.msh with a
  // 0.1 face control beside it: node 56 at 50.92 after node 55 at 53.26).
  // Such a leaf's nodes take the linear guess, which keeps them in order.
  std::vector<char> bad(leaves.size(), 0);
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if (nodes[i] > nodes[i - 1]) continue;
    if (i >= 2) bad[leaf_of[i - 1]] = 1;  // nodes 0 and n are the ends, placed by no leaf
    if (i + 1 < nodes.size()) bad[leaf_of[i]] = 1;
  }
  for (std::size_t i = 1; i + 1 < nodes.size(); ++i) {
    const Leaf& l = leaves[leaf_of[i]];
    if (!bad[leaf_of[i]]) continue;
    const double target = total * static_cast<double>(i) / static_cast<double>(n) - cumulative[leaf_of[i]];
    nodes[i] = l.integral > 0.0 ? l.a + (l.b - l.a) * std::clamp(target / l.integral, 0.0, 1.0) : 0.5 * (l.a + l.b);
  }
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if (!(nodes[i] > nodes[i - 1])) {
      return absl::InternalError(absl::StrCat("place_nodes: node ", i, " at s = ", nodes[i],
                                              " does not follow node ", i - 1, " at s = ", nodes[i - 1]));
    }
  }
  return nodes;
}

}  // namespace bicameral

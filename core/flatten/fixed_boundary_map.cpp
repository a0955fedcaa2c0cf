// File: fixed_boundary_map.cpp
// Weights per directed edge, accumulated triangle by triangle and merged by
// sorting; then one row per interior node, each a convex combination, and
// one LU factorisation for both chart coordinates.
#include "core/flatten/fixed_boundary_map.h"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "absl/strings/str_format.h"
#include "core/flatten/nested_dissection.h"

namespace bicameral {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The three weight families of row `row` for neighbour `col`, before
// normalisation (DMA 2002 §3, Floater 2003).
struct DirectedWeight {
  int row, col;
  double cotangent;   // cot of the angles opposite the edge (conformal)
  double authalic;    // cot of the angles at col, over |row col|²
  double mean_value;  // tan of half the angles at row, over |row col|
};

// Adds one triangle's share of the weights of its three edges. A triangle
// too thin for angles (below validate_surface's degeneracy bound, 1e-12 of
// its longest edge squared: only a virtual fan triangle can be) poisons its
// weights with NaN: the rows it touches then fall back to uniform weights.
void add_triangle_weights(const std::array<Vec3, 3>& p, const std::array<int, 3>& v,
                          std::vector<DirectedWeight>& out) {
  std::array<double, 3> angle;
  bool usable = true;
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
    const double cross = a.cross(b).norm();
    usable = usable && cross > 1e-12 * std::max(a.squaredNorm(), b.squaredNorm());
    angle[k] = std::atan2(cross, a.dot(b));
  }
  for (int k = 0; k < 3; ++k) {
    const int x = (k + 1) % 3, y = (k + 2) % 3;  // edge x-y, opposite corner k
    const double len2 = (p[y] - p[x]).squaredNorm(), len = std::sqrt(len2);
    const double cot_k = usable ? 1.0 / std::tan(angle[k]) : kNaN;
    const double cot_x = usable ? 1.0 / std::tan(angle[x]) : kNaN, cot_y = usable ? 1.0 / std::tan(angle[y]) : kNaN;
    const double tan_x = usable ? std::tan(0.5 * angle[x]) : kNaN, tan_y = usable ? std::tan(0.5 * angle[y]) : kNaN;
    out.push_back({v[x], v[y], cot_k, cot_y / len2, tan_x / len});
    out.push_back({v[y], v[x], cot_k, cot_x / len2, tan_y / len});
  }
}

std::vector<DirectedWeight> directed_weights(const FaceDisc& disc) {
  std::vector<DirectedWeight> w;
  w.reserve(6 * disc.triangles.size());
  for (const auto& t : disc.triangles)
    add_triangle_weights({disc.points[t[0]], disc.points[t[1]], disc.points[t[2]]}, t, w);
  std::sort(w.begin(), w.end(),
            [](const DirectedWeight& a, const DirectedWeight& b) { return std::tie(a.row, a.col) < std::tie(b.row, b.col); });
  std::size_t out = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (out > 0 && w[out - 1].row == w[i].row && w[out - 1].col == w[i].col) {
      w[out - 1].cotangent += w[i].cotangent;
      w[out - 1].authalic += w[i].authalic;
      w[out - 1].mean_value += w[i].mean_value;
    } else {
      w[out++] = w[i];
    }
  }
  w.resize(out);
  return w;
}

// Normalised weights of one row: the blend if all positive, else mean
// value, else uniform. Returns 0, 1 or 2 for the family used.
int row_weights(const DirectedWeight* begin, const DirectedWeight* end, const FixedBoundaryOptions& options,
                std::vector<double>& p) {
  const std::size_t n = static_cast<std::size_t>(end - begin);
  p.assign(n, 0.0);
  auto all_positive = [&] {
    return std::all_of(p.begin(), p.end(), [](double x) { return std::isfinite(x) && x > 0; });
  };
  if (!options.uniform) {
    const double lambda = std::clamp(options.conformal_weight, 0.0, 1.0);
    double sum_c = 0, sum_a = 0, sum_m = 0;
    for (const DirectedWeight* w = begin; w != end; ++w) sum_c += w->cotangent, sum_a += w->authalic, sum_m += w->mean_value;
    for (std::size_t i = 0; i < n; ++i)
      p[i] = (lambda > 0 ? lambda * begin[i].cotangent / sum_c : 0.0) +
             (lambda < 1 ? (1 - lambda) * begin[i].authalic / sum_a : 0.0);
    if (all_positive()) return 0;
    for (std::size_t i = 0; i < n; ++i) p[i] = begin[i].mean_value / sum_m;
    if (all_positive()) return 1;
  }
  p.assign(n, 1.0 / static_cast<double>(n));
  return 2;
}

// The outer loop on a circle whose perimeter is the loop's 3D length, by arc
// length, counter-clockwise (the face lies to the left of the loop).
void place_outer_loop(const FaceDisc& disc, std::vector<Vec2>& uv) {
  const auto& loop = disc.outer_loop;
  std::vector<double> arc(loop.size() + 1, 0.0);
  for (std::size_t i = 0; i < loop.size(); ++i)
    arc[i + 1] = arc[i] + (disc.points[loop[(i + 1) % loop.size()]] - disc.points[loop[i]]).norm();
  const double radius = arc.back() / (2 * M_PI);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const double theta = 2 * M_PI * arc[i] / arc.back();
    uv[loop[i]] = radius * Vec2(std::cos(theta), std::sin(theta));
  }
}

}  // namespace

absl::StatusOr<FixedBoundaryMap> fixed_boundary_map(const FaceDisc& disc, const FixedBoundaryOptions& options) {
  const int n = static_cast<int>(disc.points.size());
  FixedBoundaryMap out;
  out.uv.assign(n, Vec2::Zero());
  place_outer_loop(disc, out.uv);
  // Interior unknowns in nested-dissection order: the factorisation then
  // keeps that order (NaturalOrdering below); the matrix is diagonally
  // dominant, so partial pivoting does not reorder it.
  std::vector<int> unknown(n, -1);
  std::vector<bool> eliminate(n, true);
  for (int v : disc.outer_loop) eliminate[v] = false;
  int nu = 0;
  for (int v : nested_dissection(disc.points, disc.triangles, eliminate)) unknown[v] = nu++;

  const std::vector<DirectedWeight> w = directed_weights(disc);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(w.size() + static_cast<std::size_t>(nu));
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nu, 2);
  std::vector<double> p;
  for (std::size_t begin = 0, end = 0; begin < w.size(); begin = end) {
    for (end = begin; end < w.size() && w[end].row == w[begin].row;) ++end;
    const int row = unknown[w[begin].row];
    if (row < 0) continue;
    const int family = row_weights(&w[begin], &w[begin] + (end - begin), options, p);
    out.mean_value_rows += family == 1 && !options.uniform;
    out.uniform_rows += family == 2 && !options.uniform;
    triplets.emplace_back(row, row, 1.0);
    for (std::size_t k = begin; k < end; ++k) {
      const int col = unknown[w[k].col];
      if (col >= 0) triplets.emplace_back(row, col, -p[k - begin]);
      else rhs.row(row) += p[k - begin] * out.uv[w[k].col].transpose();
    }
  }
  Eigen::SparseMatrix<double> matrix(nu, nu);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  matrix.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::NaturalOrdering<int>> solver;
  solver.compute(matrix);
  if (solver.info() != Eigen::Success)
    return absl::InternalError(absl::StrFormat("face %d: the fixed-boundary system is singular", disc.face_id));
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite())
    return absl::InternalError(absl::StrFormat("face %d: the fixed-boundary solve failed", disc.face_id));
  for (int i = 0; i < n; ++i)
    if (unknown[i] >= 0) out.uv[i] = x.row(unknown[i]).transpose();
  return out;
}

}  // namespace bicameral

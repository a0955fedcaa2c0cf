// File: least_squares_conformal_map.cpp
// Each triangle is laid out isometrically in its own frame; the conformal
// residual of a piecewise-linear map on it is linear in the six chart
// coordinates of its nodes, so the energy is a sum of 6x6 blocks.
#include "core/flatten/least_squares_conformal_map.h"

#include <Eigen/SparseCholesky>
#include <array>
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/flatten/nested_dissection.h"

namespace bicameral {
namespace {

// Two outer-loop nodes about a diameter apart (two farthest-point sweeps):
// pins close together would leave the scale poorly determined.
std::array<int, 2> pick_pins(const FaceDisc& disc) {
  const auto& loop = disc.outer_loop;
  auto farthest_from = [&](int from) {
    int best = loop[0];
    double best_d = -1;
    for (int v : loop) {
      const double d = (disc.points[v] - disc.points[from]).squaredNorm();
      if (d > best_d) best_d = d, best = v;
    }
    return best;
  };
  const int b = farthest_from(loop[0]);
  const int a = farthest_from(b);
  return {a, b};
}

// The conformal residual's two coefficient rows over (u0, v0, u1, v1, u2, v2)
// for one triangle, times sqrt(area); false for a degenerate triangle.
bool residual_rows(const Vec3& p0, const Vec3& p1, const Vec3& p2, std::array<double, 6>& cx,
                   std::array<double, 6>& cy) {
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  const double l1 = e1.norm();
  const double twice_area = e1.cross(e2).norm();
  // Below validate_surface's degeneracy bound (area 1e-12 of the edge
  // squared) a triangle has no usable frame; only virtual fan triangles can
  // be that thin.
  if (!(l1 > 0) || !(twice_area > 1e-12 * l1 * l1)) return false;
  const std::array<Vec2, 3> q = {Vec2(0, 0), Vec2(l1, 0), Vec2(e2.dot(e1) / l1, twice_area / l1)};
  const double scale = 1.0 / std::sqrt(2.0 * twice_area);  // sqrt(A) / (2A)
  for (int k = 0; k < 3; ++k) {
    const Vec2 e = q[(k + 2) % 3] - q[(k + 1) % 3];  // edge opposite node k
    const double gx = -e.y(), gy = e.x();            // (2A) ∇φ_k = perp(e)
    cx[2 * k] = gy * scale, cx[2 * k + 1] = gx * scale;
    cy[2 * k] = -gx * scale, cy[2 * k + 1] = gy * scale;
  }
  return true;
}

}  // namespace

absl::StatusOr<std::vector<Vec2>> least_squares_conformal_map(const FaceDisc& disc) {
  const int n = static_cast<int>(disc.points.size());
  const auto [pa, pb] = pick_pins(disc);
  const double span = (disc.points[pb] - disc.points[pa]).norm();
  // Unknown 2i is u_i, 2i+1 is v_i; pinned ones are eliminated.
  std::vector<int> free_index(2 * static_cast<std::size_t>(n), -1);
  std::vector<double> pinned(2 * static_cast<std::size_t>(n), 0.0);
  pinned[2 * pb] = span;
  // Nodes in nested-dissection order, u and v of a node side by side: the
  // factorisation keeps that order (NaturalOrdering below).
  std::vector<bool> eliminate(n, true);
  eliminate[pa] = eliminate[pb] = false;
  int nf = 0;
  for (int v : nested_dissection(disc.points, disc.triangles, eliminate)) free_index[2 * v] = nf++, free_index[2 * v + 1] = nf++;

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(21 * disc.triangles.size());
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
  for (const auto& t : disc.triangles) {
    std::array<double, 6> cx, cy;
    if (!residual_rows(disc.points[t[0]], disc.points[t[1]], disc.points[t[2]], cx, cy)) continue;
    for (int r = 0; r < 6; ++r) {
      const int row = free_index[2 * t[r / 2] + r % 2];
      if (row < 0) continue;
      for (int c = 0; c < 6; ++c) {
        const int unknown = 2 * t[c / 2] + c % 2;
        const double k = cx[r] * cx[c] + cy[r] * cy[c];
        const int col = free_index[unknown];
        if (col < 0) rhs[row] -= k * pinned[unknown];
        else if (col <= row) triplets.emplace_back(row, col, k);  // lower half: LDLT reads only it
      }
    }
  }
  Eigen::SparseMatrix<double> matrix(nf, nf);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  triplets = {};
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> solver(matrix);
  if (solver.info() != Eigen::Success)
    return absl::InternalError(absl::StrFormat("face %d: the conformal system is singular", disc.face_id));
  const Eigen::VectorXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite())
    return absl::InternalError(absl::StrFormat("face %d: the conformal solve failed", disc.face_id));

  std::vector<Vec2> uv(n);
  for (int i = 0; i < n; ++i) {
    auto value = [&](int unknown) { return free_index[unknown] < 0 ? pinned[unknown] : x[free_index[unknown]]; };
    uv[i] = Vec2(value(2 * i), value(2 * i + 1));
  }
  return uv;
}

}  // namespace bicameral

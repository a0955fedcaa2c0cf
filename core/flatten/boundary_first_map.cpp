// File: boundary_first_map.cpp
// Written from the paper's formulas; no code was taken from the authors'
// implementation. A is positive semi-definite (A_ij = -(cot α + cot β)/2,
// rows sum to 0), so A restricted to the interior nodes is positive definite
// for a connected disc and LDLᵀ needs no pivoting.
#include "core/flatten/boundary_first_map.h"

#include <Eigen/SparseCholesky>
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/flatten/nested_dissection.h"

namespace bicameral {
namespace {

struct Split {
  std::vector<int> interior;  // #V index among interior unknowns, or -1
  std::vector<int> boundary;  // #V position in the outer loop, or -1
  int ni = 0;
};

// Interior unknowns numbered in nested-dissection order, so that the
// factorisation needs no ordering of its own (NaturalOrdering below).
Split split_nodes(const FaceDisc& disc) {
  Split s;
  s.interior.assign(disc.points.size(), -1);
  s.boundary.assign(disc.points.size(), -1);
  for (std::size_t k = 0; k < disc.outer_loop.size(); ++k) s.boundary[disc.outer_loop[k]] = static_cast<int>(k);
  std::vector<bool> eliminate(disc.points.size());
  for (std::size_t v = 0; v < disc.points.size(); ++v) eliminate[v] = s.boundary[v] < 0;
  for (int v : nested_dissection(disc.points, disc.triangles, eliminate)) s.interior[v] = s.ni++;
  return s;
}

// The cotangent Laplacian split into interior-interior and interior-
// boundary blocks, and every node's angle sum.
struct Laplacian {
  Eigen::SparseMatrix<double> ii, ib;
  std::vector<double> angle_sum;
};

Laplacian cotangent_laplacian(const FaceDisc& disc, const Split& s) {
  const int nb = static_cast<int>(disc.outer_loop.size());
  Laplacian out;
  out.angle_sum.assign(disc.points.size(), 0.0);
  std::vector<Eigen::Triplet<double>> ii, ib;
  ii.reserve(4 * 3 * disc.triangles.size());
  ib.reserve(2 * disc.outer_loop.size());
  auto add = [&](int a, int b, double w) {  // the a-row entries of edge a-b with weight w
    if (s.interior[a] < 0) return;
    ii.emplace_back(s.interior[a], s.interior[a], w);
    if (s.interior[b] >= 0) {
      if (s.interior[b] < s.interior[a]) ii.emplace_back(s.interior[a], s.interior[b], -w);  // LDLT reads the lower half
    }
    else ib.emplace_back(s.interior[a], s.boundary[b], -w);
  };
  for (const auto& t : disc.triangles) {
    const Vec3 p[3] = {disc.points[t[0]], disc.points[t[1]], disc.points[t[2]]};
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double cross = a.cross(b).norm(), dot = a.dot(b);
      out.angle_sum[t[k]] += std::atan2(cross, dot);
      // A triangle below validate_surface's degeneracy bound (only a virtual
      // fan triangle can be that thin) adds no weight: its edges keep those
      // of their other side.
      if (!(cross > 1e-12 * std::max(a.squaredNorm(), b.squaredNorm()))) continue;
      const double w = 0.5 * dot / cross;  // cot of the angle at k, half
      const int i = t[(k + 1) % 3], j = t[(k + 2) % 3];
      add(i, j, w), add(j, i, w);
    }
  }
  out.ii.resize(s.ni, s.ni);
  out.ii.setFromTriplets(ii.begin(), ii.end());
  out.ib.resize(s.ni, nb);
  out.ib.setFromTriplets(ib.begin(), ib.end());
  return out;
}

// Lays out the outer loop with turning angles `turn` and lengths `length`
// (edge k from node k to k+1), changing the lengths as little as possible
// (weighted by 1/length) so that the loop closes.
absl::StatusOr<std::vector<Vec2>> closed_loop(const std::vector<double>& turn, std::vector<double> length, int face_id) {
  const std::size_t nb = turn.size();
  std::vector<Vec2> tangent(nb);
  double phi = 0;
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  Vec2 gap = Vec2::Zero();
  for (std::size_t k = 0; k < nb; ++k) {
    if (k > 0) phi += turn[k];
    tangent[k] = Vec2(std::cos(phi), std::sin(phi));
    m += length[k] * tangent[k] * tangent[k].transpose();
    gap += length[k] * tangent[k];
  }
  const Vec2 lambda = m.inverse() * gap;
  std::vector<Vec2> out(nb, Vec2::Zero());
  for (std::size_t k = 0; k < nb; ++k) {
    length[k] *= 1.0 - tangent[k].dot(lambda);
    if (!(length[k] > 0))
      return absl::InternalError(absl::StrFormat("face %d: the flattened boundary cannot be closed", face_id));
    if (k + 1 < nb) out[k + 1] = out[k] + length[k] * tangent[k];
  }
  return out;
}

}  // namespace

absl::StatusOr<std::vector<Vec2>> boundary_first_map(const FaceDisc& disc) {
  const Split s = split_nodes(disc);
  const Laplacian lap = cotangent_laplacian(disc, s);
  const std::vector<int>& loop = disc.outer_loop;
  const int nb = static_cast<int>(loop.size());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> solver;
  if (s.ni > 0) {
    solver.compute(lap.ii);
    if (solver.info() != Eigen::Success)
      return absl::InternalError(absl::StrFormat("face %d: the cotangent Laplacian is singular", disc.face_id));
  }
  // 1-2. Scale factor with u = 0 on the loop, and the boundary's flat turning.
  Eigen::VectorXd defect(s.ni);
  for (std::size_t v = 0; v < disc.points.size(); ++v)
    if (s.interior[v] >= 0) defect[s.interior[v]] = 2 * M_PI - lap.angle_sum[v];
  const Eigen::VectorXd u = s.ni > 0 ? Eigen::VectorXd(solver.solve(-defect)) : Eigen::VectorXd();
  const Eigen::VectorXd flux = s.ni > 0 ? Eigen::VectorXd(lap.ib.transpose() * u) : Eigen::VectorXd::Zero(nb);
  std::vector<double> turn(nb), length(nb);
  for (int k = 0; k < nb; ++k) {
    turn[k] = M_PI - lap.angle_sum[loop[k]] + flux[k];
    length[k] = (disc.points[loop[(k + 1) % nb]] - disc.points[loop[k]]).norm();
  }
  auto curve = closed_loop(turn, std::move(length), disc.face_id);
  if (!curve.ok()) return curve.status();

  // 3. Harmonic extension of the loop's coordinates.
  std::vector<Vec2> uv(disc.points.size(), Vec2::Zero());
  Eigen::MatrixXd xb(nb, 2);
  for (int k = 0; k < nb; ++k) uv[loop[k]] = (*curve)[k], xb.row(k) = (*curve)[k].transpose();
  if (s.ni > 0) {
    const Eigen::MatrixXd xi = solver.solve(-(lap.ib * xb));
    if (solver.info() != Eigen::Success || !xi.allFinite() || !u.allFinite())
      return absl::InternalError(absl::StrFormat("face %d: the conformal solve failed", disc.face_id));
    for (std::size_t v = 0; v < disc.points.size(); ++v)
      if (s.interior[v] >= 0) uv[v] = xi.row(s.interior[v]).transpose();
  }
  return uv;
}

}  // namespace bicameral

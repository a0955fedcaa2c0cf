// File: flatten_face.cpp
// The attempts of flatten_face.h in order; the first one-to-one map wins.
#include "core/flatten/flatten_face.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "core/flatten/boundary_first_map.h"
#include "core/flatten/check_embedding.h"
#include "core/flatten/least_squares_conformal_map.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

// Above this many nodes the least-squares conformal attempt is skipped.
constexpr std::size_t kMaxLeastSquaresNodes = 30'000;

// Scales the chart so that the real triangles keep their total area (sizes
// in the chart are then about sizes on the surface) and centres it.
void normalise(const FaceDisc& disc, std::vector<Vec2>& uv) {
  double area3 = 0, area2 = 0;
  Vec2 centroid = Vec2::Zero();
  for (std::size_t t = 0; t < disc.real_triangles; ++t) {
    const auto& tri = disc.triangles[t];
    const Vec3 &a = disc.points[tri[0]], &b = disc.points[tri[1]], &c = disc.points[tri[2]];
    area3 += 0.5 * (b - a).cross(c - a).norm();
    const Vec2 &p = uv[tri[0]], &q = uv[tri[1]], &r = uv[tri[2]];
    const double a2 = 0.5 * ((q - p).x() * (r - p).y() - (q - p).y() * (r - p).x());
    area2 += a2;
    centroid += a2 * (p + q + r) / 3.0;
  }
  if (!(area2 > 0) || !(area3 > 0)) return;  // a folded map: check_embedding rejects it anyway
  centroid /= area2;
  const double scale = std::sqrt(area3 / area2);
  for (Vec2& q : uv) q = scale * (q - centroid);
}

}  // namespace

absl::StatusOr<Flattening> flatten_face(const Surface& surface, const TopoFace& face, const FlattenOptions& options) {
  Flattening out;
  BICAMERAL_ASSIGN_OR_RETURN(out.disc, make_face_disc(surface, face));
  auto reject = [&](const EmbeddingCheck& check) {
    out.rejected_flips += check.flipped;
    out.rejected_crossings += check.boundary_crossings;
  };
  if (options.try_free_boundary) {
    for (const FlattenMethod method : {FlattenMethod::kBoundaryFirst, FlattenMethod::kLeastSquaresConformal}) {
      // LSCM's coupled system costs ~8x the scalar one: it is only tried on
      // faces small enough for that to stay within a second or so.
      if (method == FlattenMethod::kLeastSquaresConformal && out.disc.points.size() > kMaxLeastSquaresNodes) continue;
      // A failed solve is not fatal: the next attempt may still succeed.
      auto uv = method == FlattenMethod::kBoundaryFirst ? boundary_first_map(out.disc) : least_squares_conformal_map(out.disc);
      if (!uv.ok()) continue;
      normalise(out.disc, *uv);  // before the check: what is checked is what is used
      const EmbeddingCheck check = check_embedding(*uv, out.disc);
      if (check.ok()) {
        out.uv = std::move(*uv);
        out.method = method;
        return out;
      }
      reject(check);
    }
  }
  FixedBoundaryOptions fixed = options.fixed;
  for (const FlattenMethod method : {FlattenMethod::kFixedBlend, FlattenMethod::kFixedUniform}) {
    fixed.uniform = method == FlattenMethod::kFixedUniform;
    BICAMERAL_ASSIGN_OR_RETURN(FixedBoundaryMap map, fixed_boundary_map(out.disc, fixed));
    normalise(out.disc, map.uv);
    const EmbeddingCheck check = check_embedding(map.uv, out.disc);
    if (check.ok()) {
      out.uv = std::move(map.uv);
      out.method = method;
      out.mean_value_rows = map.mean_value_rows;
      out.uniform_rows = map.uniform_rows;
      return out;
    }
    reject(check);
  }
  return absl::InternalError(absl::StrFormat(
      "face %d: every flattening folded (%d flipped triangles, %d boundary crossings over all attempts)", face.id,
      out.rejected_flips, out.rejected_crossings));
}

}  // namespace bicameral

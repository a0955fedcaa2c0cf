// File: mesh_residual.cpp
#include "core/residual/mesh_residual.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/status_macros.h"
#include "core/sizing/element_sizes.h"

namespace bicameral {
namespace {

// Appends one residual domain's mesh; its loop (and embedded) points are
// already in `out`, at the indices `global`.
void append_residual(const TriMesh2& m2, const std::vector<int>& global, ZonedMesh2& out) {
  std::vector<int> index(m2.points.size());
  for (std::size_t i = 0; i < m2.points.size(); ++i) {
    if (i < global.size()) {
      index[i] = global[i];
      continue;
    }
    index[i] = static_cast<int>(out.mesh.points.size());
    out.mesh.points.push_back(m2.points[i]);
    out.source_of_point.push_back(-1);
  }
  for (const auto& t : m2.triangles) {
    out.mesh.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
    out.zones.push_back(Zone::kResidual);
    out.pair_group.push_back(0);
  }
}

}  // namespace

absl::StatusOr<ResidualSizeField> ResidualSizing::field_for(const PlanarDomain& d) const {
  std::vector<double> sum(d.points.size(), 0.0);
  std::vector<int> count(d.points.size(), 0);
  for (const auto& loop : d.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const int a = loop[i], b = loop[(i + 1) % loop.size()];
      const double len = (d.points[a] - d.points[b]).norm();
      sum[a] += len, sum[b] += len, ++count[a], ++count[b];
    }
  std::vector<double> node_sizes(d.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i)
    node_sizes[i] = count[i] > 0 ? sum[i] / count[i] : analytic_.size_at(d.points[i]);
  if (chart_ != nullptr)
    return build_residual_size_field(d, node_sizes, &analytic_, surface_cap_, beta_, cancel_, sources_, chart_);
  return build_residual_size_field(d, node_sizes, &analytic_, cap_, beta_, cancel_, sources_);
}

ResidualSizing face_residual_sizing(const SizingRequest& sizing, const SizeField2& analytic,
                                    const std::vector<Vec2>& loop_points, const FaceChart& chart,
                                    const CancelToken* cancel, const SizeField2* geometric) {
  const double factor = triangle_size_factor(sizing.element_type);
  // The cap in chart units: the largest size asked for (s_g, or a reverse
  // control's coarser local size) at the most stretched loop node; the
  // analytic field caps it exactly everywhere.
  double largest = sizing.global_size;
  for (const LocalControl& c : sizing.local_controls)
    largest = std::max({largest, c.local_size, c.chamber_end_size});
  double min_stretch = 1.0;
  for (const Vec2& q : loop_points) min_stretch = std::min(min_stretch, chart.stretch_at(q));
  // In a quad face the bound holds for the quads: sizes and distances in
  // triangle units are `factor` times larger, so the gradient is too (beta^factor).
  const double beta = std::pow(sizing.beta > 1.0 ? sizing.beta : kDefaultBeta, factor);
  const double cap = factor * largest / std::max(min_stretch, 1e-12);
  if (chart.planar()) return ResidualSizing(analytic, cap, beta, cancel, geometric);
  return ResidualSizing(analytic, cap, beta, cancel, geometric, chart, factor * largest);
}

absl::Status mesh_residual(const std::vector<ResidualDomain>& domains, const ResidualSizing& sizing,
                           const FrontOptions& front, const CancelToken* cancel, ZonedMesh2& out) {
  for (const ResidualDomain& rd : domains) {
    BICAMERAL_ASSIGN_OR_RETURN(const ResidualSizeField size, sizing.field_for(rd.domain));
    BICAMERAL_ASSIGN_OR_RETURN(const TriMesh2 m2, mesh_planar_domain(rd.domain, size, front, cancel));
    append_residual(m2, rd.point_index, out);
  }
  return absl::OkStatus();
}

}  // namespace bicameral

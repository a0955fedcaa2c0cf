// File: mesh_residual.h
// Chamber II of one face: every residual domain the chambers leave (or the
// whole face when it has none) meshed by the front mesher with the residual
// H-shock size field (residual_size_field.h), appended to the face's mesh.
#pragma once

#include <cmath>
#include <vector>

#include "absl/status/statusor.h"
#include "core/chamber/residual_domains.h"
#include "core/flatten/face_chart.h"
#include "core/front/mesh_planar_domain.h"
#include "core/mesh/cancel.h"
#include "core/mesh/sizing_request.h"
#include "core/mesh/zoned_mesh2.h"
#include "core/residual/residual_size_field.h"

namespace bicameral {

// What each residual domain is meshed with: the spacing realized on its
// loops (boundary segments, chamber fronts) grown by the H-shock bound along
// geodesic paths inside the domain, never coarser than the analytic field.
class ResidualSizing {
 public:
  // @param[in] analytic  the request's field in the mesher's units (must outlive this)
  // @param[in] cap       the largest size asked for, in the mesher's units
  // @param[in] beta      the H-shock bound in the mesher's units
  // @param[in] sources   the geometric sizes in the mesher's units, or null
  ResidualSizing(const SizeField2& analytic, double cap, double beta, const CancelToken* cancel,
                 const SizeField2* sources = nullptr)
      : analytic_(analytic), sources_(sources), cap_(cap), beta_(beta), cancel_(cancel) {}
  // A curved face's: graded on the surface through `chart`, capped at
  // surface_cap there (cap is the chart's loosest bound, for the pieces).
  ResidualSizing(const SizeField2& analytic, double cap, double beta, const CancelToken* cancel,
                 const SizeField2* sources, const FaceChart& chart, double surface_cap)
      : analytic_(analytic), sources_(sources), cap_(cap), beta_(beta), cancel_(cancel), chart_(&chart),
        surface_cap_(surface_cap) {}

  // The field of one domain, from its loops' spacing (a node no loop uses
  // takes the analytic size).
  absl::StatusOr<ResidualSizeField> field_for(const PlanarDomain& d) const;

  double cap() const { return cap_; }
  // ln(beta): how fast the field may rise with distance.
  double gradient() const { return std::log(beta_); }

 private:
  const SizeField2& analytic_;
  const SizeField2* sources_;
  double cap_, beta_;
  const CancelToken* cancel_;
  const FaceChart* chart_ = nullptr;
  double surface_cap_ = 0;
};

// The residual sizing of a face meshed in `chart` with triangles of
// triangle_size_factor(sizing.element_type) times the element size.
// @param[in] analytic      the request's field in the chart, at triangle size
// @param[in] loop_points   the face's loop nodes in the chart
// @param[in] geometric     the geometric sizes in the chart at triangle size, or null
ResidualSizing face_residual_sizing(const SizingRequest& sizing, const SizeField2& analytic,
                                    const std::vector<Vec2>& loop_points, const FaceChart& chart,
                                    const CancelToken* cancel, const SizeField2* geometric = nullptr);

// Meshes each domain and appends its triangles (zone kResidual, pair group
// 0) and new points to `out`, whose points[rd.point_index[i]] are the
// domain's points.
// @return the errors of build_residual_size_field and mesh_planar_domain.
absl::Status mesh_residual(const std::vector<ResidualDomain>& domains, const ResidualSizing& sizing,
                           const FrontOptions& front, const CancelToken* cancel, ZonedMesh2& out);

}  // namespace bicameral

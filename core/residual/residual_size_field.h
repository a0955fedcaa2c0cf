// File: residual_size_field.h
// The size field of the residual chamber (DESIGN.md §4): the
// spacing realized at every loop node of the face's planar domain (boundary
// nodes, and chamber-loop nodes once chambers exist: each node carries its
// own spacing), s_g elsewhere, limited by the H-shock bound beta through its
// gradient form ln(beta):
//   h_res(x) = min( s_g, min over loop nodes y of ( h_y + ln(beta) · d(x, y) ) ),
// d the geodesic distance inside the face (march_sizes.h on a background
// mesh, background_mesh.h), so sizes do not leak across holes or slots or
// around re-entrant corners. The field the mesher sees is
//   h(x) = min( h_res(x), analytic(x) ),
// so the paper's staged rise around soft points (the analytic
// SourceSizeField) is kept wherever it asks for finer sizes.
//
// Look-ups are cheap whatever the number of sources: a cell grid gives a
// background triangle near x, a visibility walk finds the one holding x
// (cell lists when a hole blocks the walk), and the sizes of its corners
// are interpolated linearly. Thread-safe (no mutable state).
#pragma once

#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/cancel.h"
#include "core/mesh/planar_domain.h"
#include "core/flatten/face_chart.h"
#include "core/mesh/size_field.h"
#include "core/residual/background_mesh.h"

namespace bicameral {

class ResidualSizeField final : public SizeField2 {
 public:
  // min(limited residual size, analytic size) at p.
  double size_at(const Vec2& p) const override;
  // The limited residual size alone (no analytic field).
  double residual_size_at(const Vec2& p) const;
  const BackgroundMesh& background() const { return mesh_; }
  const std::vector<double>& background_sizes() const { return sizes_; }

 private:
  friend absl::StatusOr<ResidualSizeField> build_residual_size_field(const PlanarDomain&, const std::vector<double>&,
                                                                     const SizeField2*, double, double,
                                                                     const CancelToken*, const SizeField2*,
                                                                     const FaceChart*);
  void build_grid();
  int cell_x(double x) const;
  int cell_y(double y) const;
  double inside_margin(int t, const Vec2& p, int* exit) const;
  int locate(const Vec2& p) const;

  BackgroundMesh mesh_;
  std::vector<double> sizes_;  // #mesh_.points limited sizes
  const SizeField2* analytic_ = nullptr;
  double global_size_ = 1.0;
  double gradient_ = 1.0;  // ln(beta)
  // Cell lists: cells of side cell_ from origin_, nx_ by ny_; the triangles
  // meeting cell c are cell_items_[cell_start_[c] .. cell_start_[c + 1]).
  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> cell_start_;
  std::vector<int> cell_items_;
};

// Default H-shock bound when a request gives none (as SizingRequest::beta):
// a 40% size jump per element, g = ln 1.4 = 0.34.
inline constexpr double kDefaultBeta = 1.4;

// @param[in] domain       the face's planar domain (valid, see
//                         validate_planar_domain.h)
// @param[in] node_sizes   #domain.points: the spacing realized at each point
//                         (for a boundary node, the mean length of its two
//                         segments is the natural choice), > 0
// @param[in] analytic     optional analytic field (e.g. the face's
//                         SourceSizeField in 2D); must outlive the result;
//                         null = none
// @param[in] global_size  s_g > 0, the cap
// @param[in] beta         H-shock bound > 1 (kDefaultBeta when unset)
// @param[in] cancel       optional
// @param[in] sources      optional sizes the field starts from at every
//                         background vertex besides the loop nodes (the
//                         geometric sizes of curved faces), graded out at
//                         beta like the loops' spacing; null = none
// @param[in] chart        optional: the curved face's chart the domain lies
//                         in. The field is then graded on the surface
//                         (sizes and distances times chart->stretch_at,
//                         march_sizes' scale) and global_size is in surface
//                         units; sizes stay chart sizes. Graded in chart
//                         units, a long tube's annulus chart (scale varying
//                         e^5 times) gave 5 times the elements its sizes ask.
// @return the field; InvalidArgument (naming the value) for bad sizes,
//   s_g or beta, or a malformed domain; the cancel token's status.
absl::StatusOr<ResidualSizeField> build_residual_size_field(const PlanarDomain& domain,
                                                            const std::vector<double>& node_sizes,
                                                            const SizeField2* analytic, double global_size,
                                                            double beta, const CancelToken* cancel = nullptr,
                                                            const SizeField2* sources = nullptr,
                                                            const FaceChart* chart = nullptr);

}  // namespace bicameral

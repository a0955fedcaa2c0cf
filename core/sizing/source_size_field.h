// File: source_size_field.h
// The bicameral size at any point of the surface: each control's law of its
// distance from its source, combined (finest wins; see combined_size.h),
// s_g where no control reaches. Inside faces the distance is straight
// through space, which on a planar face is the in-plane distance; along the
// edges that carry a source, the boundary profile measures arc length
// instead (build_virtual_geometry.cpp), and both agree on straight edges.
//
// Look-ups are cheap however many controls there are: a uniform grid of
// cells over the sources' zones of influence lists, per cell, the controls
// whose reach (the distance beyond which a law is s_g) can touch it, so a
// query visits only those; a point outside every zone costs one cell test.
// The result is exactly the scan over all controls (min and max do not
// depend on the order, and candidates are tested with the same distance).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/geom/vec.h"
#include "core/mesh/size_field.h"
#include "core/sizing/edge_size_law.h"

namespace bicameral {

class SourceSizeField final : public SizeField3 {
 public:
  // @param[in] laws     one law per control
  // @param[in] sources  the source position of each control (same order)
  SourceSizeField(std::vector<EdgeSizeLaw> laws, std::vector<Vec3> sources, double global_size);

  double size_at(const Vec3& p) const override;
  double global_size() const { return global_size_; }
  // The finest size under s_g that the controls other than `control` ask
  // at p (+inf where none does): what a chamber of `control` must not be
  // coarser than, since the finer law wins where zones overlap.
  double finest_refining_without(const Vec3& p, std::size_t control) const;

 private:
  template <typename F>
  void visit_candidates(const Vec3& p, F&& test) const;  // test(k) for every control that may reach p
  void build_locator();

  std::vector<EdgeSizeLaw> laws_;
  std::vector<Vec3> sources_;
  std::vector<double> reach_;  // beyond this distance a law is s_g
  double global_size_;

  // The cell locator: cells of side cell_ from origin_, dims_ per axis;
  // the controls of cell c are cell_items_[cell_start_[c] .. cell_start_[c+1]).
  // Controls whose reach is not finite are in unbounded_ and always tested.
  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1.0;
  std::array<long long, 3> dims_{0, 0, 0};
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_items_;
  std::vector<std::uint32_t> unbounded_;
};

}  // namespace bicameral

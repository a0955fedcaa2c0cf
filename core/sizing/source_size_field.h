// File: source_size_field.h
// The bicameral size at any point of the surface: each control's law of its
// distance from its source, combined (finest wins; see combined_size.h),
// s_g where no control reaches. Inside faces the distance is straight
// through space, which on a planar face is the in-plane distance; along the
// edges that carry a source, the boundary profile measures arc length
// instead (build_virtual_geometry.cpp), and both agree on straight edges.
#pragma once

#include <vector>

#include "core/geom/vec.h"
#include "core/sizing/edge_size_law.h"

namespace bicameral {

class SourceSizeField {
 public:
  // @param[in] laws     one law per control
  // @param[in] sources  the source position of each control (same order)
  SourceSizeField(std::vector<EdgeSizeLaw> laws, std::vector<Vec3> sources, double global_size);

  double size_at(const Vec3& p) const;
  double global_size() const { return global_size_; }

 private:
  std::vector<EdgeSizeLaw> laws_;
  std::vector<Vec3> sources_;
  std::vector<double> reach_;  // beyond this distance a law is s_g
  double global_size_;
};

}  // namespace bicameral

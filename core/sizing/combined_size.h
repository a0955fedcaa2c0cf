// File: combined_size.h
// The size asked for at one point by several local controls at once.
#pragma once

#include <vector>

#include "core/sizing/edge_size_law.h"

namespace bicameral {

// Combines the edge size laws of several controls at one point.
//
// Each law is defined everywhere and tends to s_g far from its source, so a
// law is *active* at the point only where its size differs from s_g:
//   * refining laws (size < s_g there): the finest wins, fine = min of them;
//   * reverse laws (size > s_g there):  coarse = max of them;
//   * result = fine if any refining law is active, else coarse if any reverse
//     law is active, else global_size.
// So a reverse zone raises the size above s_g only where no refining law asks
// for something finer, and s_g itself is mixed in only as the far limit.
// Why max among reverse laws rather than min: each reverse law is continuous
// and tends to s_g, so their max is continuous; a min over only the active
// ones would jump where one of two overlapping reverse zones ends. Where a
// refining zone overlaps a reverse zone the result jumps from just below s_g
// to the reverse size at the edge of the refining zone; that conflict is the
// user's, and limit_hshock (hshock.h) grades it away by shrinking the coarse
// side, which keeps the refinement intact.
//
// @param[in] laws       #C list of laws (nullptr entries are ignored)
// @param[in] distances  #C list: distances[i] is the distance (or arc length)
//                       of the point from the source of laws[i]
// @param[in] global_size  s_g (> 0), the reference the laws tend to
// \pre laws.size() == distances.size(); extra entries of the longer list are
//      ignored. Every law is expected to share global_size.
// @return the combined size (> 0); global_size when no law is active.
double combined_size(const std::vector<const EdgeSizeLaw*>& laws,
                     const std::vector<double>& distances, double global_size);

// The same rule, one law's size at a time (no allocation, for hot queries).
class SizeCombiner {
 public:
  explicit SizeCombiner(double global_size) : global_(global_size), fine_(global_size), coarse_(global_size) {}
  void add(double h) {
    fine_ = h < fine_ ? h : fine_;
    coarse_ = h > coarse_ ? h : coarse_;
  }
  double result() const { return fine_ < global_ ? fine_ : coarse_; }

 private:
  double global_, fine_, coarse_;
};

}  // namespace bicameral

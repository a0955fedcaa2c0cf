// File: place_nodes.h
// Node placement on a curve (a sub-edge) from a size function (DESIGN.md §3):
// integrate 1/h along the curve, round the total T to a whole number of
// segments n, and put node k where the integral reaches k·T/n. Every segment
// then has the same length measured in the size metric, T/n ≈ 1.
#pragma once

#include <functional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/cancel.h"

namespace bicameral {

struct NodePlacementOptions {
  // At least this many segments (a closed curve needs 3). >= 1.
  int min_segments = 1;
  // Force an even segment count (all-quad faces need even loops): an odd n
  // becomes n+1 or n−1, whichever keeps T/n closer to 1 (n+1 on a tie, and
  // always n+1 if n−1 would fall below min_segments or to 0).
  bool even = false;
  // Arc lengths where h has kinks or jumps (e.g. R and 3R of an edge size
  // law). Integration pieces end there, so the smooth pieces converge fast.
  // Values outside (0, length) are ignored; order does not matter.
  std::vector<double> breakpoints;
  // Budget: more segments than this is ResourceExhausted. >= min_segments.
  int max_segments = 10'000'000;
  // Polled while nodes are placed (millions on a long edge); may be null.
  const CancelToken* cancel = nullptr;
};

// Places nodes on a curve of arc length `length` for the size h(s).
//
// The integral of 1/h is computed per piece (between breakpoints) by adaptive
// Gauss–Legendre quadrature (5 points, halves compared against the whole) to
// about 1e-12 relative on smooth pieces; refinement stops at a fixed depth
// and a fixed evaluation budget, so a wild h cannot hang it (it then loses
// accuracy, not termination). Nodes are found by safeguarded Newton on the
// same quadrature, a bounded number of steps each.
//
// @param[in] length  arc length L of the curve (finite, > 0)
// @param[in] h       size at arc length s in [0, L]; must return a finite
//                    value > 0 (called a bounded number of times)
// @param[in] options segment count constraints and breakpoints
// @return n+1 strictly increasing arc lengths, the first 0 and the last L;
//         InvalidArgument for a bad length, an empty h, h returning a value
//         that is not finite and > 0, min_segments < 1, max_segments <
//         min_segments or a non-finite breakpoint; ResourceExhausted if the
//         segment count would exceed max_segments; Internal if the positions
//         fail to increase strictly.
absl::StatusOr<std::vector<double>> place_nodes(double length, const std::function<double(double)>& h,
                                                const NodePlacementOptions& options);

}  // namespace bicameral

// File: edge_size_law.h
// The bicameral edge size law (DESIGN.md §3): the target element size along
// an edge as a function of the arc length x from a local control's source.
//
//   stage I    0 <= x <= R      the chamber size: constant s0, or a linear
//                               chamber function g from s0 to g(R)
//   stage II   R < x <= 3R      a smooth rise over 2R from s_R = g(R) to an
//                               end value s_e (parabolic, linear or geometric)
//   stage III  x > 3R           H-shock growth from s_e to the global size s_g
//
// The paper's law is written for refinement. With s_R the chamber size at R:
//   * refinement, s_R < s_g/2:   s_e = s_g/2, stage III climbs from s_g/2 to
//     s_g with the 1-D H-shock bound |dh/dx| <= ln(beta) (the continuum limit
//     of a beta-graded field, see hshock.h), so it reaches s_g at
//     3R + (s_g/2)/ln(beta);
//   * mild or reverse, s_R >= s_g/2:  s_e = s_g, stage II moves monotonically
//     from s_R to s_g (up for a mild control, DOWN for a reverse one, where
//     s_R > s_g) and stage III is the constant s_g. There is never an
//     overshoot below or above s_g.
// The "immediate" scheme has no stage II: from x = R the size moves straight
// toward s_g at slope ln(beta) (up for refinement, down for a reverse control)
// and stays at s_g once it gets there.
//
// Stage II is the paper's prescribed profile and is not itself limited by
// beta: for a very small R its slope can exceed ln(beta). Apply limit_hshock
// (hshock.h) to the sampled field where a strict bound is needed.
#pragma once

#include <optional>

#include "absl/status/statusor.h"

namespace bicameral {

// The profile of stage II between the same end values over the same 2R.
enum class StageTwoLaw {
  kParabolic,  // s_R + b·u² + c·u, c = (s_e − s_R)/(6R), b = c/R (the paper's)
  kLinear,     // s_R + (s_e − s_R)·u/(2R)
  kGeometric,  // s_R·(s_e/s_R)^(u/(2R))
};

// Whether stage II exists.
enum class TransitionScheme {
  kStaged,     // chamber, stage II over 2R, then H-shock growth
  kImmediate,  // chamber, then H-shock growth straight after R
};

struct EdgeSizeLawParams {
  double local_size = 0.0;   // s0 = s_l, the size at the source (> 0)
  double radius = 0.0;       // R, the radius of influence (> 0)
  double global_size = 0.0;  // s_g, the size far from the source (> 0)
  double beta = 1.4;         // H-shock bound of stage III (> 1)
  StageTwoLaw law = StageTwoLaw::kParabolic;
  TransitionScheme scheme = TransitionScheme::kStaged;
  // Optional chamber size function g over [0, R]: linear from local_size at
  // the source to chamber_end_size at R. Unset means g = local_size. (> 0)
  std::optional<double> chamber_end_size;
};

// The size law of one local control along the edges at its source. A plain
// value type: cheap to copy, immutable, safe to share between threads.
class EdgeSizeLaw {
 public:
  // Validates the parameters and precomputes the stage coefficients.
  // @param[in] params  the control (all sizes and lengths in model units)
  // @return InvalidArgument naming the bad field (non-finite, size or radius
  //         <= 0, beta <= 1, unknown enum value); otherwise the law.
  static absl::StatusOr<EdgeSizeLaw> create(const EdgeSizeLawParams& params);

  // The target size at arc length (or distance) x from the source.
  // @param[in] x  distance from the source, x >= 0; a negative or NaN x is
  //               evaluated at 0, +inf gives the far-field value s_g.
  // @return a size > 0, continuous in x.
  double size_at(double x) const;

  // Where stage II ends: 3R for kStaged, R for kImmediate.
  double stage_two_end() const;

  // The smallest x* such that size_at(x) == s_g for every x >= x*. For a
  // refining staged law this is 3R + (s_g − s_e)/ln(beta); for a mild or
  // reverse staged law it is 3R (or less when the chamber already ends at
  // s_g); for the immediate scheme R + |s_g − s_R|/ln(beta).
  double reaches_global_at() const;

  // The stage II end value s_e: s_g/2 for refinement, s_g otherwise; for
  // kImmediate (no stage II) it is s_R, the value at stage_two_end().
  double stage_two_end_size() const { return end_size_; }

  // The chamber size at R, where stage II starts.
  double chamber_size_at_radius() const { return radius_size_; }

  // The parabola's coefficients (meaningful for kParabolic and kStaged):
  // g(u) = s_R + b·u² + c·u for u = x − R in [0, 2R].
  double parabola_b() const { return b_; }
  double parabola_c() const { return c_; }

  const EdgeSizeLawParams& params() const { return params_; }

  // True when the law ever asks for a size above s_g (s_R or s0 > s_g).
  bool is_reverse() const;

 private:
  explicit EdgeSizeLaw(const EdgeSizeLawParams& params);

  double chamber_size(double x) const;
  double stage_two_size(double u) const;
  double hshock_growth(double from_size, double dx) const;

  EdgeSizeLawParams params_;
  double radius_size_ = 0.0;  // s_R = g(R)
  double end_size_ = 0.0;     // s_e
  double b_ = 0.0;
  double c_ = 0.0;
  double slope_ = 0.0;        // ln(beta)
};

}  // namespace bicameral

// File: quality_stats.h
// The quality and conformity numbers users read (DESIGN.md §7), for one face
// (measure_quality.h) or for a whole surface (merge_quality.h). Plain data;
// to_json (quality_json.h) turns it into the report.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "core/quality/histogram.h"
#include "core/quality/quantile_sketch.h"

namespace bicameral {

// One per-element metric summarised over the elements that have it.
struct MetricSummary {
  std::uint64_t count = 0;  // elements measured (non-degenerate ones)
  double min = 0.0;   // smallest value (0 when count is 0)
  // Nearest-rank 1st and 99th percentiles: the value of rank ceil(p·count) in
  // increasing order. Exact for one measured face; after merge_into they come
  // from `sketch` (see QualityStats::percentiles_exact).
  double p1 = 0.0;
  double mean = 0.0;  // arithmetic mean
  double p99 = 0.0;
  double max = 0.0;   // largest value (0 when count is 0)
  // Fine bins of every value, so that merged percentiles stay meaningful.
  QuantileSketch sketch;

  MetricSummary() = default;
  explicit MetricSummary(QuantileSketch s) : sketch(std::move(s)) {}
};

// Resolution of the merged percentiles (half of it is the worst error).
inline constexpr double kAnglePercentileBinDeg = 0.1;
inline constexpr double kUnitPercentileBin = 0.001;  // gamma, scaled Jacobian
// Aspect ratio bins are 0.1% wide (log scale): the ratio is unbounded.
inline const double kAspectPercentileLogBin = std::log(1.001);

struct TriangleQuality {
  // Definitions: triangle_metrics.h. Angles in degrees, the rest unitless.
  MetricSummary min_angle_deg{QuantileSketch(QuantileSketch::Scale::kLinear, kAnglePercentileBinDeg)};
  MetricSummary max_angle_deg{QuantileSketch(QuantileSketch::Scale::kLinear, kAnglePercentileBinDeg)};
  MetricSummary gamma{QuantileSketch(QuantileSketch::Scale::kLinear, kUnitPercentileBin)};
  MetricSummary aspect_ratio{QuantileSketch(QuantileSketch::Scale::kLog, kAspectPercentileLogBin)};
  // Minimum angle, 0..90° in 18 bins of 5°.
  Histogram min_angle_histogram{0.0, 90.0, 18};
  // Gamma, 0..1 in 20 bins of 0.05.
  Histogram gamma_histogram{0.0, 1.0, 20};
};

struct QuadQuality {
  // Definitions: quad_metrics.h. Angles in degrees, the SJ unitless.
  MetricSummary scaled_jacobian{QuantileSketch(QuantileSketch::Scale::kLinear, kUnitPercentileBin)};
  MetricSummary min_angle_deg{QuantileSketch(QuantileSketch::Scale::kLinear, kAnglePercentileBinDeg)};
  MetricSummary max_angle_deg{QuantileSketch(QuantileSketch::Scale::kLinear, kAnglePercentileBinDeg)};
  MetricSummary skew_deg{QuantileSketch(QuantileSketch::Scale::kLinear, kAnglePercentileBinDeg)};
  MetricSummary warp_deg{QuantileSketch(QuantileSketch::Scale::kLinear, kAnglePercentileBinDeg)};
  // Scaled Jacobian, −1..1 in 40 bins of 0.05.
  Histogram scaled_jacobian_histogram{-1.0, 1.0, 40};
};

// The unit-mesh test: an edge conforms when length / target(midpoint) lies in
// [1/√2, √2] (both ends included). Each unique edge counts once.
inline const double kConformityLow = 1.0 / std::sqrt(2.0);
inline const double kConformityHigh = std::sqrt(2.0);

struct ZoneConformity {
  std::uint64_t edges = 0;       // edges measured in this zone
  std::uint64_t conforming = 0;  // of which length / target is in [1/√2, √2]
  double share() const { return edges == 0 ? 0.0 : static_cast<double>(conforming) / static_cast<double>(edges); }
  // length / target over the zone's edges (unitless; 1 is on target);
  // 0 when edges is 0.
  double mean_ratio = 0.0;
  double min_ratio = 0.0;
  double max_ratio = 0.0;
};

// An edge used by a single element of a face: a CAD edge the neighbouring face
// shares, or the open boundary. Kept so that merge_into can count a shared
// edge once and compare the element sizes across it.
struct SeamEdge {
  double ratio = std::numeric_limits<double>::quiet_NaN();  // length/target, NaN if unsized
  double element_size = std::numeric_limits<double>::quiet_NaN();  // √area, NaN if degenerate
  bool chamber = false;  // the element is in a local chamber
};

struct QualityStats {
  std::uint64_t elements = 0;    // all elements, including degenerate ones
  std::uint64_t triangles = 0;
  std::uint64_t quads = 0;
  std::uint64_t inverted = 0;    // normal against the reference normal (must be 0)
  std::uint64_t degenerate = 0;  // zero area, coincident nodes, non-finite or
                                 // out-of-range node (must be 0)
  // Shape statistics over the non-degenerate elements (inverted ones count:
  // their shape is real; their orientation is reported above).
  TriangleQuality triangle;
  QuadQuality quad;

  // Elements in a local chamber (zone 1); the rest are residual.
  std::uint64_t chamber_elements = 0;

  // Size conformity. `chamber`: edges touching at least one element of a
  // local chamber; `far_field`: edges whose elements are all residual.
  ZoneConformity chamber;
  ZoneConformity far_field;
  // Edges left out of conformity because target(midpoint) was not a positive
  // finite size.
  std::uint64_t unsized_edges = 0;

  // Neighbour size ratio: over pairs of non-degenerate elements sharing an
  // edge, the largest max(s_a, s_b) / min(s_a, s_b), s = √area (unitless,
  // >= 1; 0 when there is no pair). An edge with three or more elements counts
  // as one pair of its largest and smallest element.
  std::uint64_t neighbour_pairs = 0;
  double max_neighbour_size_ratio = 0.0;

  // True while p1/p99 are exact (one measured face, or a merge into an empty
  // total); false once faces were merged, when they come from the sketches:
  // within 0.05° for angles, 0.0005 for gamma and SJ, 0.05% for aspect ratio.
  bool percentiles_exact = true;

  // Single-element edges by (smaller, larger) global node id: bookkeeping for
  // merge_into, not part of the report.
  absl::flat_hash_map<std::pair<std::int64_t, std::int64_t>, SeamEdge> seams;
};

}  // namespace bicameral

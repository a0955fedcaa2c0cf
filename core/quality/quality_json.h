// File: quality_json.h
// The quality report as JSON (the CLI's --report file and the summary log).
#pragma once

#include <nlohmann/json.hpp>

#include "core/quality/quality_stats.h"

namespace bicameral {

// Every key is always present (a missing element type gives zero counts and
// nulls), so consumers can rely on the layout:
//
// {
//   "elements", "triangles", "quads", "inverted", "degenerate": integers,
//   "percentiles": "exact" | "binned"      (QualityStats::percentiles_exact),
//   "triangle": {
//     "min_angle_deg", "max_angle_deg", "gamma", "aspect_ratio": SUMMARY,
//     "min_angle_histogram", "gamma_histogram": HISTOGRAM },
//   "quad": {
//     "scaled_jacobian", "min_angle_deg", "max_angle_deg", "skew_deg",
//     "warp_deg": SUMMARY,
//     "scaled_jacobian_histogram": HISTOGRAM },
//   "size_conformity": {
//     "low", "high": the conforming range of length/target, [1/√2, √2],
//     "chamber", "far_field": ZONE,
//     "unsized_edges": integer },
//   "neighbour_size_ratio": { "pairs": integer, "max": number | null }
// }
// SUMMARY   = { "count": integer, "min", "p1", "mean", "p99", "max": number,
//               all null when count is 0 }
// HISTOGRAM = { "lo", "hi", "bin_width": number, "counts": [integers] }
// ZONE      = { "edges", "conforming": integers, "share", "mean_ratio",
//               "min_ratio", "max_ratio": numbers, null when edges is 0 }
// Definitions and units: quality_stats.h. Seam bookkeeping is not reported.
nlohmann::json to_json(const QualityStats& s);

}  // namespace bicameral

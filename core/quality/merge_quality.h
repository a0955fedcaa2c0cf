// File: merge_quality.h
// Sums per-face quality statistics into the surface summary.
#pragma once

#include "core/quality/quality_stats.h"

namespace bicameral {

// Adds `face` to `total` as if both had been measured as one mesh.
//
// * Counts, min and max: exact. Means: weighted by their counts.
// * Histograms and percentile sketches: exact sums of the bins. p1/p99 are
//   then read from the merged sketch (resolution in quality_stats.h) and
//   `percentiles_exact` turns false, except that merging into an empty total
//   copies the face exactly.
// * Edges that two faces share (their seams, matched by global node ids) are
//   counted once, and the elements on both sides become a neighbour pair. A
//   shared edge that is in a chamber on one side only counts as chamber; its
//   ratio then leaves the far-field counts and mean, but a far-field min/max
//   it set stays (min/max cannot be undone) — the one inexact case.
void merge_into(QualityStats& total, const QualityStats& face);

}  // namespace bicameral

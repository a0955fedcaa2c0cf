// File: histogram.h
// A fixed-bin histogram for the quality report: the shape a user reads at a
// glance (e.g. "how many triangles have a minimum angle under 20°").
#pragma once

#include <cstdint>
#include <vector>

namespace bicameral {

// Bins of equal width over [lo, hi]: bin i holds values in
// [lo + i·w, lo + (i+1)·w), w = (hi − lo) / counts.size(); the last bin is
// closed on the right so that the ideal value (gamma = 1, SJ = 1) lands in it.
struct Histogram {
  double lo = 0.0;  // lower edge of the first bin (unit of the metric)
  double hi = 0.0;  // upper edge of the last bin (unit of the metric)
  std::vector<std::uint64_t> counts;  // number of elements per bin

  Histogram() = default;
  // `bins` >= 1 equal bins over [lo, hi]; \pre lo < hi.
  Histogram(double lo, double hi, int bins);

  double bin_width() const;
  std::uint64_t total() const;

  // Index of the bin that counts v (out-of-range values clamp to the end
  // bins), or -1 for NaN or a histogram without bins.
  int bin_of(double v) const;

  // Counts v in its bin. Values outside [lo, hi] go to the end bins (they are
  // still elements the user must see); NaN is ignored. No-op without bins.
  void add(double v);

  // Adds the counts of `other`. With the same layout this is exact; into an
  // empty (default) histogram it copies; with a different layout each of
  // other's bins is re-counted at its centre (an approximation, never a loss
  // of counts).
  void merge(const Histogram& other);
};

}  // namespace bicameral

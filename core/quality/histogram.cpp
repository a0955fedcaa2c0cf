// File: histogram.cpp
// Fixed-bin histogram (see histogram.h).
#include "core/quality/histogram.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bicameral {

Histogram::Histogram(double lo_in, double hi_in, int bins)
    : lo(lo_in), hi(hi_in), counts(static_cast<std::size_t>(std::max(bins, 1)), 0) {}

double Histogram::bin_width() const {
  return counts.empty() ? 0.0 : (hi - lo) / static_cast<double>(counts.size());
}

std::uint64_t Histogram::total() const {
  return std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
}

int Histogram::bin_of(double v) const {
  if (counts.empty() || std::isnan(v)) return -1;
  const double w = bin_width();
  // Compare in double before converting: a value far out of range must not
  // overflow the integer conversion.
  const double pos = w > 0.0 ? (v - lo) / w : 0.0;
  if (pos >= static_cast<double>(counts.size())) return static_cast<int>(counts.size()) - 1;
  if (pos > 0.0) return static_cast<int>(pos);
  return 0;
}

void Histogram::add(double v) {
  const int bin = bin_of(v);
  if (bin >= 0) ++counts[static_cast<std::size_t>(bin)];
}

void Histogram::merge(const Histogram& other) {
  if (other.counts.empty()) return;
  if (counts.empty()) {
    *this = other;
    return;
  }
  if (other.counts.size() == counts.size() && other.lo == lo && other.hi == hi) {
    for (std::size_t i = 0; i < counts.size(); ++i) counts[i] += other.counts[i];
    return;
  }
  const double w = other.bin_width();
  for (std::size_t i = 0; i < other.counts.size(); ++i) {
    const int bin = bin_of(other.lo + (static_cast<double>(i) + 0.5) * w);
    counts[static_cast<std::size_t>(bin)] += other.counts[i];
  }
}

}  // namespace bicameral

// File: quantile_sketch.h
// Percentiles that survive merging. A face's p1 is exact (an order statistic
// selected among its per-element values, see add_all_exact); the surface
// summary merges many faces and cannot keep every value, so each metric also
// carries this sketch: counts of values quantised to fine fixed-width bins.
// Only occupied bins are stored, so a face costs memory in proportion to the
// spread of its values, not to the metric's range.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace bicameral {

class QuantileSketch {
 public:
  // kLinear: bin k holds [k·w, (k+1)·w) (absolute resolution w).
  // kLog: bin k holds [e^(k·w), e^((k+1)·w)) (relative resolution e^w − 1);
  // for unbounded metrics such as the aspect ratio.
  enum class Scale { kLinear, kLog };

  QuantileSketch() = default;
  // \pre width > 0.
  QuantileSketch(Scale scale, double width) : scale_(scale), width_(width) {}

  // Counts every finite value (on a log scale, every positive finite value).
  void add_all(const std::vector<double>& values);

  // As add_all, and also returns the exact nearest-rank p-quantile (for each
  // p in `ps`, same order) among the values it counted, NaN if none. Each
  // value's bin is computed once; an order statistic is then selected among
  // the values of the one bin that holds its rank, which is exact and much
  // cheaper than nth_element over all values.
  std::vector<double> add_all_exact(const std::vector<double>& values, const std::vector<double>& ps);

  // Adds the counts of `other`. Exact with the same scale and width; otherwise
  // each of other's bins is re-counted at its centre.
  void merge(const QuantileSketch& other);

  std::uint64_t count() const { return count_; }
  Scale scale() const { return scale_; }
  double width() const { return width_; }

  // Nearest-rank p-quantile, 0 < p <= 1: the centre of the bin that holds the
  // value of rank ceil(p·count) (arithmetic centre on kLinear, geometric on
  // kLog), so the error is at most half a bin. NaN when empty.
  double quantile(double p) const;

  // Rank (1-based, in increasing order) of the nearest-rank p-quantile of n
  // values: ceil(p·n) clamped to [1, n]. \pre n >= 1.
  static std::uint64_t nearest_rank(double p, std::uint64_t n);

  // The bin a value falls in (its key), and for a rank 1 <= rank <= count()
  // the bin that holds the value of that rank together with the number of
  // values in lower bins. Lets a caller that still has the values find an
  // exact order statistic by selecting only within one bin.
  std::int64_t key_of(double v) const;
  struct RankBin {
    std::int64_t key = 0;
    std::uint64_t below = 0;
  };
  RankBin bin_of_rank(std::uint64_t rank) const;

 private:
  double centre_of(std::int64_t key) const;

  Scale scale_ = Scale::kLinear;
  double width_ = 1.0;
  std::uint64_t count_ = 0;
  // (bin key, count), strictly increasing keys, counts > 0.
  std::vector<std::pair<std::int64_t, std::uint64_t>> bins_;
};

}  // namespace bicameral

// File: quantile_sketch.cpp
// Sparse fixed-width bins for merged percentiles (see quantile_sketch.h).
#include "core/quality/quantile_sketch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bicameral {
namespace {

// Keys are clamped to ±2^50 so that the float → integer conversion is always
// defined; no metric of a mesh needs more bins than that.
constexpr double kKeyLimit = 1125899906842624.0;

// Sums the counts of equal keys in a key-sorted list.
void coalesce(std::vector<std::pair<std::int64_t, std::uint64_t>>& bins) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < bins.size(); ++i) {
    if (out > 0 && bins[out - 1].first == bins[i].first) {
      bins[out - 1].second += bins[i].second;
    } else {
      bins[out++] = bins[i];
    }
  }
  bins.resize(out);
}

}  // namespace

std::int64_t QuantileSketch::key_of(double v) const {
  const double t = scale_ == Scale::kLog ? std::log(v) : v;
  const double q = std::clamp(t / width_, -kKeyLimit, kKeyLimit);
  // floor() by truncation: std::floor is a library call on baseline x86-64
  // and this runs once per element and metric.
  auto k = static_cast<std::int64_t>(q);
  if (static_cast<double>(k) > q) --k;
  return k;
}

double QuantileSketch::centre_of(std::int64_t key) const {
  const double t = (static_cast<double>(key) + 0.5) * width_;
  return scale_ == Scale::kLog ? std::exp(t) : t;
}

void QuantileSketch::add_all(const std::vector<double>& values) { add_all_exact(values, {}); }

std::vector<double> QuantileSketch::add_all_exact(const std::vector<double>& values, const std::vector<double>& ps) {
  constexpr std::int64_t kSkipped = std::numeric_limits<std::int64_t>::min();
  std::vector<std::int64_t> keys(values.size(), kSkipped);
  std::uint64_t n = 0;
  std::int64_t lo = std::numeric_limits<std::int64_t>::max(), hi = kSkipped;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (!std::isfinite(v) || (scale_ == Scale::kLog && v <= 0.0)) continue;
    const std::int64_t k = keys[i] = key_of(v);
    lo = std::min(lo, k);
    hi = std::max(hi, k);
    ++n;
  }
  if (n == 0) return std::vector<double>(ps.size(), std::numeric_limits<double>::quiet_NaN());
  QuantileSketch part(scale_, width_);
  part.count_ = n;
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
  // A face's values usually fill a narrow band of bins: count them densely
  // (linear time). A wild spread falls back to sorting the keys.
  if (span <= std::max<std::uint64_t>(2 * n, 1u << 16)) {
    std::vector<std::uint64_t> dense(span, 0);
    for (std::int64_t k : keys) {
      if (k != kSkipped) ++dense[static_cast<std::size_t>(k - lo)];
    }
    for (std::size_t i = 0; i < dense.size(); ++i) {
      if (dense[i] != 0) part.bins_.emplace_back(lo + static_cast<std::int64_t>(i), dense[i]);
    }
  } else {
    for (std::int64_t k : keys) {
      if (k != kSkipped) part.bins_.emplace_back(k, 1);
    }
    std::sort(part.bins_.begin(), part.bins_.end());
    coalesce(part.bins_);
  }
  std::vector<double> exact, in_bin;
  for (double p : ps) {
    const RankBin bin = part.bin_of_rank(nearest_rank(p, n));
    in_bin.clear();
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] == bin.key) in_bin.push_back(values[i]);
    }
    const auto r = static_cast<std::ptrdiff_t>(nearest_rank(p, n) - bin.below - 1);
    std::nth_element(in_bin.begin(), in_bin.begin() + r, in_bin.end());
    exact.push_back(in_bin[static_cast<std::size_t>(r)]);
  }
  merge(part);
  return exact;
}

void QuantileSketch::merge(const QuantileSketch& other) {
  if (other.count_ == 0) return;
  std::vector<std::pair<std::int64_t, std::uint64_t>> theirs;
  if (other.scale_ == scale_ && other.width_ == width_) {
    theirs = other.bins_;
  } else {
    theirs.reserve(other.bins_.size());
    for (const auto& [key, n] : other.bins_) theirs.emplace_back(key_of(other.centre_of(key)), n);
    std::sort(theirs.begin(), theirs.end());
  }
  std::vector<std::pair<std::int64_t, std::uint64_t>> merged;
  merged.reserve(bins_.size() + theirs.size());
  std::merge(bins_.begin(), bins_.end(), theirs.begin(), theirs.end(), std::back_inserter(merged),
             [](const auto& a, const auto& b) { return a.first < b.first; });
  coalesce(merged);
  bins_ = std::move(merged);
  count_ += other.count_;
}

std::uint64_t QuantileSketch::nearest_rank(double p, std::uint64_t n) {
  const double r = std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(n));
  return std::clamp<std::uint64_t>(static_cast<std::uint64_t>(r), 1, n);
}

QuantileSketch::RankBin QuantileSketch::bin_of_rank(std::uint64_t rank) const {
  std::uint64_t below = 0;
  for (const auto& [key, n] : bins_) {
    if (below + n >= rank) return {key, below};
    below += n;
  }
  return bins_.empty() ? RankBin{} : RankBin{bins_.back().first, below - bins_.back().second};
}

double QuantileSketch::quantile(double p) const {
  if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
  return centre_of(bin_of_rank(nearest_rank(p, count_)).key);
}

}  // namespace bicameral

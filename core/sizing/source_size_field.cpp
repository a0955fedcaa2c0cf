// File: source_size_field.cpp
#include "core/sizing/source_size_field.h"

#include <algorithm>
#include <cmath>

#include "core/sizing/combined_size.h"

namespace bicameral {
namespace {

// At most this many cells per control (and never fewer than needed for one
// control per cell): memory stays linear in the controls whatever their
// spread. Cells are at least as large as the largest finite reach.
constexpr double kCellsPerControl = 64.0;
constexpr double kMinCells = 4096.0;

}  // namespace

SourceSizeField::SourceSizeField(std::vector<EdgeSizeLaw> laws, std::vector<Vec3> sources, double global_size)
    : laws_(std::move(laws)), sources_(std::move(sources)), global_size_(global_size) {
  for (const EdgeSizeLaw& law : laws_) reach_.push_back(law.reaches_global_at());
  build_locator();
}

void SourceSizeField::build_locator() {
  const std::size_t n = std::min(laws_.size(), sources_.size());
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  double max_reach = 0;
  std::vector<std::uint32_t> bounded;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(reach_[k] > 0)) continue;  // never active (d < reach is false for every d >= 0)
    if (!std::isfinite(reach_[k]) || !sources_[k].allFinite()) {
      unbounded_.push_back(static_cast<std::uint32_t>(k));
      continue;
    }
    bounded.push_back(static_cast<std::uint32_t>(k));
    lo = lo.cwiseMin(sources_[k] - Vec3::Constant(reach_[k]));
    hi = hi.cwiseMax(sources_[k] + Vec3::Constant(reach_[k]));
    max_reach = std::max(max_reach, reach_[k]);
  }
  if (bounded.empty()) return;
  // Pad the box so that rounding at its faces never drops a candidate.
  const double pad = 1e-9 * std::max({max_reach, (hi - lo).maxCoeff(), lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()});
  lo -= Vec3::Constant(pad);
  hi += Vec3::Constant(pad);
  const Vec3 extent = hi - lo;
  const double budget = std::max(kMinCells, kCellsPerControl * static_cast<double>(bounded.size()));
  cell_ = max_reach;
  auto cells_for = [&](double c) {
    double total = 1;
    for (int a = 0; a < 3; ++a) total *= std::floor(extent[a] / c) + 1;
    return total;
  };
  while (cells_for(cell_) > budget) cell_ *= 2;
  origin_ = lo;
  for (int a = 0; a < 3; ++a) dims_[a] = static_cast<long long>(std::floor(extent[a] / cell_)) + 1;
  const std::size_t cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
  // Counting sort of (cell, control) pairs into CSR arrays.
  auto cell_range = [&](std::uint32_t k, std::array<long long, 3>& a0, std::array<long long, 3>& a1) {
    for (int a = 0; a < 3; ++a) {
      a0[a] = std::clamp(static_cast<long long>(std::floor((sources_[k][a] - reach_[k] - pad - origin_[a]) / cell_)),
                         0LL, dims_[a] - 1);
      a1[a] = std::clamp(static_cast<long long>(std::floor((sources_[k][a] + reach_[k] + pad - origin_[a]) / cell_)),
                         0LL, dims_[a] - 1);
    }
  };
  auto for_each_cell = [&](auto&& visit) {
    for (std::uint32_t k : bounded) {
      std::array<long long, 3> a0, a1;
      cell_range(k, a0, a1);
      for (long long z = a0[2]; z <= a1[2]; ++z)
        for (long long y = a0[1]; y <= a1[1]; ++y)
          for (long long x = a0[0]; x <= a1[0]; ++x)
            visit(static_cast<std::size_t>((z * dims_[1] + y) * dims_[0] + x), k);
    }
  };
  cell_start_.assign(cells + 1, 0);
  for_each_cell([&](std::size_t c, std::uint32_t) { ++cell_start_[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(cell_start_[cells]);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for_each_cell([&](std::size_t c, std::uint32_t k) { cell_items_[fill[c]++] = k; });
}

template <typename F>
void SourceSizeField::visit_candidates(const Vec3& p, F&& test) const {
  for (std::uint32_t k : unbounded_) test(k);
  if (cell_start_.empty()) return;
  long long idx[3];
  for (int a = 0; a < 3; ++a) {
    const double t = (p[a] - origin_[a]) / cell_;
    if (!(t >= 0 && t < static_cast<double>(dims_[a]))) return;  // false for NaN
    idx[a] = std::min(static_cast<long long>(t), dims_[a] - 1);
  }
  const std::size_t c = static_cast<std::size_t>((idx[2] * dims_[1] + idx[1]) * dims_[0] + idx[0]);
  for (std::uint32_t i = cell_start_[c]; i < cell_start_[c + 1]; ++i) test(cell_items_[i]);
}

double SourceSizeField::size_at(const Vec3& p) const {
  SizeCombiner combiner(global_size_);
  visit_candidates(p, [&](std::uint32_t k) {
    const double d = (p - sources_[k]).norm();
    if (d < reach_[k]) combiner.add(laws_[k].size_at(d));
  });
  return combiner.result();
}

double SourceSizeField::finest_refining_without(const Vec3& p, std::size_t control) const {
  double fine = INFINITY;
  visit_candidates(p, [&](std::uint32_t k) {
    if (k == control) return;
    const double d = (p - sources_[k]).norm();
    if (d < reach_[k]) {
      const double h = laws_[k].size_at(d);
      if (h < global_size_) fine = std::min(fine, h);
    }
  });
  return fine;
}

}  // namespace bicameral

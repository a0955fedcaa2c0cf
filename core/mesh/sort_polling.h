// File: sort_polling.h
// std::sort that polls a cancel token: a sort of millions of items (the
// boundary of a face 7.8 million units long) runs for seconds with no loop
// of ours to poll in. Sorted in runs, then merged pairwise, polling between
// runs and merges: a cancel stops it within one merge.
#pragma once

#include <algorithm>
#include <cstddef>

#include "absl/status/status.h"
#include "core/mesh/cancel.h"

namespace bicameral {

// Sorts [first, last) by `less` (not stable); Cancelled/DeadlineExceeded
// from the token (may be null) leave the range permuted, not sorted.
template <class It, class Less>
absl::Status sort_polling(It first, It last, Less less, const CancelToken* cancel) {
  constexpr std::ptrdiff_t kRun = 1 << 15;
  const std::ptrdiff_t n = last - first;
  if (cancel == nullptr || n <= kRun) {
    std::sort(first, last, less);
    return absl::OkStatus();
  }
  for (std::ptrdiff_t i = 0; i < n; i += kRun) {
    if (absl::Status st = cancel->check(); !st.ok()) return st;
    std::sort(first + i, first + std::min(n, i + kRun), less);
  }
  for (std::ptrdiff_t width = kRun; width < n; width *= 2)
    for (std::ptrdiff_t i = 0; i + width < n; i += 2 * width) {
      if (absl::Status st = cancel->check(); !st.ok()) return st;
      std::inplace_merge(first + i, first + i + width, first + std::min(n, i + 2 * width), less);
    }
  return absl::OkStatus();
}

}  // namespace bicameral

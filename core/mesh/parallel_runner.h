// File: parallel_runner.h
// How a stage below the pipeline may split a loop over threads without
// knowing the thread pool: the pipeline hands it parallel_within (a face
// job's arena), the CLI parallel_for_each with its --threads. Callers
// split their work into blocks fixed by the data, never by the thread
// count, and combine them in order, so the result is the same for any
// runner, and for none.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>

namespace bicameral {

// Runs body(0) .. body(count - 1), possibly concurrently, and returns when
// all are done.
using ParallelRunner = std::function<void(int count, const std::function<void(int)>& body)>;

// With `run` empty, in order on the calling thread.
inline void run_blocks(const ParallelRunner& run, int count, const std::function<void(int)>& body) {
  if (run) {
    run(count, body);
  } else {
    for (int i = 0; i < count; ++i) body(i);
  }
}

// Items [0, n) in blocks of `block` items, `batch` blocks at a time: first
// work(slot, lo, hi) for every block of the batch on the runner, then
// consume(slot, lo, hi) for them in order on the calling thread. `slot` is
// the block's place in its batch (0 .. batch - 1), so that per-block buffers
// are reused from batch to batch. Stops before a batch (other than the
// first) when `stop` (may be empty) says so. Blocks are fixed by n alone,
// so whatever consume accumulates does not depend on the runner.
template <class Work, class Consume>
void run_in_order(const ParallelRunner& run, std::size_t n, std::size_t block, std::size_t batch, Work&& work,
                  Consume&& consume, const std::function<bool()>& stop = {}) {
  for (std::size_t first = 0; first < n; first += block * batch) {
    if (first > 0 && stop && stop()) return;
    const std::size_t blocks = std::min(batch, (n - first + block - 1) / block);
    auto range = [&](std::size_t slot, std::size_t* lo, std::size_t* hi) {
      *lo = first + slot * block;
      *hi = std::min(n, *lo + block);
    };
    run_blocks(run, static_cast<int>(blocks), [&](int slot) {
      std::size_t lo, hi;
      range(static_cast<std::size_t>(slot), &lo, &hi);
      work(static_cast<std::size_t>(slot), lo, hi);
    });
    for (std::size_t slot = 0; slot < blocks; ++slot) {
      std::size_t lo, hi;
      range(slot, &lo, &hi);
      consume(slot, lo, hi);
    }
  }
}

}  // namespace bicameral

// File: parallel_within.cpp
#include "core/pipeline/parallel_within.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace bicameral {

void parallel_within(int count, const std::function<void(int)>& body) {
  if (count <= 0) return;
#if defined(__SANITIZE_THREAD__)
  // Plain threads taking items from a shared counter (see parallel_for_each).
  const int workers = std::min(count, static_cast<int>(std::max(2u, std::thread::hardware_concurrency())));
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (int i = next++; i < count; i = next++) body(i);
    });
  for (std::thread& t : pool) t.join();
#else
  // Isolated: while it waits for the pieces, the face job's thread takes
  // only this loop's items, never another face job queued in the arena.
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, count, 1),
                      [&](const tbb::blocked_range<int>& range) {
                        for (int i = range.begin(); i < range.end(); ++i) body(i);
                      },
                      tbb::simple_partitioner());
  });
#endif
}

}  // namespace bicameral

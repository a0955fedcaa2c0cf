// File: thread_runner.h
// A ParallelRunner for tests: every item on its own std::thread, all at
// once, so blocks finish in any order.
#pragma once

#include <thread>
#include <vector>

#include "core/mesh/parallel_runner.h"

namespace bicameral::testing {

inline ParallelRunner thread_per_item() {
  return [](int count, const std::function<void(int)>& body) {
    std::vector<std::thread> threads;
    for (int i = 0; i < count; ++i) threads.emplace_back(body, i);
    for (std::thread& t : threads) t.join();
  };
}

}  // namespace bicameral::testing

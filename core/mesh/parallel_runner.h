// File: parallel_runner.h
// How a stage below the pipeline may split a loop over threads without
// knowing the thread pool: the pipeline hands it parallel_within (a face
// job's arena), the CLI parallel_for_each with its --threads. Callers
// split their work into blocks fixed by the data, never by the thread
// count, and combine them in order, so the result is the same for any
// runner, and for none.
#pragma once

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

}  // namespace bicameral

// File: parallel_within.h
// Parallel work inside one face job (the pieces of a large face): it runs in
// the caller's TBB arena, the CLI's per-call arena or the server's face
// pool, so it takes that arena's idle workers and never more threads than
// the arena has; with one thread (--threads 1) it runs in order on the
// caller's thread. TSan builds use plain std::threads, as parallel_for_each.
#pragma once

#include <functional>

namespace bicameral {

// Runs body(0) .. body(count - 1), one item per task, and returns when all
// are done. The bodies run concurrently: they share nothing writable, or
// synchronize it themselves.
void parallel_within(int count, const std::function<void(int)>& body);

}  // namespace bicameral

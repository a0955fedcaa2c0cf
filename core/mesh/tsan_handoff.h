// File: tsan_handoff.h
// A happens-before edge ThreadSanitizer cannot see by itself. Debian's
// oneTBB runtime (libtbb) is not built with TSan, so when a task is handed to
// its scheduler the synchronization between the thread that made the task
// and the worker that runs it is invisible, and every read of the task's
// inputs is reported as a race. TBB does order them (a task sees what was
// written before it was enqueued), so the enqueuing side releases on a key
// before the hand-off and the task acquires it when it starts. Only that
// edge: a race between two tasks, or inside one, is still reported. (What a
// task hands back goes through a std::mutex, which TSan sees.) No-ops in
// every other build.
#pragma once

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
#endif

namespace bicameral {

inline void tsan_release(const void* key) {
#if defined(__SANITIZE_THREAD__)
  __tsan_release(const_cast<void*>(key));
#else
  (void)key;
#endif
}

inline void tsan_acquire(const void* key) {
#if defined(__SANITIZE_THREAD__)
  __tsan_acquire(const_cast<void*>(key));
#else
  (void)key;
#endif
}

}  // namespace bicameral

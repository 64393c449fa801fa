#pragma once
// Restores the default thread pool when a test that sets its own thread count ends, passed or
// failed: the test binaries run many tests in one process when run by hand.
#include <focal/core/parallel.h>

namespace focal::test {

struct ThreadCountGuard {
  ThreadCountGuard() = default;
  ThreadCountGuard(const ThreadCountGuard&) = delete;
  ThreadCountGuard& operator=(const ThreadCountGuard&) = delete;
  ~ThreadCountGuard() { set_thread_count(0); }
};

} // namespace focal::test

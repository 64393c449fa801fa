#pragma once
// One thread pool for the whole library (oneTBB's arena), used through parallel_for.
// Work is split by index ranges, never by thread, so output does not depend on the
// thread count.
#include <cstdint>
#include <functional>

namespace focal {

/// Limits the pool to `threads` worker threads (0: all hardware threads). Call before
/// rendering; later calls replace the limit.
void set_thread_count(int threads);
/// The current limit.
int thread_count();

/// Calls body(begin, end) on disjoint sub-ranges covering [0, count), in parallel.
/// `grain` is the smallest sub-range worth a task.
void parallel_for(std::int64_t count, std::int64_t grain,
                  const std::function<void(std::int64_t begin, std::int64_t end)>& body);

} // namespace focal

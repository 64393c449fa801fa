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
/// The threads a loop capped at `cap` runs on: thread_count(), or fewer where 0 < cap.
int worker_count(int cap);

/// Calls body(begin, end) on disjoint sub-ranges covering [0, count), in parallel.
/// `grain` is the smallest sub-range worth a task.
void parallel_for(std::int64_t count, std::int64_t grain,
                  const std::function<void(std::int64_t begin, std::int64_t end)>& body);

/// Calls body(i) once for every i in [0, count), in parallel, one item at a time. Worker w of
/// thread_count() starts on its own share of the range (with two: the top half and the bottom
/// half), so that, called again on a similar range, each thread is likely to take much the
/// same items and find the data they touch in its core's cache (the DOF traversal's rows,
/// slice after slice: docs/performance.md). TBB picks the thread that runs each worker, so
/// this is likely, not promised. A worker that runs out takes what is left from the range's
/// two ends. A body may wait for an item that another body has started, never for one that
/// has not started. `workers` > 0 caps the workers (1: the calling thread alone, in order).
void parallel_for_each(std::int64_t count, const std::function<void(std::int64_t item)>& body, int workers = 0);

/// Runs a() and b() in parallel, each free to call the loops above. A thread waiting inside
/// one of them takes none of the other's work; a thread done with its own helps the other's
/// loops.
void parallel_invoke(const std::function<void()>& a, const std::function<void()>& b);

} // namespace focal

#include <focal/core/parallel.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

namespace focal {

namespace {
std::mutex g_mutex;
std::unique_ptr<tbb::task_arena> g_arena;
int g_threads = 0;
// the arena once made, read without the lock: the DOF traversal asks for the thread count
// every few rows, from two threads at once
std::atomic<tbb::task_arena*> g_current{nullptr};

tbb::task_arena& arena() {
  if (tbb::task_arena* current = g_current.load(std::memory_order_acquire)) return *current;
  std::lock_guard lock(g_mutex);
  if (!g_arena) {
    int n = g_threads > 0 ? g_threads : tbb::info::default_concurrency();
    g_arena = std::make_unique<tbb::task_arena>(n);
    g_current.store(g_arena.get(), std::memory_order_release);
  }
  return *g_arena;
}

// > 0 while this thread runs inside the arena: in a call below or in a task of one. A loop
// called there runs on the spot rather than through task_arena::execute, which, even for the
// arena the thread is already in, clears the isolation the thread runs under (oneTBB 2021's
// nested_arena_context starts with no_isolation): the loops of a parallel_invoke function would
// no longer be isolated, and a thread waiting in one would take the other function's tasks.
thread_local int t_in_arena = 0;

class InArena {
public:
  InArena() { ++t_in_arena; }
  InArena(const InArena&) = delete;
  InArena& operator=(const InArena&) = delete;
  ~InArena() { --t_in_arena; }
};

template <class F> void in_arena(const F& f) {
  if (t_in_arena > 0) {
    f();
    return;
  }
  arena().execute([&] {
    const InArena inside;
    f();
  });
}
} // namespace

void set_thread_count(int threads) {
  std::lock_guard lock(g_mutex);
  g_threads = threads;
  g_current.store(nullptr, std::memory_order_release);
  g_arena.reset();
}

int thread_count() { return arena().max_concurrency(); }

int worker_count(int cap) { return cap > 0 ? std::min(cap, thread_count()) : thread_count(); }

void parallel_for(std::int64_t count, std::int64_t grain, const std::function<void(std::int64_t, std::int64_t)>& body) {
  if (count <= 0) return;
  if (grain < 1) grain = 1;
  in_arena([&] {
    tbb::parallel_for(tbb::blocked_range<std::int64_t>(0, count, static_cast<std::size_t>(grain)),
                      [&](const tbb::blocked_range<std::int64_t>& r) {
                        const InArena inside;
                        body(r.begin(), r.end());
                      });
  });
}

void parallel_for_each(std::int64_t count, const std::function<void(std::int64_t)>& body, int max_workers) {
  if (count <= 0) return;
  const std::int64_t workers = std::min<std::int64_t>(worker_count(max_workers), count);
  if (workers == 1) { // no task to spawn, none for this thread to wait on
    for (std::int64_t i = 0; i < count; ++i) body(i);
    return;
  }
  const std::unique_ptr<std::atomic<bool>[]> taken(new std::atomic<bool>[static_cast<std::size_t>(count)]());
  const auto take = [&](std::int64_t i) {
    return !taken[i].load(std::memory_order_relaxed) && !taken[i].exchange(true, std::memory_order_relaxed);
  };
  // Worker w first takes its own share, from the end nearest the range's middle outward; then
  // what is left anywhere, from the range's two ends inward. Work tends to gather in the
  // middle (the volume's image does), so the last items taken, which decide how long one
  // worker waits for the other, tend to be small ones.
  in_arena([&] {
    tbb::parallel_for(std::int64_t{0}, workers, [&](std::int64_t w) {
      const InArena inside;
      const std::int64_t lo = count * w / workers, hi = count * (w + 1) / workers;
      if (lo + hi < count) { // above the middle: walk up
        for (std::int64_t i = hi - 1; i >= lo; --i)
          if (take(i)) body(i);
      } else {
        for (std::int64_t i = lo; i < hi; ++i)
          if (take(i)) body(i);
      }
      for (std::int64_t step = 0; step < count; ++step) {
        const std::int64_t i = step % 2 == 0 ? step / 2 : count - 1 - step / 2;
        if (take(i)) body(i);
      }
    });
  });
}

void parallel_invoke(const std::function<void()>& a, const std::function<void()>& b) {
  // each function isolated: a thread waiting inside one of them for its own loop takes only
  // that function's tasks, never the other's (which could hold it until all of those are
  // done); a thread done with its function waits outside both and helps either
  in_arena([&] {
    tbb::parallel_invoke(
        [&] {
          const InArena inside;
          tbb::this_task_arena::isolate(a);
        },
        [&] {
          const InArena inside;
          tbb::this_task_arena::isolate(b);
        });
  });
}

} // namespace focal

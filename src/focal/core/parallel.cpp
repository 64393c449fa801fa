#include <focal/core/parallel.h>

#include <memory>
#include <mutex>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace focal {

namespace {
std::mutex g_mutex;
std::unique_ptr<tbb::task_arena> g_arena;
int g_threads = 0;

tbb::task_arena& arena() {
  std::lock_guard lock(g_mutex);
  if (!g_arena) {
    int n = g_threads > 0 ? g_threads : tbb::info::default_concurrency();
    g_arena = std::make_unique<tbb::task_arena>(n);
  }
  return *g_arena;
}
} // namespace

void set_thread_count(int threads) {
  std::lock_guard lock(g_mutex);
  g_threads = threads;
  g_arena.reset();
}

int thread_count() { return arena().max_concurrency(); }

void parallel_for(std::int64_t count, std::int64_t grain, const std::function<void(std::int64_t, std::int64_t)>& body) {
  if (count <= 0) return;
  if (grain < 1) grain = 1;
  arena().execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::int64_t>(0, count, static_cast<std::size_t>(grain)),
                      [&](const tbb::blocked_range<std::int64_t>& r) { body(r.begin(), r.end()); });
  });
}

} // namespace focal

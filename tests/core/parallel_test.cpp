// The thread pool's loops: every index or item exactly once, whatever the thread count (more
// threads than cores included) and the count (none, fewer than the threads, many).
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include <tbb/global_control.h>

#include <focal/core/parallel.h>

#include "support/thread_count_guard.h"

namespace focal {

namespace {

constexpr int k_thread_counts[] = {1, 2, 3, 5};
constexpr std::int64_t k_counts[] = {0, 1, 2, 3, 7, 64, 1001};

std::unique_ptr<std::atomic<int>[]> zero_counters(std::int64_t count) {
  return std::unique_ptr<std::atomic<int>[]>(new std::atomic<int>[static_cast<std::size_t>(count) + 1]());
}

} // namespace

TEST(Parallel, ForCoversTheRangeOnce) {
  const test::ThreadCountGuard guard;
  for (const int threads : k_thread_counts) {
    set_thread_count(threads);
    ASSERT_EQ(thread_count(), threads);
    for (const std::int64_t count : k_counts) {
      const auto calls = zero_counters(count);
      parallel_for(count, 3, [&](std::int64_t a, std::int64_t b) {
        ASSERT_LE(0, a);
        ASSERT_LT(a, b);
        ASSERT_LE(b, count);
        for (std::int64_t i = a; i < b; ++i) ++calls[i];
      });
      for (std::int64_t i = 0; i < count; ++i)
        ASSERT_EQ(calls[i].load(), 1) << threads << " threads, count " << count << ", index " << i;
    }
  }
}

TEST(Parallel, ForEachCallsEveryItemOnce) {
  const test::ThreadCountGuard guard;
  for (const int threads : k_thread_counts) {
    set_thread_count(threads);
    for (const std::int64_t count : k_counts) {
      for (const int workers : {0, 1, 2, 7}) {
        for (int repeat = 0; repeat < 10; ++repeat) { // the workers race for the items
          const auto calls = zero_counters(count);
          std::atomic<bool> out_of_range{false};
          parallel_for_each(
              count,
              [&](std::int64_t i) {
                if (i < 0 || i >= count) {
                  out_of_range = true;
                  return;
                }
                ++calls[i];
              },
              workers);
          ASSERT_FALSE(out_of_range) << threads << " threads, count " << count;
          for (std::int64_t i = 0; i < count; ++i) {
            ASSERT_EQ(calls[i].load(), 1)
                << threads << " threads, " << workers << " workers, count " << count << ", item " << i;
          }
        }
      }
    }
  }
}

TEST(Parallel, ForEachOnOneWorkerRunsInOrderOnTheCallingThread) {
  const test::ThreadCountGuard guard;
  set_thread_count(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::int64_t> order;
  bool elsewhere = false;
  parallel_for_each(
      50,
      [&](std::int64_t i) {
        order.push_back(i);
        elsewhere = elsewhere || std::this_thread::get_id() != caller;
      },
      1);
  ASSERT_EQ(order.size(), 50U);
  for (std::int64_t i = 0; i < 50; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
  EXPECT_FALSE(elsewhere);
}

// The two functions run, each with loops of its own, whatever the thread count.
TEST(Parallel, InvokeRunsBothFunctionsAndTheirLoops) {
  const test::ThreadCountGuard guard;
  for (const int threads : k_thread_counts) {
    set_thread_count(threads);
    const std::int64_t count = 300;
    const auto a = zero_counters(count), b = zero_counters(count);
    const auto loops = [&](std::atomic<int>* calls) {
      for (int pass = 0; pass < 5; ++pass) parallel_for_each(count, [&](std::int64_t i) { ++calls[i]; });
    };
    parallel_invoke([&] { loops(a.get()); }, [&] { loops(b.get()); });
    for (std::int64_t i = 0; i < count; ++i) {
      ASSERT_EQ(a[i].load(), 5) << threads << " threads, item " << i;
      ASSERT_EQ(b[i].load(), 5) << threads << " threads, item " << i;
    }
  }
}

namespace {

// Which parallel_invoke function the calling thread is inside, if any: set for the whole of
// a function on the thread that runs it, and for each loop item on the thread that runs it.
thread_local int t_inside = 0;
// The function this thread called (not one whose loop items it helps with).
thread_local int t_running = 0;

class Inside {
public:
  explicit Inside(int& slot, int function) : m_slot(slot), m_previous(slot) { slot = function; }
  Inside(const Inside&) = delete;
  Inside& operator=(const Inside&) = delete;
  ~Inside() { m_slot = m_previous; }
  int previous() const { return m_previous; }

private:
  int& m_slot;
  int m_previous;
};

double busy_work(std::int64_t steps) {
  volatile double sink = 0.0;
  for (std::int64_t k = 0; k < steps; ++k) sink = sink + static_cast<double>(k);
  return sink;
}

} // namespace

// parallel_invoke's promise: a thread waiting inside one function's loop (for the items other
// threads hold) takes none of the other function's work. Each loop item records which function
// the thread running it was inside; an item of b on a thread inside a, or the reverse, is the
// promise broken. The items a helping thread runs are slow, so the thread that called the
// function finishes its own share first and waits inside it, while the other function's
// loop still has tasks to take: without the isolation it takes some at once.
// Three or more threads are needed (a thread waits inside a function only for a helper
// outside both), so TBB may start more workers than this machine has cores.
TEST(Parallel, InvokeKeepsEachFunctionsWorkToItself) {
  const test::ThreadCountGuard guard;
  const tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 8);
  constexpr int k_rounds = 4, k_passes = 4;
  constexpr std::int64_t k_items = 24;
  for (const int threads : {3, 4, 8}) {
    set_thread_count(threads);
    std::atomic<int> crossed{0}, a_items{0}, b_items{0};
    const auto function = [&](int self, std::atomic<int>& items) {
      const Inside inside(t_inside, self);
      const Inside running(t_running, self);
      if (inside.previous() != 0) ++crossed; // the whole function taken up inside the other
      const auto item = [&](std::int64_t) {
        const Inside inside_item(t_inside, self);
        if (inside_item.previous() != 0 && inside_item.previous() != self) ++crossed;
        busy_work(t_running == self ? 20'000 : 400'000);
        ++items;
      };
      for (int pass = 0; pass < k_passes; ++pass) {
        parallel_for(k_items, 1, [&](std::int64_t begin, std::int64_t end) {
          for (std::int64_t i = begin; i < end; ++i) item(i);
        });
      }
    };
    for (int round = 0; round < k_rounds; ++round) {
      parallel_invoke([&] { function(1, a_items); }, [&] { function(2, b_items); });
    }
    EXPECT_EQ(a_items.load(), k_rounds * k_passes * k_items);
    EXPECT_EQ(b_items.load(), k_rounds * k_passes * k_items);
    EXPECT_EQ(crossed.load(), 0) << threads << " threads: a thread inside one function ran the other's work";
  }
}

} // namespace focal

// The thread pool's loops: every index or item exactly once, whatever the thread count (more
// threads than cores included) and the count (none, fewer than the threads, many).
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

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
      for (const int workers : {0, 1, 2, 7})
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
          for (std::int64_t i = 0; i < count; ++i)
            ASSERT_EQ(calls[i].load(), 1)
                << threads << " threads, " << workers << " workers, count " << count << ", item " << i;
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

} // namespace focal

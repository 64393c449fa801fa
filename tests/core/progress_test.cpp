// ProgressCounter: units counted on any thread reach the callback as increasing fractions,
// one call at a time, ending at 1.
#include <atomic>
#include <vector>

#include <gtest/gtest.h>

#include <focal/core/parallel.h>
#include <focal/core/progress.h>

namespace focal {

TEST(ProgressCounter, ReportsIncreasingFractionsOneAtATimeEndingAtOne) {
  std::vector<double> heard;
  std::atomic<int> inside{0};
  bool overlapped = false;
  const ProgressCallback callback = [&](double f) {
    if (inside.fetch_add(1) != 0) overlapped = true;
    heard.push_back(f);
    inside.fetch_sub(1);
  };
  ProgressCounter counter(callback, 1000);
  parallel_for(1000, 1, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t i = a; i < b; ++i) counter.advance();
  });
  EXPECT_FALSE(overlapped) << "the callback was entered twice at once";
  ASSERT_FALSE(heard.empty());
  EXPECT_LE(heard.size(), 101u) << "at most one report per 1 % step";
  for (std::size_t i = 1; i < heard.size(); ++i) EXPECT_GT(heard[i], heard[i - 1]);
  EXPECT_EQ(heard.back(), 1.0);
}

TEST(ProgressCounter, AnEmptyCallbackHearsNothingAndCostsNothing) {
  const ProgressCallback none;
  ProgressCounter counter(none, 10);
  for (int i = 0; i < 20; ++i) counter.advance(); // more than the total: clamped, no call
  SUCCEED();
}

TEST(ProgressCounter, ATotalOfZeroStillEndsAtOne) {
  std::vector<double> heard;
  const ProgressCallback callback = [&](double f) { heard.push_back(f); };
  ProgressCounter counter(callback, 0);
  counter.advance();
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_EQ(heard.back(), 1.0);
}

} // namespace focal

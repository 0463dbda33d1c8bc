// util/parallel.h: ParallelAfter starts an item only once everything it
// must follow has returned, runs every item once, and rethrows the lowest
// failing item's exception.
#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <stdexcept>
#include <vector>

#include "util/parallel.h"

namespace glassgen {
namespace {

std::vector<std::vector<int64_t>> RandomAfter(int64_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<int64_t>> after(static_cast<size_t>(n));
  for (int64_t k = 1; k < n; ++k)
    for (int d = 0; d < 3; ++d)
      if (rng() % 2) after[size_t(k)].push_back(static_cast<int64_t>(rng() % uint64_t(k)));
  return after;
}

TEST(ParallelAfter, EveryItemOnceAndAfterWhatItFollows) {
  const int64_t n = 400;
  const auto after = RandomAfter(n, 5);
  for (int threads : {1, 2, 4}) {
    std::atomic<int64_t> clock{0};
    std::vector<int64_t> start(static_cast<size_t>(n), -1), end(static_cast<size_t>(n), -1);
    std::vector<std::atomic<int>> calls(static_cast<size_t>(n));
    ParallelAfter(n, threads, after, [&](int64_t k) {
      start[size_t(k)] = clock++;
      ++calls[size_t(k)];
      volatile double x = 0;  // some work, so items overlap
      for (int i = 0; i < 2000; ++i) x = x + i;
      end[size_t(k)] = clock++;
    });
    for (int64_t k = 0; k < n; ++k) {
      EXPECT_EQ(calls[size_t(k)].load(), 1) << "item " << k << ", threads " << threads;
      for (int64_t j : after[size_t(k)])
        EXPECT_LT(end[size_t(j)], start[size_t(k)]) << "item " << k << " started before " << j << " returned";
    }
  }
}

TEST(ParallelAfter, RethrowsTheLowestFailingItem) {
  const int64_t n = 100;
  const std::vector<std::vector<int64_t>> free(static_cast<size_t>(n));
  for (int threads : {1, 2}) {
    try {
      ParallelAfter(n, threads, free, [&](int64_t k) {
        if (k == 7 || k == 60) throw std::runtime_error("item " + std::to_string(k));
      });
      ADD_FAILURE() << "no exception, threads " << threads;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 7") << "threads " << threads;
    }
  }
}

}  // namespace
}  // namespace glassgen

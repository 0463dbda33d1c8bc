// ParallelFor (parallel.h).
#include "util/parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <queue>
#include <thread>
#include <vector>

namespace glassgen {

void ParallelFor(int64_t n, int threads, const std::function<void(int64_t)>& fn) {
  const int64_t t = std::max<int64_t>(1, std::min<int64_t>(threads, n));
  if (t == 1) {
    for (int64_t k = 0; k < n; ++k) fn(k);
    return;
  }
  std::atomic<int64_t> next{0};
  // A failure stops the handing out; the failure of the lowest item is
  // rethrown in the caller. Every item below a failed one was handed out
  // before it and runs to the end, so that is the lowest failing item of
  // all: the same error whatever the thread count and timing.
  std::exception_ptr error;
  int64_t error_item = n;
  std::mutex error_mutex;
  auto work = [&] {
    for (int64_t k; (k = next.fetch_add(1)) < n;) {
      try {
        fn(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (k < error_item) error = std::current_exception(), error_item = k;
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int64_t k = 1; k < t; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

void ParallelAfter(int64_t n, int threads, const std::vector<std::vector<int64_t>>& after,
                   const std::function<void(int64_t)>& fn) {
  const int64_t t = std::max<int64_t>(1, std::min<int64_t>(threads, n));
  if (t == 1) {  // 0, 1, ... is an order that keeps every `after`
    for (int64_t k = 0; k < n; ++k) fn(k);
    return;
  }
  std::vector<std::vector<int64_t>> next(static_cast<size_t>(n));
  std::vector<size_t> waiting(static_cast<size_t>(n));
  for (int64_t k = 0; k < n; ++k) {
    waiting[static_cast<size_t>(k)] = after[static_cast<size_t>(k)].size();
    for (int64_t j : after[static_cast<size_t>(k)]) next[static_cast<size_t>(j)].push_back(k);
  }
  // Ready items, lowest first; a failure stops the handing out (the lowest
  // failing item's exception is rethrown).
  std::priority_queue<int64_t, std::vector<int64_t>, std::greater<int64_t>> ready;
  for (int64_t k = 0; k < n; ++k)
    if (waiting[static_cast<size_t>(k)] == 0) ready.push(k);
  std::mutex mutex;
  std::condition_variable changed;
  int64_t running = 0;
  bool stop = false;
  std::exception_ptr error;
  int64_t error_item = n;
  auto work = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return stop || !ready.empty() || running == 0; });
      if (stop || ready.empty()) return;  // failed, or nothing ready and nothing running: all done
      const int64_t k = ready.top();
      ready.pop();
      ++running;
      lock.unlock();
      std::exception_ptr failed;
      try {
        fn(k);
      } catch (...) {
        failed = std::current_exception();
      }
      lock.lock();
      --running;
      if (failed) {
        if (k < error_item) error = failed, error_item = k;
        stop = true;
      } else {
        for (int64_t d : next[static_cast<size_t>(k)])
          if (--waiting[static_cast<size_t>(d)] == 0) ready.push(d);
      }
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int64_t k = 1; k < t; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace glassgen

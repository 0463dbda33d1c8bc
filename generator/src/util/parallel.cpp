// ParallelFor (parallel.h).
#include "util/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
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

}  // namespace glassgen

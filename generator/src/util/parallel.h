// The one way glassgen runs independent work items on threads.
//
// ParallelFor(n, threads, fn) calls fn(k) once for every k in [0, n), on at
// most `threads` threads (the caller's among them), handing items out one
// at a time so uneven items balance. Items must be independent and write
// only their own results: then the output does not depend on the thread
// count, which glassgen guarantees (same bytes whatever --threads). If
// items throw, the exception of the lowest failing item is rethrown.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

namespace glassgen {

void ParallelFor(int64_t n, int threads, const std::function<void(int64_t)>& fn);

// ParallelAfter(n, threads, after, fn) calls fn(k) once for every k in
// [0, n), each only after every item in after[k] (all below k) returned;
// free items start lowest first. Items that `after` leaves unordered must
// touch disjoint data: then the outcome is that of calling fn(0), fn(1), ...
// in turn, whatever the thread count. If items throw, nothing more starts
// and the lowest failing item's exception is rethrown.
void ParallelAfter(int64_t n, int threads, const std::vector<std::vector<int64_t>>& after,
                   const std::function<void(int64_t)>& fn);

}  // namespace glassgen

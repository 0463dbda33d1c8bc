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

namespace glassgen {

void ParallelFor(int64_t n, int threads, const std::function<void(int64_t)>& fn);

}  // namespace glassgen

// The one parallel loop of the library (OpenMP when the build has it,
// otherwise serial). Callers make the iterations independent, so results
// never depend on the thread count or the schedule.
#pragma once

#include <cstdint>
#include <functional>

namespace tetopt {

/// Calls body(begin, end, thread) on chunks [begin, end) of [0, n), at most
/// `chunk` long, on up to `threads` threads; thread is in [0, threads) and
/// no two calls with the same thread run at once. threads <= 1, or a build
/// without OpenMP, runs the chunks in order on the calling thread (thread 0).
void ParallelFor(std::int64_t n, int threads, std::int64_t chunk,
                 const std::function<void(std::int64_t begin, std::int64_t end, int thread)>& body);

/// The number of threads ParallelFor can use with threads = 0 requested:
/// the hardware concurrency (at least 1).
int DefaultThreadCount();

}  // namespace tetopt

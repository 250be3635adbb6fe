#include "mesh/core/parallel_for.h"

#include <algorithm>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tetopt {

void ParallelFor(std::int64_t n, int threads, std::int64_t chunk,
                 const std::function<void(std::int64_t begin, std::int64_t end, int thread)>& body) {
  chunk = std::max<std::int64_t>(1, chunk);
  const std::int64_t chunks = (n + chunk - 1) / chunk;
#ifdef _OPENMP
  if (threads > 1 && chunks > 1) {
    // Dynamic scheduling: the cost of a vertex move varies tenfold.
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (std::int64_t k = 0; k < chunks; ++k) {
      body(k * chunk, std::min(n, (k + 1) * chunk), omp_get_thread_num());
    }
    return;
  }
#else
  (void)threads;
#endif
  for (std::int64_t k = 0; k < chunks; ++k) body(k * chunk, std::min(n, (k + 1) * chunk), 0);
}

int DefaultThreadCount() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace tetopt

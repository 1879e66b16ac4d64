#pragma once
// A parallel loop over independent items of very different cost (factors, keyframes), on OpenMP's
// thread pool. OpenMP rather than std::thread because the items themselves may open OpenMP regions
// (the photometric factor's pixel loop): inside this loop those run on one thread, as nested
// regions do by default, instead of each std::thread starting a pool of its own.
//
// Header-only; the module that includes it links OpenMP::OpenMP_CXX (without -fopenmp the pragma
// is ignored and the loop runs sequentially, with the same results).
#include <algorithm>
#include <exception>

namespace df {

/// Runs body(k) for k in [0, n) on up to `threads` threads, one index at a time in any order
/// (dynamic schedule). Callers write results only to slots of their own index and combine them in
/// index order afterwards, so results do not depend on the thread count. The first exception
/// thrown by body is rethrown on the calling thread (an exception must not leave an OpenMP region).
template <typename Body>
void parallel_over(int n, int threads, Body&& body) {
  threads = std::max(1, std::min(threads, n));
  std::exception_ptr failure;
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(dynamic, 1)
  for (int k = 0; k < n; ++k) {
    try {
      body(k);
    } catch (...) {
#pragma omp critical(df_parallel_over_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace df

// parallel.h — a deterministic parallel loop: iteration i always does the same work and
// writes only its own slot, so results never depend on the thread count or schedule.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace interlock {

/// Worker threads to use: the hardware's, at most 8, at least 1.
inline unsigned worker_count() {
  const unsigned n = std::thread::hardware_concurrency();
  return std::clamp(n, 1u, 8u);
}

/// Calls body(i) for i in [0, n) on up to worker_count() threads, or up to `max_threads`
/// when that is not 0 (a loop that runs beside other work leaves it its cores).
template <class Body>
void parallel_for(size_t n, Body&& body, unsigned max_threads = 0) {
  const unsigned most = max_threads > 0 ? std::min(max_threads, worker_count()) : worker_count();
  const unsigned threads = unsigned(std::min<size_t>(most, n));
  if (threads <= 1) {
    for (size_t i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < n;) {
      if (failed) return;
      try {
        body(i);
      } catch (...) {
        if (!failed.exchange(true)) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace interlock

// parallel.h — a deterministic parallel loop: iteration i always does the same work and
// writes only its own slot, so results never depend on the thread count or schedule.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

#ifdef __linux__
#include <sched.h>
#endif

namespace interlock {

namespace detail {
/// The limit set_worker_count() gave (0: none).
inline std::atomic<unsigned>& worker_limit() {
  static std::atomic<unsigned> limit{0};
  return limit;
}
/// The cores this process may run on (its CPU affinity, which `taskset` and container
/// cpusets narrow), or the hardware's count where that cannot be read.
inline unsigned available_cores() {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return unsigned(CPU_COUNT(&set));
#endif
  return std::thread::hardware_concurrency();
}
}  // namespace detail

/// Worker threads to use: set_worker_count()'s number, or else the cores this process may
/// run on, at most 8; at least 1. Every result is the same with any count (each loop item
/// does the same work and writes only its own slot; see parallel_for): the count changes
/// only how long a run takes.
inline unsigned worker_count() {
  if (const unsigned n = detail::worker_limit().load(std::memory_order_relaxed)) return n;
  static const unsigned cores = std::clamp(detail::available_cores(), 1u, 8u);  // read once
  return cores;
}

/// At most `n` threads doing the work at once from now on (`--threads`); 0 restores the
/// default. With 1 the run does everything on its own thread, one step after another.
inline void set_worker_count(unsigned n) { detail::worker_limit().store(n, std::memory_order_relaxed); }

namespace detail {

/// One loop's shared state: each thread takes the next index until none is left; the first
/// exception an item throws is kept, and the items not yet started are skipped.
template <class Body>
struct LoopItems {
  LoopItems(size_t count, Body& b) : n(count), body(b) {}
  size_t n;
  Body& body;
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  void work() {
    for (size_t i; (i = next.fetch_add(1)) < n;) {
      if (failed) return;
      try {
        body(i);
      } catch (...) {
        if (!failed.exchange(true)) error = std::current_exception();
      }
    }
  }
  /// work() on the calling thread and threads - 1 more, joined.
  void run(unsigned threads) {
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back([this] { work(); });
    work();
    for (auto& t : pool) t.join();
  }
};

inline unsigned loop_threads(size_t n, unsigned max_threads) {
  const unsigned most = max_threads > 0 ? std::min(max_threads, worker_count()) : worker_count();
  return unsigned(std::min<size_t>(most, n));
}

}  // namespace detail

/// Calls body(i) for i in [0, n) on up to worker_count() threads, or up to `max_threads`
/// when that is not 0 (a loop that runs beside other work leaves it its cores).
template <class Body>
void parallel_for(size_t n, Body&& body, unsigned max_threads = 0) {
  const unsigned threads = detail::loop_threads(n, max_threads);
  if (threads <= 1) {
    for (size_t i = 0; i < n; ++i) body(i);
    return;
  }
  detail::LoopItems<std::remove_reference_t<Body>> items(n, body);
  items.run(threads);
  if (items.error) std::rethrow_exception(items.error);
}

/// Loops another thread may join: the owner runs each as parallel_for does (on up to
/// `max_threads` threads of its own), and a thread whose own work is done calls help() to
/// take indices of the loop running then and of each one after it, until finish(). Item i
/// still does the same work and writes only its own slot, so the results do not depend on
/// who runs it. (The mesh saliency beside the deformation: once the deformation is done,
/// the run's own thread takes part in the saliency's last loops instead of waiting.)
class SharedLoops {
 public:
  template <class Body>
  void parallel_for(size_t n, Body&& body, unsigned max_threads = 0) {
    detail::LoopItems<std::remove_reference_t<Body>> items(n, body);
    std::function<void()> work = [&items] { items.work(); };
    {
      std::lock_guard<std::mutex> lock(mutex_);
      work_ = &work;
      ++generation_;
    }
    changed_.notify_all();
    items.run(detail::loop_threads(n, max_threads));
    {
      // No helper starts on this loop any more; those on it finish their item first.
      std::unique_lock<std::mutex> lock(mutex_);
      work_ = nullptr;
      changed_.wait(lock, [&] { return helpers_ == 0; });
    }
    if (items.error) std::rethrow_exception(items.error);
  }

  /// Takes part in the owner's loops until finish() (at once if it was called already).
  void help() {
    uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [&] { return finished_ || (work_ && generation_ != seen); });
      if (finished_) return;
      seen = generation_;
      std::function<void()>* work = work_;
      ++helpers_;
      lock.unlock();
      (*work)();
      lock.lock();
      --helpers_;
      changed_.notify_all();
    }
  }

  /// The owner has no more loops: help() returns.
  void finish() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_ = true;
    }
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()>* work_ = nullptr;  // the running loop's, or none
  uint64_t generation_ = 0;
  int helpers_ = 0;
  bool finished_ = false;
};

}  // namespace interlock

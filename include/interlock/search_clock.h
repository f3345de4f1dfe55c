// search_clock.h — the part search's clock: counted work, not the wall clock, so that every
// decision it takes (when an attempt gives up, what a part count or a grid gets) repeats
// exactly on any machine and under any load: same input and seed, same parts.
#pragma once

#include <cstdint>

namespace interlock {

/// Work units (cells visited by the extraction's growth, paths and tests) per "search
/// second": measured on the 2-core development machine (Release build; Max Planck at
/// resolutions 12 and 18, Bunny at 12 x 12 x 9), so that --time-limit reads about as seconds
/// there. A faster machine finishes the same budget sooner, a slower one later.
constexpr double kSearchUnitsPerSecond = 1.0e7;

/// The search also stops when the wall clock passes this multiple of its budget (plus a
/// second; extract_parts' lanes share the cores, so there the multiple is this times the
/// lanes): a safety net on a machine far slower than the reference (then, and only then,
/// the result may depend on the machine).
/// Sanitizer builds run the same counted work 3-10x slower: there the net is wider, so
/// that it never decides a test's result (ASan with two lanes beside busy cores once
/// stopped a 0.05 s search after 1.4 s of wall time).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define INTERLOCK_SANITIZED_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define INTERLOCK_SANITIZED_BUILD 1
#endif
#endif
#ifdef INTERLOCK_SANITIZED_BUILD
constexpr double kSearchWallCapFactor = 20;
#else
constexpr double kSearchWallCapFactor = 4;
#endif

class SearchClock {
 public:
  void add(int64_t units) { units_ += units; }
  int64_t units() const { return units_; }
  /// The work so far, in search seconds.
  double seconds() const { return double(units_) / kSearchUnitsPerSecond; }

 private:
  int64_t units_ = 0;
};

}  // namespace interlock

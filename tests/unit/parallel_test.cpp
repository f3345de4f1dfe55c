// parallel_for's contract: every index exactly once, whatever the thread limit, and an
// exception thrown by an item comes out of the loop.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "interlock/parallel.h"

namespace interlock {
namespace {

TEST(Parallel, EveryIndexOnceAtAnyThreadLimit) {
  for (unsigned limit : {0u, 1u, 2u, 64u}) {
    std::vector<std::atomic<int>> visits(1000);
    parallel_for(visits.size(), [&](size_t i) { ++visits[i]; }, limit);
    for (size_t i = 0; i < visits.size(); ++i) ASSERT_EQ(visits[i].load(), 1) << i << " at limit " << limit;
  }
}

TEST(Parallel, TheFirstExceptionComesOut) {
  for (unsigned limit : {0u, 1u}) {
    std::atomic<int> ran{0};
    EXPECT_THROW(parallel_for(
                     500,
                     [&](size_t i) {
                       ++ran;
                       if (i == 123) throw std::runtime_error("item 123");
                     },
                     limit),
                 std::runtime_error);
    if (limit == 1) {
      EXPECT_EQ(ran.load(), 124);  // one thread: in order, and it stops there
    }
  }
}

}  // namespace
}  // namespace interlock

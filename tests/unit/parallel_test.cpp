// parallel_for's contract: every index exactly once, whatever the thread limit, and an
// exception thrown by an item comes out of the loop; SharedLoops' the same with a thread
// joining the loops, which it then takes part in until finish().
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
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

TEST(Parallel, TheWorkerCountIsSetAndRestored) {
  const unsigned by_default = worker_count();
  EXPECT_GE(by_default, 1u);
  EXPECT_LE(by_default, 8u);
  set_worker_count(1);
  EXPECT_EQ(worker_count(), 1u);
  // One worker: every item on the calling thread, in order, even where the loop allows more.
  const std::thread::id me = std::this_thread::get_id();
  std::vector<size_t> order;
  bool elsewhere = false;
  parallel_for(64, [&](size_t i) {
    elsewhere = elsewhere || std::this_thread::get_id() != me;
    order.push_back(i);
  });
  EXPECT_FALSE(elsewhere);
  ASSERT_EQ(order.size(), 64u);
  for (size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
  set_worker_count(12);  // above the default's cap of 8: what was asked
  EXPECT_EQ(worker_count(), 12u);
  std::atomic<int> ran{0};
  parallel_for(100, [&](size_t) { ++ran; });
  EXPECT_EQ(ran.load(), 100);
  set_worker_count(0);
  EXPECT_EQ(worker_count(), by_default);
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

TEST(SharedLoops, AHelperTakesPartAndEveryIndexRunsOnce) {
  // The owner's loops on one thread of its own, a helper joining: the owner's first item
  // of each loop waits until the helper has run one, so the helper surely takes part. The
  // wait is bounded: a helper that never joins fails the test instead of hanging it.
  SharedLoops loops;
  std::atomic<int> by_helper{0};
  std::vector<std::vector<std::atomic<int>>> visits(3);
  for (auto& v : visits) v = std::vector<std::atomic<int>>(200);
  thread_local bool helping = false;
  std::thread helper([&] {
    helping = true;
    loops.help();
  });
  std::thread owner([&] {
    for (size_t l = 0; l < visits.size(); ++l) {
      std::atomic<bool> helped{false};
      loops.parallel_for(visits[l].size(), [&](size_t i) {
        if (helping) {
          ++by_helper;
          helped = true;
        } else if (i == 0) {
          const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
          while (!helped && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
        }
        ++visits[l][i];
      }, 1);
    }
    loops.finish();
  });
  owner.join();
  helper.join();  // help() returned after finish()
  for (size_t l = 0; l < visits.size(); ++l)
    for (size_t i = 0; i < visits[l].size(); ++i) ASSERT_EQ(visits[l][i].load(), 1) << "loop " << l << " item " << i;
  EXPECT_GE(by_helper.load(), 3);  // at least one item of each loop
}

TEST(SharedLoops, HelpAfterFinishReturnsAndAnExceptionComesOut) {
  SharedLoops loops;
  EXPECT_THROW(loops.parallel_for(50, [](size_t i) {
    if (i == 7) throw std::runtime_error("item 7");
  }, 1),
               std::runtime_error);
  loops.finish();
  loops.help();  // returns at once
}

}  // namespace
}  // namespace interlock

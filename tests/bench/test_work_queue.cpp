// Stage: work_queue (bench/io/work_queue.hpp), the runner's, frame sink's and PNG writer's queue.
#include <catch2/catch.hpp>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "bench/io/work_queue.hpp"

using sidestep::bench::WorkQueue;

TEST_CASE("work_queue one worker runs the jobs in submission order, wait() sees them all") {
  std::vector<int> order;
  WorkQueue q(1, 2);  // at most 2 waiting: submit blocks in between, order is kept
  for (int i = 0; i < 50; ++i) q.submit([&order, i] { order.push_back(i); });
  q.wait();
  REQUIRE(order.size() == 50);
  for (int i = 0; i < 50; ++i) CHECK(order[static_cast<std::size_t>(i)] == i);
  CHECK_FALSE(q.failed());
}

TEST_CASE("work_queue several workers run every job once") {
  std::atomic<int> sum{0};
  WorkQueue q(3, 3);
  for (int i = 1; i <= 100; ++i) q.submit([&sum, i] { sum += i; });
  q.wait();
  CHECK(sum == 5050);  // 1 + ... + 100
}

TEST_CASE("work_queue the first error latches: later submits and wait rethrow it, queued jobs drop") {
  std::atomic<int> ran{0};
  WorkQueue q(1, 100);
  q.submit([] { throw std::runtime_error("frame 3 could not be written"); });
  for (int i = 0; i < 20; ++i) {
    try {
      q.submit([&ran] { ++ran; });
    } catch (const std::runtime_error&) {
      break;  // the latch closed while submitting
    }
  }
  CHECK_THROWS_WITH(q.wait(), "frame 3 could not be written");
  CHECK(q.failed());
  CHECK_THROWS_WITH(q.submit([&ran] { ++ran; }), "frame 3 could not be written");
  // One worker takes jobs in order: the failing one ran first, so every job behind it was
  // still queued when the latch dropped them.
  CHECK(ran == 0);
}

TEST_CASE("work_queue its destructor runs what is queued before it joins") {
  std::atomic<int> ran{0};
  {
    WorkQueue q(1, 10);
    for (int i = 0; i < 10; ++i) q.submit([&ran] { ++ran; });
  }
  CHECK(ran == 10);
}

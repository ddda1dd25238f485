// Tests of the planners' open list (planner/min_heap.hpp).
#include <catch2/catch.hpp>

#include <functional>
#include <queue>
#include <random>
#include <tuple>

#include "planner/min_heap.hpp"

using sidestep::planner::MinHeap;

namespace {
using Entry = std::tuple<double, double, int>;  // (f, h, cell) as A* orders them
struct Less {
  bool operator()(const Entry& a, const Entry& b) const { return a < b; }
};
}  // namespace

TEST_CASE("min_heap pops the same sequence as std::priority_queue under a total order") {
  // Random pushes, pops and replace_top (= pop, then push) on both; keys are drawn from a
  // few values so ties in f and h are frequent, and the cell makes every entry distinct.
  // Under a total order the least entry is unique, so both must agree at every top.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> key(0, 5), op(0, 9);
  MinHeap<Entry, Less> heap;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> reference;
  int cell = 0, checked = 0;
  for (int step = 0; step < 20000; ++step) {
    const Entry e{0.5 * key(rng), 0.25 * key(rng), cell++};
    const int o = op(rng);
    if (o < 5 || reference.empty()) {
      heap.push(e);
      reference.push(e);
    } else if (o < 8) {
      heap.pop();
      reference.pop();
    } else {
      heap.replace_top(e);
      reference.pop();
      reference.push(e);
    }
    REQUIRE(heap.size() == reference.size());
    if (!reference.empty()) {
      REQUIRE(heap.top() == reference.top());
      ++checked;
    }
  }
  CHECK(checked > 10000);
  while (!reference.empty()) {  // and the drain
    REQUIRE(heap.top() == reference.top());
    heap.pop();
    reference.pop();
  }
  CHECK(heap.empty());
}

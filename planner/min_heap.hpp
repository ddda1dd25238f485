#pragma once
/// A 4-ary min-heap for the planners' open lists. Under a strict total order (no two
/// entries equal) every correct priority queue pops the same sequence, so this one replaces
/// std::priority_queue without changing any plan; it is shallower (half the levels) and
/// keeps its storage between searches.
#include <cstddef>
#include <utility>
#include <vector>

namespace sidestep::planner {

template <class T, class Less>
class MinHeap {
 public:
  void clear() { items_.clear(); }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const T& top() const { return items_.front(); }

  void push(const T& item) {
    std::size_t i = items_.size();
    items_.push_back(item);
    while (i > 0) {  // sift up
      const std::size_t parent = (i - 1) / kArity;
      if (!less_(item, items_[parent])) break;
      items_[i] = std::move(items_[parent]);
      i = parent;
    }
    items_[i] = item;
  }

  void pop() {
    const T last = std::move(items_.back());
    items_.pop_back();
    if (!items_.empty()) sift_down_from_top(last);
  }

  /// pop() then push(item) in one step. A search that expands the top and pushes its
  /// successors does this with the first one: that successor is often the next least,
  /// and then it stays at the top.
  void replace_top(const T& item) { sift_down_from_top(item); }

  /// For a search that expands top() and then pushes its successors: the first successor
  /// replaces the top (`top_gone` becomes true), the later ones are pushed. An expansion
  /// without successors ends with pop() while `top_gone` is false.
  void push_successor(const T& item, bool& top_gone) {
    if (top_gone) {
      push(item);
    } else {
      replace_top(item);
      top_gone = true;
    }
  }

 private:
  /// Places `item` at the top's slot and moves it down while a child is less.
  void sift_down_from_top(const T& item) {
    const std::size_t n = items_.size();
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = kArity * i + 1;
      if (first >= n) break;
      std::size_t least = first;
      const std::size_t end = first + kArity < n ? first + kArity : n;
      for (std::size_t c = first + 1; c < end; ++c)
        if (less_(items_[c], items_[least])) least = c;
      if (!less_(items_[least], item)) break;
      items_[i] = std::move(items_[least]);
      i = least;
    }
    items_[i] = item;
  }

  static constexpr std::size_t kArity = 4;
  std::vector<T> items_;
  Less less_;
};

}  // namespace sidestep::planner

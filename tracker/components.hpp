#pragma once
/// Connected components by union-find, for the association's and CLEAR MOT's clusters.
#include <algorithm>
#include <numeric>
#include <vector>

namespace sidestep::tracker {

/// Disjoint sets over [0, n); each set's root is its smallest member.
class Components {
 public:
  explicit Components(int n) { reset(n); }
  /// Every member of [0, n) its own set again (the storage reused).
  void reset(int n) {
    parent_.resize(static_cast<std::size_t>(n));
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int root(int a) {
    while (parent_[static_cast<std::size_t>(a)] != a) {  // path halving
      parent_[static_cast<std::size_t>(a)] = parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(a)])];
      a = parent_[static_cast<std::size_t>(a)];
    }
    return a;
  }
  void join(int a, int b) {
    a = root(a);
    b = root(b);
    if (a != b) parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

}  // namespace sidestep::tracker

#pragma once
// Disjoint sets with path halving and union by index (the smaller index stays the root, which
// keeps results independent of the order unions arrive in).

#include <numeric>
#include <vector>

namespace posable::rigging {

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  int find(int x) {
    while (parent_[x] != x) {
      auto& p = parent_[x];
      p = parent_[p];
      x = p;
    }
    return x;
  }

  /// Joins the sets of a and b; returns false if they were already one.
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (b < a) std::swap(a, b);
    parent_[b] = a;
    return true;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace posable::rigging

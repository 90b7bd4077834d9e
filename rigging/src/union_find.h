#pragma once
// Disjoint sets with path halving and union by index (the smaller index stays the root, which
// keeps results independent of the order unions arrive in).

#include <numeric>
#include <utility>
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
    link(a, b);
    return true;
  }

  /// Joins the sets of the roots a and b; returns the root of the union (the smaller).
  int link(int a, int b) {
    if (b < a) std::swap(a, b);
    parent_[b] = a;
    return a;
  }

  /// Points every element straight at its root in one pass: a parent is never above its child
  /// (the smaller index stays the root, and find() only moves an element up its path), so each
  /// parent has been pointed at the root before its children are.
  void flatten() {
    for (int& p : parent_) p = parent_[p];
  }

  /// The root of x, after flatten() with no unions since.
  [[nodiscard]] int root(int x) const { return parent_[x]; }

 private:
  std::vector<int> parent_;
};

}  // namespace posable::rigging

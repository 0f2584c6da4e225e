#pragma once
// Disjoint sets over the integers 0..n-1 (union-find), for connected pieces
// of meshes and point clusters. Each set is represented by its smallest
// member, so representatives do not depend on the order of the unions.

#include <cstddef>
#include <vector>

namespace cf {

class DisjointSets {
 public:
  /// n singleton sets {0}, {1}, ..., {n-1}.
  explicit DisjointSets(size_t n);

  /// The representative of x's set: its smallest member.
  int find(int x);
  /// Merges the sets of a and b; false when they were one set already.
  bool unite(int a, int b);
  /// Number of elements n.
  size_t size() const { return m_parent.size(); }

 private:
  std::vector<int> m_parent;
};

}  // namespace cf

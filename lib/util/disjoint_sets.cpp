#include "util/disjoint_sets.h"

#include <algorithm>
#include <numeric>

namespace cf {

DisjointSets::DisjointSets(size_t n) : m_parent(n) { std::iota(m_parent.begin(), m_parent.end(), 0); }

int DisjointSets::find(int x) {
  // Path halving: every other node on the way up skips to its grandparent.
  while (m_parent[static_cast<size_t>(x)] != x) {
    int& p = m_parent[static_cast<size_t>(x)];
    p = m_parent[static_cast<size_t>(p)];
    x = p;
  }
  return x;
}

bool DisjointSets::unite(int a, int b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  // The smaller root survives: it is the smallest member of both sets.
  m_parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
  return true;
}

}  // namespace cf

#include "util/disjoint_sets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace cf {
namespace {

TEST(DisjointSets, StartsAsSingletons) {
  DisjointSets s(4);
  EXPECT_EQ(s.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s.find(i), i);
}

TEST(DisjointSets, RepresentativeIsTheSmallestMember) {
  DisjointSets s(6);
  EXPECT_TRUE(s.unite(5, 3));
  EXPECT_TRUE(s.unite(4, 5));
  EXPECT_FALSE(s.unite(3, 4));  // already one set
  EXPECT_EQ(s.find(4), 3);
  EXPECT_TRUE(s.unite(1, 4));
  for (int i : {1, 3, 4, 5}) EXPECT_EQ(s.find(i), 1);
  EXPECT_EQ(s.find(0), 0);
  EXPECT_EQ(s.find(2), 2);
}

// Against a brute-force labelling over random unions, in random orders: the
// sets and their representatives agree whatever the order of the unions.
TEST(DisjointSets, MatchesBruteForceLabels) {
  std::mt19937 rng(7);
  const int n = 60;
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < 40; ++k) pairs.push_back({int(rng() % n), int(rng() % n)});
  std::vector<int> label(n);
  for (int i = 0; i < n; ++i) label[size_t(i)] = i;
  for (bool changed = true; changed;) {  // propagate minimum labels to a fixed point
    changed = false;
    for (auto [a, b] : pairs) {
      const int m = std::min(label[size_t(a)], label[size_t(b)]);
      if (label[size_t(a)] != m || label[size_t(b)] != m) changed = true;
      label[size_t(a)] = label[size_t(b)] = m;
    }
  }
  for (int round = 0; round < 3; ++round) {
    std::shuffle(pairs.begin(), pairs.end(), rng);
    DisjointSets s(n);
    for (auto [a, b] : pairs) s.unite(a, b);
    for (int i = 0; i < n; ++i) EXPECT_EQ(s.find(i), label[size_t(i)]) << i;
  }
}

}  // namespace
}  // namespace cf

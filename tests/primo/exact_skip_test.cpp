#include "primo/exact_skip.h"

#include <gtest/gtest.h>

#include <vector>

namespace cf::primo {
namespace {

// How many fresh factorisations in a row skip() turns to the clamp.
int skips_in_a_row(ExactSkip& s) {
  int n = 0;
  while (s.skip()) ++n;
  return n;
}

TEST(ExactSkip, OneFailureSkipsNothing) {
  ExactSkip s;
  s.record(true);
  EXPECT_EQ(s.pending(), 0);
  EXPECT_FALSE(s.skip());
}

TEST(ExactSkip, ConsecutiveFailuresSkipOneTwoFourThenEight) {
  ExactSkip s;
  s.record(true);
  std::vector<int> runs;
  // After each skipped run the next exact factorisation fails again.
  for (int k = 0; k < 6; ++k) {
    s.record(true);
    runs.push_back(skips_in_a_row(s));
  }
  EXPECT_EQ(runs, (std::vector<int>{1, 2, 4, 8, 8, 8}));
  EXPECT_EQ(ExactSkip::kMax, 8);
}

TEST(ExactSkip, ASuccessResetsTheSchedule) {
  ExactSkip s;
  for (int k = 0; k < 4; ++k) s.record(true);
  EXPECT_EQ(s.pending(), 4);
  EXPECT_EQ(skips_in_a_row(s), 4);
  s.record(false);
  s.record(true);  // a single failure after a success: no skip
  EXPECT_FALSE(s.skip());
  s.record(true);  // the second in a row: the schedule starts at 1 again
  EXPECT_EQ(skips_in_a_row(s), 1);
}

TEST(ExactSkip, SkipsAreUsedUpOnePerFactorisation) {
  ExactSkip s;
  for (int k = 0; k < 4; ++k) s.record(true);
  EXPECT_TRUE(s.skip());
  EXPECT_EQ(s.pending(), 3);
  EXPECT_TRUE(s.skip());
  EXPECT_EQ(s.pending(), 2);
}

}  // namespace
}  // namespace cf::primo

#include "primo/secant_history.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "slow_modes_problem.h"

namespace cf::primo {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

// Iterations of x ← x + α d, d = −H g with exact line search on ½xᵀAx − bᵀx,
// until |g| ≤ 1e-10 |b| (or 200); memory 0 is the plain preconditioned descent.
int iterations_to_converge(const SlowModesProblem& p, int memory, Vec& x) {
  const Eigen::LLT<Mat> h0(p.A0);
  SecantHistory history(memory);
  x = Vec::Zero(p.b.size());
  Vec g = p.A * x - p.b;
  for (int it = 1; it <= 200; ++it) {
    const Vec d = -history.apply(g, [&](const Vec& r) { return Vec(h0.solve(r)); });
    const double alpha = -g.dot(d) / d.dot(p.A * d);
    const Vec s = alpha * d;
    x += s;
    const Vec g1 = p.A * x - p.b;
    history.add(s, g1 - g);
    g = g1;
    if (g.norm() <= 1e-10 * p.b.norm()) return it;
  }
  return 201;
}

TEST(SecantHistory, CorrectsAFactorThatIsWrongAlongAFewDirections) {
  const SlowModesProblem p = slow_modes_problem(60, 3, 11);
  Vec x_plain, x_qn;
  const int plain = iterations_to_converge(p, 0, x_plain);
  const int qn = iterations_to_converge(p, 8, x_qn);
  const Vec exact = p.A.llt().solve(p.b);
  // With exact line searches on a quadratic L-BFGS is conjugate gradients
  // preconditioned by H0: the answer in (number of distinct eigenvalues of
  // H0·A) = 4 steps, up to rounding; the plain descent converges linearly
  // (condition number 60).
  EXPECT_LE(qn, 6) << "plain " << plain;
  EXPECT_GT(plain, 8 * qn);
  EXPECT_LT((x_qn - exact).norm(), 1e-8 * exact.norm());
}

TEST(SecantHistory, SatisfiesTheNewestSecantEquation) {
  const SlowModesProblem p = slow_modes_problem(20, 2, 5);
  const Eigen::LLT<Mat> h0(p.A0);
  const auto apply_h0 = [&](const Vec& r) { return Vec(h0.solve(r)); };
  SecantHistory history(3);
  std::mt19937 rng(3);
  std::normal_distribution<double> nd(0, 1);
  for (int k = 0; k < 5; ++k) {
    const Vec s = Vec::NullaryExpr(20, [&] { return nd(rng); });
    const Vec y = p.A * s;
    ASSERT_TRUE(history.add(s, y));
    // H y = s for the pair just added (BFGS), whatever came before.
    EXPECT_LT((history.apply(y, apply_h0) - s).norm(), 1e-10 * s.norm()) << k;
  }
  EXPECT_EQ(history.size(), 3);  // the memory: oldest pairs dropped
}

TEST(SecantHistory, SkipsPairsOfNonPositiveCurvatureAndFallsBackToH0) {
  const auto h0 = [](const Vec& r) { return Vec(2 * r); };
  SecantHistory history(4);
  const Vec s = Vec::Unit(3, 0), g(Vec::LinSpaced(3, 1, 3));
  EXPECT_FALSE(history.add(s, -s));               // sᵀy < 0: a negative curvature
  EXPECT_FALSE(history.add(s, Vec::Unit(3, 1)));  // sᵀy = 0
  EXPECT_EQ(history.size(), 0);
  EXPECT_EQ(history.apply(g, h0), 2 * g);  // no pair: the initial inverse alone
  SecantHistory none(0);
  EXPECT_FALSE(none.add(s, s));
  EXPECT_EQ(none.size(), 0);
}

}  // namespace
}  // namespace cf::primo

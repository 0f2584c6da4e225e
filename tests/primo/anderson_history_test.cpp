#include "primo/anderson_history.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "slow_modes_problem.h"

namespace cf::primo {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

// Iterations of the fixed-point map x ↦ x + A0⁻¹(b − A x) (slow_modes_problem.h:
// linear convergence at rate 1 − 1/20), accelerated with `memory` past steps (0: plain),
// until the residual is below 1e-10 of the first one (or 300).
int iterations_to_converge(const SlowModesProblem& p, int memory, Vec& x) {
  const Eigen::LLT<Mat> a0(p.A0);
  const auto weight = [&](const Vec& v) { return Vec(p.A0 * v); };
  AndersonHistory history(memory);
  x = Vec::Zero(p.b.size());
  Vec f_prev, dx_prev;
  const double f0 = Vec(a0.solve(p.b)).norm();
  for (int it = 1; it <= 300; ++it) {
    const Vec f = a0.solve(p.b - p.A * x);
    if (f.norm() <= 1e-10 * f0) return it - 1;
    if (f_prev.size() > 0) history.add(dx_prev, f - f_prev);
    const Vec dx = history.step(f, weight);
    x += dx;
    f_prev = f;
    dx_prev = dx;
  }
  return 301;
}

TEST(AndersonHistory, AcceleratesAMapThatIsSlowAlongAFewDirections) {
  const SlowModesProblem p = slow_modes_problem(60, 3, 11);
  Vec x_plain, x_aa;
  const int plain = iterations_to_converge(p, 0, x_plain);
  const int aa = iterations_to_converge(p, 5, x_aa);
  const Vec exact = p.A.llt().solve(p.b);
  // On a linear map Anderson type II is GMRES on the residual: the error
  // lives in the span of the 3 wrong directions after one step, so it is
  // gone in about 3 more, up to rounding; the plain map needs hundreds.
  EXPECT_LE(aa, 7) << "plain " << plain;
  EXPECT_GT(plain, 100);
  EXPECT_LT((x_aa - exact).norm(), 1e-8 * exact.norm());
}

TEST(AndersonHistory, ReturnsTheResidualWithoutColumnsAndSurvivesParallelOnes) {
  AndersonHistory history(3);
  const auto identity = [](const Vec& v) { return v; };
  const Vec f = Vec::LinSpaced(4, 1, 4);
  EXPECT_EQ(history.step(f, identity), f);
  // A zero change of the residual carries nothing.
  EXPECT_FALSE(history.add(Vec::Ones(4), Vec::Zero(4)));
  // Two identical columns: the least-squares system is singular but for
  // the ridge; the step stays finite and equals the one-column step.
  const Vec dx = Vec::Unit(4, 0), df = Vec::Unit(4, 1);
  EXPECT_TRUE(history.add(dx, df));
  const Vec one = history.step(f, identity);
  EXPECT_TRUE(history.add(dx, df));
  const Vec two = history.step(f, identity);
  ASSERT_TRUE(two.allFinite());
  EXPECT_LT((two - one).norm(), 1e-6);
  // γ = ⟨df, f⟩ / ⟨df, df⟩ = 2: the step is f − 2 (dx + df).
  EXPECT_LT((one - (f - 2 * (dx + df))).norm(), 1e-9);
  // The memory bound drops the oldest column.
  for (int k = 0; k < 5; ++k) history.add(dx, df);
  EXPECT_EQ(history.size(), 3);
  // Scaling every column scales γ inversely: the step is the same.
  const Vec before = history.step(f, identity);
  history.transform([](Vec& v) { v *= 2; });
  EXPECT_LT((history.step(f, identity) - before).norm(), 1e-9);
  history.clear();
  EXPECT_EQ(history.size(), 0);
}

}  // namespace
}  // namespace cf::primo

#include "primo/truncated_newton.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace cf::primo {
namespace {

constexpr int kN = 12;

// An SPD preconditioner M (tridiagonal, diagonal 3, off-diagonal −1) and a
// diagonal PSD "dropped curvature" N, so H = M − N as in the solver.
Eigen::MatrixXd preconditioner() {
  Eigen::MatrixXd M = 3 * Eigen::MatrixXd::Identity(kN, kN);
  for (int i = 0; i + 1 < kN; ++i) M(i, i + 1) = M(i + 1, i) = -1;
  return M;
}

Eigen::VectorXd gradient() {
  Eigen::VectorXd g(kN);
  for (int i = 0; i < kN; ++i) g(i) = 1.0 + 0.25 * i - 0.05 * i * i;
  return g;
}

struct Maps {
  VectorMap times_H, solve_M;
};

Maps maps(const Eigen::MatrixXd& H, const Eigen::MatrixXd& M) {
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  return {[H](const Eigen::VectorXd& x) { return Eigen::VectorXd(H * x); },
          [llt](const Eigen::VectorXd& r) { return Eigen::VectorXd(llt.solve(r)); }};
}

// The step for H, preconditioned by preconditioner().
TruncatedNewtonStep step_for(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, int max_iterations,
                             double forcing) {
  const Maps f = maps(H, preconditioner());
  return truncated_newton_step(g, f.times_H, f.solve_M, max_iterations, forcing);
}

double model(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::VectorXd& x) {
  return g.dot(x) + 0.5 * x.dot(H * x);
}

TEST(TruncatedNewton, SolvesAPositiveDefiniteSystemToTheForcingTerm) {
  const Eigen::MatrixXd M = preconditioner();
  Eigen::MatrixXd H = M;
  H.diagonal() -= Eigen::VectorXd::LinSpaced(kN, 0.0, 0.9);  // M's eigenvalues exceed 1: H stays SPD
  ASSERT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues()(0), 0);
  const Eigen::VectorXd g = gradient();
  const TruncatedNewtonStep s = step_for(H, g, 50, 1e-10);
  EXPECT_EQ(s.stop, TruncatedNewtonStop::residual);
  EXPECT_LE(s.iterations, kN);
  const Eigen::VectorXd exact = H.llt().solve(-g);
  EXPECT_LT((s.x - exact).norm(), 1e-8 * exact.norm());
  EXPECT_NEAR(s.model_decrease, -model(H, g, exact), 1e-10 * s.model_decrease);
  EXPECT_GE(s.model_decrease, s.first_decrease);
}

TEST(TruncatedNewton, FirstIterateIsThePreconditionedStepRescaledByItsCurvature) {
  const Eigen::MatrixXd M = preconditioner();
  Eigen::MatrixXd H = M;
  H.diagonal() -= Eigen::VectorXd::LinSpaced(kN, 0.5, 2.0);
  const Eigen::VectorXd g = gradient();
  const TruncatedNewtonStep s = step_for(H, g, 1, 0.1);
  EXPECT_EQ(s.stop, TruncatedNewtonStop::cap);
  EXPECT_EQ(s.iterations, 1);
  const Eigen::VectorXd z = M.llt().solve(-g);
  const double scale = z.dot(M * z) / z.dot(H * z);
  EXPECT_GT(scale, 1);  // H is softer than M along it: the step is longer
  EXPECT_LT((s.x - scale * z).norm(), 1e-12 * z.norm() * scale);
  EXPECT_NEAR(s.first_curvature_ratio, 1 / scale, 1e-12);
  EXPECT_NEAR(s.model_decrease, -model(H, g, s.x), 1e-12 * s.model_decrease);
}

// H indefinite (one unit's dropped curvature exceeds what M holds there):
// CG stops at negative curvature with a descent step that lowers the exact
// model more than the first iterate.
TEST(TruncatedNewton, StopsOnNegativeCurvatureWithADescentStep) {
  const Eigen::MatrixXd M = preconditioner();
  Eigen::MatrixXd H = M;
  H(kN - 1, kN - 1) -= 3.5;  // negative curvature at the far end, which −M⁻¹g barely sees
  H.diagonal().head(kN - 1) -= Eigen::VectorXd::Constant(kN - 1, 0.8);
  ASSERT_LT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues()(0), 0);
  Eigen::VectorXd g = gradient();
  g(kN - 1) = 0;
  g(kN - 2) = 0;
  const TruncatedNewtonStep s = step_for(H, g, 50, 1e-10);
  EXPECT_EQ(s.stop, TruncatedNewtonStop::negative_curvature);
  EXPECT_GE(s.iterations, 1);
  EXPECT_LT(g.dot(s.x), 0);
  EXPECT_NEAR(s.model_decrease, -model(H, g, s.x), 1e-10 * s.model_decrease);
  EXPECT_GT(s.model_decrease, s.first_decrease);
}

TEST(TruncatedNewton, NegativeCurvatureAlongTheFirstDirectionGivesThePreconditionedStep) {
  const Eigen::MatrixXd M = preconditioner();
  const Eigen::MatrixXd H = M - 4 * Eigen::MatrixXd::Identity(kN, kN);  // negative definite
  const Eigen::VectorXd g = gradient();
  const TruncatedNewtonStep s = step_for(H, g, 50, 0.1);
  EXPECT_EQ(s.stop, TruncatedNewtonStop::negative_curvature);
  EXPECT_EQ(s.iterations, 0);
  const Eigen::VectorXd z = M.llt().solve(-g);
  EXPECT_EQ(s.x, z);
  EXPECT_LT(g.dot(s.x), 0);
  EXPECT_NEAR(s.model_decrease, -model(H, g, s.x), 1e-12 * s.model_decrease);
}

}  // namespace
}  // namespace cf::primo

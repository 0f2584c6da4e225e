#pragma once
// A quadratic problem for the acceleration tests (secant_history_test,
// anderson_history_test): an SPD matrix A and a preconditioner A0 that is
// exact but for `wrong` directions, along which A0 is 20, 40, 60, ... times
// stiffer than A: the clamped factor along a sheet's soft modes.

#include <Eigen/Core>
#include <Eigen/QR>
#include <random>

namespace cf::primo {

struct SlowModesProblem {
  Eigen::MatrixXd A, A0;
  Eigen::VectorXd b;
};

inline SlowModesProblem slow_modes_problem(int n, int wrong, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> nd(0, 1);
  Eigen::MatrixXd Q = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return nd(rng); });
  Q = Eigen::HouseholderQR<Eigen::MatrixXd>(Q).householderQ();
  Eigen::VectorXd lam(n), lam0(n);
  for (int i = 0; i < n; ++i) lam(i) = 1 + 9.0 * i / (n - 1);
  lam0 = lam;
  for (int i = 0; i < wrong; ++i) lam0(i) = 20.0 * (i + 1) * lam(i);
  SlowModesProblem p;
  p.A = Q * lam.asDiagonal() * Q.transpose();
  p.A0 = Q * lam0.asDiagonal() * Q.transpose();
  p.b = Eigen::VectorXd::NullaryExpr(n, [&] { return nd(rng); });
  return p;
}

}  // namespace cf::primo

#include "primo/horn_fit.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <random>

namespace cf::primo {
namespace {

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// Reference: weighted Kabsch through the SVD of the cross-covariance.
RigidMotion kabsch_fit(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, const Eigen::VectorXd& w) {
  const Eigen::Vector3d c = x * w / w.sum(), cs = y * w / w.sum();
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (int k = 0; k < x.cols(); ++k) S += w(k) * (y.col(k) - cs) * (x.col(k) - c).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  RigidMotion m;
  m.R = svd.matrixU() * D * svd.matrixV().transpose();
  m.t = cs - m.R * c;
  return m;
}

struct PointSet {
  Eigen::Matrix3Xd x;
  Eigen::VectorXd w;
};

PointSet random_points(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1, 1), pw(0.1, 2);
  PointSet p{Eigen::Matrix3Xd(3, n), Eigen::VectorXd(n)};
  for (int k = 0; k < n; ++k) {
    p.x.col(k) = Eigen::Vector3d(u(rng) * 3, u(rng), u(rng) * 0.5);
    p.w(k) = pw(rng);
  }
  return p;
}

TEST(HornFit, RecoversRandomRigidMotions) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int trial = 0; trial < 200; ++trial) {
    const PointSet p = random_points(rng, 4 + trial % 20);
    RigidMotion truth{random_rotation(rng), Eigen::Vector3d(u(rng), u(rng), u(rng))};
    Eigen::Matrix3Xd y(3, p.x.cols());
    for (int k = 0; k < p.x.cols(); ++k) y.col(k) = truth.apply(p.x.col(k));
    const RigidMotion fit = horn_fit(p.x, y, p.w);
    EXPECT_LT((fit.R - truth.R).norm(), 1e-12) << trial;
    EXPECT_LT((fit.t - truth.t).norm(), 1e-11) << trial;
    EXPECT_NEAR(fit.R.determinant(), 1, 1e-14);
  }
}

TEST(HornFit, RecoversRotationsNearHalfTurn) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const double angle = std::numbers::pi - std::ldexp(1.0, -(trial % 40));  // π − 2^-k down to ~1e-12 below π
    const PointSet p = random_points(rng, 10);
    RigidMotion truth = RigidMotion::about_axis(Eigen::Vector3d(0.3, -1, 2), random_unit(rng),
                                                trial % 2 ? angle : std::numbers::pi);
    Eigen::Matrix3Xd y(3, p.x.cols());
    for (int k = 0; k < p.x.cols(); ++k) y.col(k) = truth.apply(p.x.col(k));
    const RigidMotion fit = horn_fit(p.x, y, p.w);
    EXPECT_LT((fit.R - truth.R).norm(), 1e-11) << trial;
    EXPECT_LT((fit.t - truth.t).norm(), 1e-10) << trial;
  }
}

TEST(HornFit, MatchesSvdFitOnNoisyPoints) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    const PointSet p = random_points(rng, 5 + trial % 30);
    // Rotations of every size, a fifth of them within 1e-3 of a half turn.
    const double angle =
        trial % 5 == 0 ? std::numbers::pi - 1e-3 * (trial % 7) / 7.0 : (trial % 97) / 97.0 * std::numbers::pi;
    RigidMotion truth = RigidMotion::about_axis(Eigen::Vector3d::Zero(), random_unit(rng), angle);
    truth.t = Eigen::Vector3d(1, 2, 3);
    Eigen::Matrix3Xd y(3, p.x.cols());
    for (int k = 0; k < p.x.cols(); ++k)
      y.col(k) = truth.apply(p.x.col(k)) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    const RigidMotion horn = horn_fit(p.x, y, p.w), svd = kabsch_fit(p.x, y, p.w);
    EXPECT_LT((horn.R - svd.R).norm(), 1e-9) << trial;
    EXPECT_LT((horn.t - svd.t).norm(), 1e-9) << trial;
  }
}

TEST(HornFit, RotationFromCovarianceIsProper) {
  // A reflection-like covariance still yields a proper rotation.
  Eigen::Matrix3d S = Eigen::Vector3d(1, 2, -3).asDiagonal();
  const Eigen::Matrix3d R = horn_rotation(S);
  EXPECT_NEAR(R.determinant(), 1, 1e-14);
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
}

}  // namespace
}  // namespace cf::primo

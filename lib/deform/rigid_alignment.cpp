#include "deform/rigid_alignment.h"

#include <Eigen/SVD>

#include "util/check.h"

namespace cf::deform {

primo::RigidMotion best_rigid_alignment(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to) {
  CHECK_EQ(from.rows(), to.rows());
  CHECK_GT(from.rows(), 0);
  const Eigen::RowVector3d cf = from.colwise().mean(), ct = to.colwise().mean();
  const Eigen::Matrix3d S = (from.rowwise() - cf).transpose() * (to.rowwise() - ct);
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // Flip the weakest axis when the best orthogonal map is a reflection.
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  primo::RigidMotion m;
  m.R = svd.matrixV() * D * svd.matrixU().transpose();
  m.t = ct.transpose() - m.R * cf.transpose();
  return m;
}

double max_deviation_after_alignment(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to) {
  const primo::RigidMotion m = best_rigid_alignment(from, to);
  const Eigen::MatrixX3d moved = (from * m.R.transpose()).rowwise() + m.t.transpose();
  return (moved - to).rowwise().norm().maxCoeff();
}

double bounding_box_diagonal(const Eigen::MatrixX3d& V) {
  if (V.rows() == 0) return 0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

}  // namespace cf::deform

#include "primo/horn_fit.h"

#include <Eigen/Eigenvalues>

#include "util/check.h"

namespace cf::primo {

Eigen::Matrix3d horn_rotation(const Eigen::Matrix3d& S) {
  const double xx = S(0, 0), xy = S(0, 1), xz = S(0, 2);
  const double yx = S(1, 0), yy = S(1, 1), yz = S(1, 2);
  const double zx = S(2, 0), zy = S(2, 1), zz = S(2, 2);
  Eigen::Matrix4d N;
  N << xx + yy + zz, yz - zy, zx - xz, xy - yx,  //
      yz - zy, xx - yy - zz, xy + yx, zx + xz,   //
      zx - xz, xy + yx, -xx + yy - zz, yz + zy,  //
      xy - yx, zx + xz, yz + zy, -xx - yy + zz;
  // N is symmetric by construction: the self-adjoint solver returns sorted
  // real eigenvalues and orthonormal vectors (a general solver would not).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(N);
  CHECK(eig.info() == Eigen::Success);
  const Eigen::Vector4d q = eig.eigenvectors().col(3);
  Eigen::Quaterniond quat(q(0), q(1), q(2), q(3));
  quat.normalize();
  return quat.toRotationMatrix();
}

RigidMotion horn_fit(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, const Eigen::VectorXd& w) {
  CHECK_EQ(x.cols(), y.cols());
  CHECK_EQ(x.cols(), w.size());
  const double W = w.sum();
  CHECK_GT(W, 0.0);
  const Eigen::Vector3d c = x * w / W, cs = y * w / W;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (Eigen::Index k = 0; k < x.cols(); ++k) S += w(k) * (x.col(k) - c) * (y.col(k) - cs).transpose();
  RigidMotion m;
  m.R = horn_rotation(S);
  m.t = cs - m.R * c;
  return m;
}

}  // namespace cf::primo

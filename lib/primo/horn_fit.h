#pragma once
// Closed-form absolute orientation (Horn 1987, unit quaternions), the
// projection of PriMo's linearised prism motions back onto rigid motions.

#include <Eigen/Core>

#include "primo/rigid_motion.h"

namespace cf::primo {

/// The rotation R maximising Σ w (y−c*)·R(x−c), given the weighted
/// cross-covariance S = Σ w (x−c)(y−c*)ᵀ (3×3): the unit eigenvector of the
/// largest eigenvalue of Horn's symmetric 4×4 matrix N, as a quaternion.
/// Double precision, self-adjoint eigen-solver; proper rotation always.
Eigen::Matrix3d horn_rotation(const Eigen::Matrix3d& S);

/// Weighted least-squares rigid motion onto matched points: minimises
/// Σ w_k |R x_k + t − y_k|². x, y: 3 by n; w: n non-negative weights with a
/// positive sum. t = c* − R c with c, c* the weighted centroids.
RigidMotion horn_fit(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, const Eigen::VectorXd& w);

}  // namespace cf::primo

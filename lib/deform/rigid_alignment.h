#pragma once
// The rigid motion that best maps one point set onto another (least squares,
// Kabsch/SVD), and how far apart they stay after it: how the robustness demo
// judges a shape "recovered up to a rigid motion".

#include <Eigen/Core>

#include "primo/rigid_motion.h"

namespace cf::deform {

/// The proper rigid motion M minimising Σ |M(from_k) − to_k|²; from, to: #P by 3, #P >= 1.
primo::RigidMotion best_rigid_alignment(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to);

/// max_k |M(from_k) − to_k| with M = best_rigid_alignment(from, to).
double max_deviation_after_alignment(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to);

/// Length of the diagonal of the axis-aligned bounding box of V (#V by 3).
double bounding_box_diagonal(const Eigen::MatrixX3d& V);

}  // namespace cf::deform

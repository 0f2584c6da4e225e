#pragma once
// A rigid motion x -> R x + t, the state of every prism (or rigid unit of
// prisms) in the PriMo solver.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cf::primo {

struct RigidMotion {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return R * x + t; }
  /// This motion followed by `next` (next ∘ this).
  RigidMotion then(const RigidMotion& next) const { return {next.R * R, next.R * t + next.t}; }
  RigidMotion inverse() const { return {R.transpose(), -(R.transpose() * t)}; }

  /// Rotation by `angle_rad` (right-handed) about the line through `point`
  /// along `axis` (need not be unit length, must be non-zero).
  static RigidMotion about_axis(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double angle_rad) {
    RigidMotion m;
    m.R = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
    m.t = point - m.R * point;
    return m;
  }
  static RigidMotion translation(const Eigen::Vector3d& t) { return {Eigen::Matrix3d::Identity(), t}; }
};

}  // namespace cf::primo

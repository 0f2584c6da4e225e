#pragma once
// A rigid motion x -> R x + t, the state of every prism (or rigid unit of
// prisms) in the PriMo solver.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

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
  /// The screw motion exp of the twist (w, v) taken at `point`: rotation by |w| (radians) about w
  /// through `point` while `point` itself moves along the helix whose tangent there is v. A unit
  /// step of many bodies whose twists are one rotation's velocity field (v = w × (point − p)) moves
  /// them all by exactly that rotation about the line through p.
  static RigidMotion twist(const Eigen::Vector3d& point, const Eigen::Vector3d& w, const Eigen::Vector3d& v) {
    const double th2 = w.squaredNorm(), th = std::sqrt(th2);
    // Rodrigues: R = I + a [w]× + b [w]×², and the translation V v with V = I + b [w]× + c [w]×².
    double a, b, c;
    if (th < 1e-4) {  // Taylor series, exact to rounding for these angles
      a = 1 - th2 / 6;
      b = 0.5 - th2 / 24;
      c = 1.0 / 6 - th2 / 120;
    } else {
      a = std::sin(th) / th;
      b = (1 - std::cos(th)) / th2;
      c = (th - std::sin(th)) / (th2 * th);
    }
    Eigen::Matrix3d W;
    W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    const Eigen::Matrix3d W2 = W * W;
    RigidMotion m;
    m.R = Eigen::Matrix3d::Identity() + a * W + b * W2;
    m.t = point + v + b * (W * v) + c * (W2 * v) - m.R * point;
    return m;
  }
  static RigidMotion translation(const Eigen::Vector3d& t) { return {Eigen::Matrix3d::Identity(), t}; }
};

}  // namespace cf::primo

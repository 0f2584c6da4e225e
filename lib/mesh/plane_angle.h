#pragma once
// The unsigned angle between two plane vectors, in [0, π], by atan2 of their
// cross and dot products (accurate near 0 and π, where acos of the
// normalised dot is not).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace cf::mesh {

inline double angle_between(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

/// The angle at o of the corner x–o–y.
inline double angle_at(const Eigen::Vector2d& o, const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
  return angle_between(x - o, y - o);
}

/// The angle of the wedge between the two consecutive directions of `sorted`
/// (ascending atan2 angles, at least two) that holds direction t (an atan2
/// angle).
inline double wedge_holding(const std::vector<double>& sorted, double t) {
  const auto it = std::upper_bound(sorted.begin(), sorted.end(), t);
  if (it == sorted.begin() || it == sorted.end()) return sorted.front() + 2 * std::numbers::pi - sorted.back();
  return *it - *(it - 1);
}

}  // namespace cf::mesh

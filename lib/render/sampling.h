#pragma once
// Warps from the unit square to directions and their densities, shared by the
// BSDFs and the path tracer. Directions are in a local frame with z up.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace cf::render {

/// sin and cos of 2π·u for u in [-1, 1] (the angles samplers draw): reduced
/// to the nearest quarter turn, then Taylor polynomials on [-π/4, π/4], whose
/// truncation error is below 5e-17. About a third of the instructions of
/// libm's sincos (callgrind), and plain arithmetic: the same bits on every
/// machine for one build.
inline void sincos_2pi(double u, double& s, double& c) {
  const double q = 4 * u;                             // quarter turns (exact)
  const int k = static_cast<int>(q + 4.5) - 4;        // nearest one: floor(q + 1/2) for q > -4.5
  const double x = (q - k) * (std::numbers::pi / 2);  // in [-π/4, π/4]
  const double x2 = x * x;
  // Taylor coefficients in x² of sin x / x and of cos x: (-1)^n / (2n+1)! and (-1)^n / (2n)!.
  constexpr double kSin[] = {
      1, -1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880, -1.0 / 39916800, 1.0 / 6227020800, -1.0 / 1307674368000};
  constexpr double kCos[] = {1,
                             -1.0 / 2,
                             1.0 / 24,
                             -1.0 / 720,
                             1.0 / 40320,
                             -1.0 / 3628800,
                             1.0 / 479001600,
                             -1.0 / 87178291200,
                             1.0 / 20922789888000};
  double sx = kSin[7], cx = kCos[8];
  for (int i = 6; i >= 0; --i) sx = sx * x2 + kSin[i];
  for (int i = 7; i >= 0; --i) cx = cx * x2 + kCos[i];
  sx *= x;
  // Quarter turn k: (sin, cos) rotate through (sx, cx), (cx, -sx), (-sx, -cx), (-cx, sx).
  const double turn[4] = {sx, cx, -sx, -cx};
  s = turn[k & 3];
  c = turn[(k + 1) & 3];
}

/// Concentric map of u in [0,1)² onto the unit disk (Shirley & Chiu): low
/// distortion keeps stratified samples stratified.
inline Eigen::Vector2d square_to_disk_concentric(const Eigen::Vector2d& u) {
  const double a = 2 * u.x() - 1, b = 2 * u.y() - 1;
  if (a == 0 && b == 0) return {0, 0};
  // φ = π/4 · b/a, or π/2 - π/4 · a/b: a 1/8 or 1/4 - 1/8 of a turn.
  double r, turns;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    turns = 0.125 * (b / a);
  } else {
    r = b;
    turns = 0.25 - 0.125 * (a / b);
  }
  double s, c;
  sincos_2pi(turns, s, c);
  return {r * c, r * s};
}

/// Cosine-weighted direction on the upper hemisphere (z >= 0); density cos θ / π.
inline Eigen::Vector3d square_to_cosine_hemisphere(const Eigen::Vector2d& u) {
  const Eigen::Vector2d d = square_to_disk_concentric(u);
  const double z = std::sqrt(std::max(0.0, 1 - d.squaredNorm()));
  return {d.x(), d.y(), z};
}

/// Density of square_to_cosine_hemisphere at w (per steradian).
inline double cosine_hemisphere_pdf(const Eigen::Vector3d& w) {
  return w.z() > 0 ? w.z() / std::numbers::pi : 0.0;
}

/// Uniform direction on the unit sphere; density 1 / 4π.
inline Eigen::Vector3d square_to_uniform_sphere(const Eigen::Vector2d& u) {
  const double z = 1 - 2 * u.x();
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  double s, c;
  sincos_2pi(u.y(), s, c);
  return {r * c, r * s, z};
}

/// Density of square_to_uniform_sphere (per steradian).
inline constexpr double uniform_sphere_pdf() { return 1 / (4 * std::numbers::pi); }

/// Uniform point in a triangle as barycentrics (b1, b2) of vertices 1 and 2.
inline Eigen::Vector2d square_to_triangle(const Eigen::Vector2d& u) {
  const double s = std::sqrt(u.x());
  return {1 - s, u.y() * s};
}

/// Orthonormal basis (s, t) completing the unit vector n to a right-handed frame
/// (Duff et al. 2017, branchless and continuous except at one point).
inline void orthonormal_basis(const Eigen::Vector3d& n, Eigen::Vector3d& s, Eigen::Vector3d& t) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  s = {1 + sign * n.x() * n.x() * a, sign * b, -sign * n.x()};
  t = {b, sign + n.y() * n.y() * a, -n.y()};
}

}  // namespace cf::render

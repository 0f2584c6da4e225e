#include "deform/scramble.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "util/check.h"

namespace cf::deform {

std::vector<primo::RigidMotion> scrambled_motions(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                                  const std::vector<bool>& scramble, std::uint64_t seed) {
  CHECK_EQ(static_cast<Eigen::Index>(scramble.size()), F.rows());
  const Eigen::Vector3d target = 0.5 * (V.colwise().minCoeff() + V.colwise().maxCoeff()).transpose();
  std::mt19937_64 rng(seed);
  // 53 random bits to [0, 1): std::uniform_real_distribution's algorithm is
  // left to the library, this is not.
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<primo::RigidMotion> out(static_cast<size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    if (!scramble[static_cast<size_t>(f)]) continue;
    const double u1 = uniform(), u2 = 2 * std::numbers::pi * uniform(), u3 = 2 * std::numbers::pi * uniform();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    const Eigen::Quaterniond q(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3));
    const Eigen::Vector3d c = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))).transpose() / 3.0;
    primo::RigidMotion& m = out[static_cast<size_t>(f)];
    m.R = q.normalized().toRotationMatrix();
    m.t = target - m.R * c;
  }
  return out;
}

}  // namespace cf::deform

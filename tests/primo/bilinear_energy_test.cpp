#include "primo/bilinear_energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cf::primo {
namespace {

Eigen::Vector3d random_vector(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return {u(rng), u(rng), u(rng)};
}

// 3-point Gauss–Legendre on [0,1]: exact to degree 5, so exact for the
// degree-(2,2) integrand |F_P − F_Q|² of two bilinear patches.
constexpr double kG3[3] = {0.5 - 0.5 * 0.7745966692414833770, 0.5, 0.5 + 0.5 * 0.7745966692414833770};
constexpr double kW3[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};

Eigen::Vector3d bilinear(const PatchCorners& c, double u, double v) {
  return (1 - u) * (1 - v) * c[0][0] + u * (1 - v) * c[1][0] + (1 - u) * v * c[0][1] + u * v * c[1][1];
}

TEST(BilinearEnergy, PatchClosedFormEqualsGaussQuadrature) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    // Two independent random patches; the energy is that of their corner differences.
    PatchCorners P, Q, d;
    for (int k = 0; k < 2; ++k)
      for (int l = 0; l < 2; ++l) {
        P[k][l] = random_vector(rng) * (1 + trial);
        Q[k][l] = random_vector(rng) * (1 + trial);
        d[k][l] = P[k][l] - Q[k][l];
      }
    double quad = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        quad += kW3[i] * kW3[j] * (bilinear(P, kG3[i], kG3[j]) - bilinear(Q, kG3[i], kG3[j])).squaredNorm();
    const double closed = bilinear_patch_energy(d);
    EXPECT_NEAR(closed, quad, 1e-13 * quad) << trial;
    // The 2-point rule the solver assembles from is exact too.
    double gauss2 = 0;
    for (const double s : kGauss2)
      for (const double t : kGauss2) gauss2 += 0.25 * bilinear(d, s, t).squaredNorm();
    EXPECT_NEAR(closed, gauss2, 1e-13 * quad) << trial;
  }
}

TEST(BilinearEnergy, PatchWeightsAreTheSixteenTermTable) {
  // Unit corner differences along x at single corners: E = 1/9 on the
  // diagonal, 1/18 and 1/36 for the cross terms.
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  PatchCorners d{};
  for (auto& row : d)
    for (auto& c : row) c.setZero();
  d[0][0] = x;
  EXPECT_DOUBLE_EQ(bilinear_patch_energy(d), 1.0 / 9);
  d[1][0] = x;  // + 2·1/18 cross term
  EXPECT_DOUBLE_EQ(bilinear_patch_energy(d), 2.0 / 9 + 2.0 / 18);
  d[1][0].setZero();
  d[1][1] = x;  // + 2·1/36
  EXPECT_DOUBLE_EQ(bilinear_patch_energy(d), 2.0 / 9 + 2.0 / 36);
}

TEST(BilinearEnergy, SegmentClosedFormEqualsGaussQuadrature) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a0 = random_vector(rng), a1 = random_vector(rng);
    const Eigen::Vector3d b0 = random_vector(rng), b1 = random_vector(rng);
    double quad = 0;
    for (const double s : kGauss2) quad += 0.5 * ((1 - s) * (a0 - b0) + s * (a1 - b1)).squaredNorm();
    const double closed = linear_segment_energy(a0 - b0, a1 - b1);
    EXPECT_NEAR(closed, quad, 1e-14 * (1 + quad)) << trial;
    // Independent check with the 3-point rule.
    double quad3 = 0;
    for (int i = 0; i < 3; ++i) quad3 += kW3[i] * ((1 - kG3[i]) * (a0 - b0) + kG3[i] * (a1 - b1)).squaredNorm();
    EXPECT_NEAR(closed, quad3, 1e-14 * (1 + quad)) << trial;
  }
}

}  // namespace
}  // namespace cf::primo

#include "render/multipole.h"

#include "render/fresnel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace cf::render {
namespace {

std::vector<MultipoleSlab> slabs() {
  std::vector<MultipoleSlab> s;
  for (double sa : {0.0, 0.001, 0.1, 3.0})
    for (double d : {0.02, 0.262, 2.0})
      for (double eta_lit : {1.0, 1.29})
        for (double eta_far : {1.0, 1.55})
          s.push_back({81.38 * (1 - 0.3315), sa, d, diffusion_boundary_a(eta_lit), diffusion_boundary_a(eta_far)});
  return s;
}

// The closed form is the limit of Donner & Jensen's truncated image series.
TEST(Multipole, ClosedFormEqualsDipoleSum) {
  for (const auto& s : slabs()) {
    if (s.sigma_a == 0) continue;  // the series converges only conditionally
    const MultipoleTotals a = multipole_slab_totals(s);
    const MultipoleTotals b = multipole_slab_totals_summed(s, 20000);
    EXPECT_NEAR(a.reflectance, b.reflectance, 1e-6) << s.sigma_a << " " << s.thickness;
    EXPECT_NEAR(a.transmittance, b.transmittance, 1e-6) << s.sigma_a << " " << s.thickness;
  }
}

// Each source's integrated flux is what the radial profile integrates to:
// check ∫ R(r) 2πr dr of the truncated profile against the truncated sum.
TEST(Multipole, ProfileIntegratesToTotals) {
  for (const auto& s : slabs()) {
    if (s.sigma_a < 0.1) continue;  // slowly decaying tails need an unbounded r range
    const int n = 10;
    const MultipoleTotals sum = multipole_slab_totals_summed(s, n);
    // Integrate in t = log r over [1e-7, 1e3] mm.
    double r_int = 0, t_int = 0;
    const int steps = 20000;
    const double t0 = std::log(1e-7), t1 = std::log(1e3), dt = (t1 - t0) / steps;
    for (int i = 0; i < steps; ++i) {
      const double r = std::exp(t0 + (i + 0.5) * dt);
      const MultipoleTotals p = multipole_slab_profile(s, r, n);
      r_int += p.reflectance * 2 * std::numbers::pi * r * r * dt;
      t_int += p.transmittance * 2 * std::numbers::pi * r * r * dt;
    }
    EXPECT_NEAR(r_int, sum.reflectance, 2e-3) << s.sigma_a << " " << s.thickness;
    EXPECT_NEAR(t_int, sum.transmittance, 2e-3) << s.sigma_a << " " << s.thickness;
  }
}

TEST(Multipole, NoAbsorptionConservesEnergy) {
  for (const auto& s : slabs()) {
    const MultipoleTotals t = multipole_slab_totals(s);
    EXPECT_GE(t.reflectance, 0);
    EXPECT_GE(t.transmittance, 0);
    if (s.sigma_a == 0)
      EXPECT_NEAR(t.reflectance + t.transmittance, 1, 1e-12);
    else
      EXPECT_LT(t.reflectance + t.transmittance, 1);
  }
}

TEST(Multipole, ThinnerSlabsTransmitMore) {
  for (double sa : {0.0, 0.001, 0.5}) {
    double previous = -1;
    for (double d : {4.0, 1.0, 0.5, 0.262, 0.1, 0.05}) {
      const MultipoleTotals t = multipole_slab_totals({54.4, sa, d, 2.0, 2.5});
      EXPECT_GT(t.transmittance, previous) << sa << " " << d;
      previous = t.transmittance;
    }
  }
}

TEST(Multipole, MoreAbsorptionReflectsAndTransmitsLess) {
  double r_prev = 2, t_prev = 2;
  for (double sa : {0.0, 0.001, 0.01, 0.1, 1.0, 10.0}) {
    const MultipoleTotals t = multipole_slab_totals({54.4, sa, 0.262, 2.0, 2.0});
    EXPECT_LT(t.reflectance, r_prev);
    EXPECT_LT(t.transmittance, t_prev);
    r_prev = t.reflectance;
    t_prev = t.transmittance;
  }
}

// Thick absorbing slabs approach the semi-infinite dipole total
// α'/2 (1 + e^{-4/3 A √(3(1-α'))}) e^{-√(3(1-α'))} (Jensen et al. 2001).
TEST(Multipole, ThickSlabMatchesDipole) {
  for (double A : {1.0, 2.5}) {
    const double ss = 10, sa = 0.5;
    const MultipoleTotals t = multipole_slab_totals({ss, sa, 1000, A, A});
    const double a = ss / (ss + sa), root = std::sqrt(3 * (1 - a));
    const double dipole = a / 2 * (1 + std::exp(-4.0 / 3 * A * root)) * std::exp(-root);
    EXPECT_NEAR(t.reflectance, dipole, 1e-12);
    EXPECT_NEAR(t.transmittance, 0, 1e-12);
  }
}

}  // namespace
}  // namespace cf::render

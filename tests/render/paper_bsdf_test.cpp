#include "render/paper_bsdf.h"

#include "render/fresnel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace cf::render {
namespace {

constexpr double kPi = std::numbers::pi;
using Vec3 = Eigen::Vector3d;

Vec3 direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

struct NamedParams {
  std::string name;
  PaperParams p;
};

// Parameter sets that exercise every branch: defaults, unequal faces, thin,
// tinted, strongly anisotropic phase, absorbing, and no absorption.
std::vector<NamedParams> parameter_sets() {
  std::vector<NamedParams> sets;
  sets.push_back({"default", {}});
  PaperParams faces;
  faces.ior_front = 1.1;
  faces.ior_back = 1.8;
  faces.roughness_front = 0.2;
  faces.roughness_back = 0.7;
  sets.push_back({"unequal_faces", faces});
  PaperParams thin;
  thin.thickness = 0.01;
  sets.push_back({"thin", thin});
  PaperParams tinted;
  tinted.tint_front = Color(0.9, 0.5, 0.2);
  tinted.tint_back = Color(0.3, 0.8, 0.6);
  sets.push_back({"tinted", tinted});
  PaperParams phase;
  phase.g_forward = 0.8;
  phase.g_backward = -0.5;
  phase.forward_weight = 0.7;
  phase.thickness = 0.05;
  sets.push_back({"anisotropic_thin", phase});
  PaperParams absorbing;
  absorbing.sigma_a = 5;
  sets.push_back({"absorbing", absorbing});
  PaperParams clear;
  clear.sigma_a = 0;
  sets.push_back({"no_absorption", clear});
  return sets;
}

// Directions on both sides, away from the exact pole so φ matters.
std::vector<Vec3> direction_grid() {
  std::vector<Vec3> dirs;
  for (double theta_deg : {3.0, 20.0, 40.0, 60.0, 80.0, 89.0})
    for (double phi_deg : {0.0, 50.0, 130.0, 250.0}) {
      const double t = theta_deg * kPi / 180, p = phi_deg * kPi / 180;
      dirs.push_back(direction(t, p));
      dirs.push_back(direction(kPi - t, p + 0.3));
    }
  return dirs;
}

TEST(PaperBsdf, Reciprocal) {
  const auto dirs = direction_grid();
  for (const auto& [name, p] : parameter_sets()) {
    const PaperBsdf bsdf(p);
    int checked = 0;
    for (const Vec3& a : dirs)
      for (const Vec3& b : dirs) {
        for (int l = 0; l < PaperBsdf::kLobeCount; ++l) {
          const auto lobe = PaperBsdf::Lobe(l);
          const Color fab = bsdf.eval_lobe(lobe, a, b), fba = bsdf.eval_lobe(lobe, b, a);
          for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(fab[c], fba[c], 1e-10 * (1 + std::abs(fab[c])))
                << name << " lobe " << l << " a " << a.transpose() << " b " << b.transpose();
        }
        const Color fab = bsdf.eval(a, b), fba = bsdf.eval(b, a);
        EXPECT_TRUE(fab.isFinite().all() && (fab >= 0).all()) << name;
        Color sum = Color::Zero();
        for (int l = 0; l < PaperBsdf::kLobeCount; ++l) sum += bsdf.eval_lobe(PaperBsdf::Lobe(l), a, b);
        EXPECT_NEAR((fab - sum).abs().maxCoeff(), 0, 1e-12 * (1 + sum.abs().maxCoeff())) << name;
        EXPECT_NEAR((fab - fba).abs().maxCoeff(), 0, 1e-10 * (1 + fab.abs().maxCoeff())) << name;
        ++checked;
      }
    EXPECT_EQ(checked, 48 * 48);
  }
}

// ∫ f |cos θi| dωi over the sphere for a fixed wo, estimated by sample()
// with stratified uniforms: mean and standard error per channel.
struct Estimate {
  Color mean = Color::Zero(), se = Color::Zero();
};

Estimate furnace(const Bsdf& bsdf, const Vec3& wo, int n_side, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0, 1);
  Color sum = Color::Zero(), sum2 = Color::Zero();
  const int n = n_side * n_side;
  for (int i = 0; i < n_side; ++i)
    for (int j = 0; j < n_side; ++j) {
      const Eigen::Vector2d u((i + u01(rng)) / n_side, (j + u01(rng)) / n_side);
      const auto s = bsdf.sample(wo, u01(rng), u);
      const Color w = s ? s->weight : Color::Zero();
      sum += w;
      sum2 += w * w;
    }
  Estimate e;
  e.mean = sum / n;
  // Stratification only lowers the variance; the iid bound is conservative.
  e.se = ((sum2 / n - e.mean * e.mean).max(0) / n).sqrt();
  return e;
}

std::vector<Vec3> furnace_directions() {
  std::vector<Vec3> dirs;
  for (double theta_deg : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0}) {
    dirs.push_back(direction(theta_deg * kPi / 180, 0.4));
    dirs.push_back(direction(kPi - theta_deg * kPi / 180, 2.0));
  }
  return dirs;
}

// R + T <= 1 for every parameter set, both sides, grazing included.
TEST(PaperBsdf, WhiteFurnaceNeverGainsEnergy) {
  std::mt19937_64 rng(11);
  for (const auto& [name, p] : parameter_sets()) {
    const PaperBsdf bsdf(p);
    for (const Vec3& wo : furnace_directions()) {
      const Estimate e = furnace(bsdf, wo, 160, rng);
      for (int c = 0; c < 3; ++c) {
        EXPECT_LE(e.mean[c], 1 + 4 * e.se[c]) << name << " wo " << wo.transpose();
        EXPECT_GT(e.mean[c], 0) << name;
      }
    }
  }
}

// What the model conserves exactly: with σa = 0 and white tints, light that
// enters the slab leaves it (single scattering, diffusion with R + T = 1, and
// the unscattered part) and the faces reflect what does not enter, so the
// furnace is 1. The tables (GGX albedo and single-scattering integrals)
// carry ~1e-3 of quadrature and interpolation error, the stated tolerance.
// With unequal faces the reciprocal construction of the unscattered lobe
// loses a little of that part, negligible at the default thickness.
TEST(PaperBsdf, WhiteFurnaceIsOneWithoutAbsorption) {
  std::mt19937_64 rng(12);
  for (double thickness : {0.262, 0.03, 0.005})
    for (bool unequal : {false, true}) {
      PaperParams p;
      p.sigma_a = 0;
      p.thickness = thickness;
      if (!unequal) {
        p.ior_back = p.ior_front;
        p.roughness_back = p.roughness_front;
      } else if (thickness < 0.1) {
        continue;
      }
      const PaperBsdf bsdf(p);
      for (const Vec3& wo : furnace_directions()) {
        const Estimate e = furnace(bsdf, wo, 160, rng);
        EXPECT_NEAR(e.mean[0], 1, 4 * e.se[0] + 2e-3)
            << "thickness " << thickness << " unequal " << unequal << " wo " << wo.transpose();
      }
    }
}

// With absorption the multipole's R + T < 1 and single scattering loses its
// albedo: the furnace falls, and falls further with more absorption.
TEST(PaperBsdf, AbsorptionRemovesEnergy) {
  std::mt19937_64 rng(13);
  const Vec3 wo = direction(0.5, 0.1);
  double previous = 2;
  for (double sa : {0.0, 0.01, 0.1, 1.0, 10.0}) {
    PaperParams p;
    p.sigma_a = sa;
    const Estimate e = furnace(PaperBsdf(p), wo, 200, rng);
    EXPECT_LT(e.mean[0], previous) << sa;
    previous = e.mean[0];
  }
  EXPECT_LT(previous, 0.5);
}

// The tables behind sampling and albedo() against an independent Monte Carlo
// integral of each lobe with its own sampling strategy.
TEST(PaperBsdf, LobeAlbedosMatchIntegrals) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u01(0, 1);
  for (const auto& [name, p] : parameter_sets()) {
    if (name == "tinted") continue;  // lobe albedos are untinted; tints tested below
    const PaperBsdf bsdf(p);
    for (const Vec3& wo : {direction(0.2, 0.3), direction(1.2, 1.0), direction(kPi - 0.7, 2.0)}) {
      const auto table = bsdf.lobe_albedos(wo);
      for (int l = 0; l < PaperBsdf::kLobeCount; ++l) {
        const auto lobe = PaperBsdf::Lobe(l);
        const int n_side = 200;
        double sum = 0, sum2 = 0;
        for (int i = 0; i < n_side; ++i)
          for (int j = 0; j < n_side; ++j) {
            const auto wi = bsdf.sample_lobe(lobe, wo, {(i + u01(rng)) / n_side, (j + u01(rng)) / n_side});
            double v = 0;
            if (wi) {
              const double pdf = bsdf.pdf_lobe(lobe, wo, *wi);
              if (pdf > 0) v = bsdf.eval_lobe(lobe, wo, *wi)[0] * std::abs(wi->z()) / pdf;
            }
            sum += v;
            sum2 += v * v;
          }
        const double n = n_side * n_side, mean = sum / n;
        const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
        EXPECT_NEAR(table[l], mean, 4 * se + 1e-3) << name << " lobe " << l << " wo " << wo.transpose();
      }
    }
  }
}

// Index-matched faces (η = 1: no reflection, T = 1) and an isotropic phase
// reduce single scattering to textbook 1D integrals over the exit cosine:
// R1(μ) = ϖ/2 ∫ (1 - e^{-τ(1/μ + 1/ν)}) ν / (μ + ν) dν (Chandrasekhar's
// ϖ/2 (1 - μ ln(1 + 1/μ)) for τ -> ∞), T1(μ) = ϖ/2 ∫ (e^{-τ/ν} - e^{-τ/μ}) ν / (ν - μ) dν,
// Checks the lobes, their attenuation and Jacobian bookkeeping and the tables
// in one go.
TEST(PaperBsdf, SingleScatteringMatchesSlabIntegrals) {
  for (double thickness : {0.001, 0.01, 0.05, 10.0}) {
    PaperParams p;
    p.ior_front = p.ior_back = 1;
    p.g_forward = p.g_backward = 0;
    p.sigma_s = 80;
    p.sigma_a = 20;
    p.thickness = thickness;
    const double albedo = 0.8, tau = 100 * thickness;
    const PaperBsdf bsdf(p);
    for (double mu : {0.15, 0.4, 0.75, 1.0}) {
      const int n = 20000;
      double r1 = 0, t1 = 0;
      for (int i = 0; i < n; ++i) {
        const double nu = (i + 0.5) / n;
        r1 += -std::expm1(-tau * (1 / mu + 1 / nu)) * nu / (mu + nu);
        const double d = nu - mu;
        t1 += std::abs(d) < 1e-9 ? tau / (mu * nu) * std::exp(-tau / mu) * nu
                                 : (std::exp(-tau / nu) - std::exp(-tau / mu)) * nu / d;
      }
      r1 *= albedo / 2 / n;
      t1 *= albedo / 2 / n;
      const auto a = bsdf.lobe_albedos(Vec3(std::sqrt(1 - mu * mu), 0, mu));
      // 1e-3: the stated accuracy of the tables (τ and μ interpolation, 24² quadrature).
      EXPECT_NEAR(a[PaperBsdf::kSingleReflect], r1, 1e-3) << thickness << " " << mu;
      EXPECT_NEAR(a[PaperBsdf::kSingleTransmit], t1, 1e-3) << thickness << " " << mu;
      EXPECT_NEAR(a[PaperBsdf::kSpecularFront], 0, 1e-12);
      if (thickness == 10.0) {
        EXPECT_NEAR(r1, albedo / 2 * (1 - mu * std::log(1 + 1 / mu)), 1e-6);
      }
    }
  }
}

TEST(PaperBsdf, SampleWeightIsEvalCosOverPdf) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u01(0, 1);
  for (const auto& [name, p] : parameter_sets()) {
    const PaperBsdf bsdf(p);
    int valid = 0;
    for (int i = 0; i < 4000; ++i) {
      const double ct = 2 * u01(rng) - 1;
      const Vec3 wo = direction(std::acos(ct), 2 * kPi * u01(rng));
      const auto s = bsdf.sample(wo, u01(rng), {u01(rng), u01(rng)});
      if (!s) continue;
      ++valid;
      ASSERT_NEAR(s->wi.norm(), 1, 1e-9);
      const double pdf = bsdf.pdf(wo, s->wi);
      ASSERT_GT(pdf, 0);
      EXPECT_NEAR(s->pdf, pdf, 1e-12 * pdf) << name;
      const Color expected = bsdf.eval(wo, s->wi) * std::abs(s->wi.z()) / pdf;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(s->weight[c], expected[c], 1e-12 * (1 + expected[c])) << name;
      EXPECT_TRUE(s->weight.isFinite().all());
    }
    EXPECT_GT(valid, 3900) << name;  // only GGX samples below the face are lost
  }
}

// ∫ pdf dω over the sphere is the probability that sample() returns a
// direction: at most 1, and close to it (GGX loses a few samples at grazing).
TEST(PaperBsdf, PdfIntegratesToAtMostOne) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u01(0, 1);
  for (const auto& [name, p] : parameter_sets()) {
    const PaperBsdf bsdf(p);
    for (const Vec3& wo : {direction(0.1, 0.0), direction(1.0, 0.5), direction(kPi - 1.4, 1.0)}) {
      // Uniform sphere, stratified in (cos θ, φ).
      const int n_side = 400;
      double sum = 0, sum2 = 0;
      for (int i = 0; i < n_side; ++i)
        for (int j = 0; j < n_side; ++j) {
          const double z = 1 - 2 * (i + u01(rng)) / n_side;
          const double phi = 2 * kPi * (j + u01(rng)) / n_side;
          const double r = std::sqrt(std::max(0.0, 1 - z * z));
          const double v = bsdf.pdf(wo, {r * std::cos(phi), r * std::sin(phi), z}) * 4 * kPi;
          sum += v;
          sum2 += v * v;
        }
      const double n = n_side * n_side, mean = sum / n;
      const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
      EXPECT_LE(mean, 1 + 4 * se) << name;
      EXPECT_GT(mean, 0.95) << name;
    }
  }
}

// ---- chi-square goodness of fit of sample() against pdf() -------------------

// Regularised upper incomplete gamma Q(a, x) (series / continued fraction).
double gamma_q(double a, double x) {
  if (x <= 0) return 1;
  const double log_prefix = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1) {
    double sum = 1 / a, term = sum;
    for (int n = 1; n < 10000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < 1e-15 * std::abs(sum)) break;
    }
    return 1 - sum * std::exp(log_prefix);
  }
  // Lentz's continued fraction for Γ(a, x).
  double b = x + 1 - a, c = 1e300, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < 1e-15) break;
  }
  return std::exp(log_prefix) * h;
}

TEST(ChiSquare, GammaQKnownValues) {
  EXPECT_NEAR(gamma_q(1, 2), std::exp(-2.0), 1e-12);  // Q(1, x) = e^{-x}
  EXPECT_NEAR(gamma_q(0.5, 0.5), std::erfc(std::sqrt(0.5)), 1e-12);
  EXPECT_NEAR(gamma_q(50, 60), 0.0844, 1e-3);  // χ²(100) at 120: p ≈ 0.084
}

// Histogram of n samples over a (θ, φ) grid of the sphere against the pdf
// integrated per bin (midpoint rule, 10×10 per bin); bins expecting fewer than 5 are
// pooled (Mitsuba's chi2 test). Returns the p-value.
template <class Sampler, class Pdf>
double chi2_p_value(Sampler&& sampler, Pdf&& pdf, int n, std::mt19937_64& rng, std::string* why) {
  constexpr int kTheta = 20, kPhi = 40;
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<double> observed(kTheta * kPhi, 0), expected(kTheta * kPhi, 0);
  for (int i = 0; i < n; ++i) {
    const auto w = sampler(u01(rng), Eigen::Vector2d(u01(rng), u01(rng)));
    if (!w) continue;
    const double theta = std::acos(std::clamp(w->z(), -1.0, 1.0));
    double phi = std::atan2(w->y(), w->x());
    if (phi < 0) phi += 2 * kPi;
    const int ti = std::min(kTheta - 1, int(theta / kPi * kTheta));
    const int pi = std::min(kPhi - 1, int(phi / (2 * kPi) * kPhi));
    observed[ti * kPhi + pi] += 1;
  }
  // Midpoint rule inside each bin: no node on the horizon, where the pdf of
  // the GGX lobes jumps to zero.
  constexpr int kSub = 10;
  const double dt = kPi / kTheta, dp = 2 * kPi / kPhi;
  for (int ti = 0; ti < kTheta; ++ti)
    for (int pi = 0; pi < kPhi; ++pi) {
      double sum = 0;
      for (int a = 0; a < kSub; ++a)
        for (int b = 0; b < kSub; ++b) {
          const double theta = (ti + (a + 0.5) / kSub) * dt, phi = (pi + (b + 0.5) / kSub) * dp;
          sum += pdf(direction(theta, phi)) * std::sin(theta);
        }
      expected[ti * kPhi + pi] = sum * (dt / kSub) * (dp / kSub) * n;
    }
  // Pool the low-expectation bins.
  double chi2 = 0, pooled_obs = 0, pooled_exp = 0;
  int dof = -1;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (expected[i] < 5) {
      pooled_obs += observed[i];
      pooled_exp += expected[i];
      continue;
    }
    const double d = observed[i] - expected[i];
    chi2 += d * d / expected[i];
    ++dof;
  }
  if (pooled_exp >= 5) {
    const double d = pooled_obs - pooled_exp;
    chi2 += d * d / pooled_exp;
    ++dof;
  } else if (pooled_obs > 2 * pooled_exp + 10) {
    *why = "samples where the pdf is ~0";
    return 0;
  }
  if (dof < 1) {
    *why = "too few bins";
    return 0;
  }
  *why = "chi2 " + std::to_string(chi2) + " dof " + std::to_string(dof);
  return gamma_q(dof / 2.0, chi2 / 2);
}

// Each lobe alone and the mixture, for several wo and parameter sets. The
// significance 0.01 is shared among all tests (Šidák correction).
TEST(PaperBsdf, ChiSquareSamplingMatchesPdf) {
  std::mt19937_64 rng(17);
  struct Case {
    std::string name;
    PaperParams p;
    Vec3 wo;
    int lobe;  // -1: mixture
  };
  std::vector<Case> cases;
  const auto sets = parameter_sets();
  for (const auto& set : sets) {
    if (set.name != "default" && set.name != "unequal_faces" && set.name != "thin") continue;
    for (const Vec3& wo : {direction(0.5, 0.2), direction(1.3, 1.0), direction(kPi - 0.9, 4.0)})
      for (int l = -1; l < PaperBsdf::kLobeCount; ++l) cases.push_back({set.name, set.p, wo, l});
  }
  const double alpha = 1 - std::pow(1 - 0.01, 1.0 / cases.size());
  int run = 0;
  for (const auto& c : cases) {
    const PaperBsdf bsdf(c.p);
    std::string why;
    double p_value;
    if (c.lobe < 0) {
      p_value = chi2_p_value(
          [&](double ul, const Eigen::Vector2d& u) -> std::optional<Vec3> {
            const auto s = bsdf.sample(c.wo, ul, u);
            return s ? std::optional<Vec3>(s->wi) : std::nullopt;
          },
          [&](const Vec3& wi) { return bsdf.pdf(c.wo, wi); }, 200000, rng, &why);
    } else {
      const auto lobe = PaperBsdf::Lobe(c.lobe);
      if (bsdf.lobe_probabilities(c.wo)[c.lobe] == 0) continue;  // lobe not on this side
      p_value = chi2_p_value([&](double, const Eigen::Vector2d& u) { return bsdf.sample_lobe(lobe, c.wo, u); },
                             [&](const Vec3& wi) { return bsdf.pdf_lobe(lobe, c.wo, wi); }, 200000, rng, &why);
    }
    ++run;
    EXPECT_GT(p_value, alpha) << c.name << " lobe " << c.lobe << " wo " << c.wo.transpose() << ": " << why;
  }
  EXPECT_GE(run, 30);
}

// ---- sanity -----------------------------------------------------------------

// Light from behind (wi on the back) seen from the front: the transmitted
// fraction grows as the sheet gets thinner.
TEST(PaperBsdf, BackLitTransmissionGrowsAsSheetThins) {
  for (double mu : {1.0, 0.6, 0.2}) {
    const Vec3 wo(std::sqrt(1 - mu * mu), 0, mu);
    double previous = -1;
    for (double d : {2.0, 1.0, 0.5, 0.262, 0.1, 0.05, 0.02, 0.005}) {
      PaperParams p;
      p.thickness = d;
      const auto a = PaperBsdf(p).lobe_albedos(wo);
      const double t = a[PaperBsdf::kSingleTransmit] + a[PaperBsdf::kDiffuseTransmit];
      EXPECT_GT(t, previous) << "thickness " << d << " mu " << mu;
      previous = t;
    }
  }
  // And the evaluated BSDF agrees at a pair of directions.
  const Vec3 wo = direction(0.3, 0), wi = direction(kPi - 0.4, 1);
  PaperParams thick, thin;
  thick.thickness = 0.5;
  thin.thickness = 0.1;
  EXPECT_GT(PaperBsdf(thin).eval(wo, wi)[0], PaperBsdf(thick).eval(wo, wi)[0]);
}

TEST(PaperBsdf, TintsScaleSubsurfaceLobesOnly) {
  PaperParams white, tinted;
  tinted.tint_front = Color(0.9, 0.5, 0.2);
  tinted.tint_back = Color(0.3, 0.8, 0.6);
  const PaperBsdf a(white), b(tinted);
  const Color t_t = (tinted.tint_front * tinted.tint_back).sqrt();
  for (const Vec3& wo : direction_grid())
    for (const Vec3& wi : direction_grid()) {
      const bool front = wo.z() > 0, same = wo.z() * wi.z() > 0;
      for (int l = 0; l < PaperBsdf::kLobeCount; ++l) {
        const auto lobe = PaperBsdf::Lobe(l);
        const Color fa = a.eval_lobe(lobe, wo, wi), fb = b.eval_lobe(lobe, wo, wi);
        Color expected = fa;
        if (lobe == PaperBsdf::kSingleReflect || lobe == PaperBsdf::kDiffuseReflect)
          expected = fa * (front ? tinted.tint_front : tinted.tint_back);
        else if (lobe == PaperBsdf::kSingleTransmit || lobe == PaperBsdf::kDiffuseTransmit)
          expected = fa * t_t;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(fb[c], expected[c], 1e-12 * (1 + fa[c]));
        (void)same;
      }
    }
  // The albedo AOV follows: the blue channel of a warm front tint drops.
  const Vec3 wo = direction(0.4, 0);
  EXPECT_LT(b.albedo(wo)[2], 0.5 * a.albedo(wo)[2]);
  EXPECT_GT(b.albedo(wo)[0], 0.8 * a.albedo(wo)[0]);
}

TEST(PaperBsdf, TwoSidedSymmetricWhenFacesAgree) {
  PaperParams p;
  p.ior_back = p.ior_front;
  p.roughness_back = p.roughness_front;
  const PaperBsdf bsdf(p);
  auto flip = [](const Vec3& w) { return Vec3(w.x(), w.y(), -w.z()); };
  for (const Vec3& wo : direction_grid())
    for (const Vec3& wi : direction_grid()) {
      const Color f = bsdf.eval(wo, wi), g = bsdf.eval(flip(wo), flip(wi));
      EXPECT_NEAR(f[0], g[0], 1e-12 * (1 + f[0]));
    }
}

TEST(PaperBsdf, AlbedoMatchesFurnace) {
  std::mt19937_64 rng(18);
  PaperParams p;
  p.tint_front = Color(0.8, 0.6, 0.4);
  const PaperBsdf bsdf(p);
  for (const Vec3& wo : {direction(0.3, 0), direction(kPi - 0.8, 0)}) {
    const Estimate e = furnace(bsdf, wo, 200, rng);
    const Color a = bsdf.albedo(wo);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], e.mean[c], 4 * e.se[c] + 2e-3);
  }
}

TEST(PaperBsdf, DefaultsAreTheDesignDefaults) {
  const PaperParams p;
  EXPECT_EQ(p.thickness, 0.262);
  EXPECT_EQ(p.sigma_s, 81.38);
  EXPECT_EQ(p.sigma_a, 0.001);
  EXPECT_EQ(p.g_forward, 0.335);
  EXPECT_EQ(p.g_backward, -0.841);
  EXPECT_EQ(p.forward_weight, 0.997);
  EXPECT_EQ(p.ior_front, 1.29);
  EXPECT_EQ(p.ior_back, 1.55);
  EXPECT_EQ(p.roughness_front, 0.419);
  EXPECT_EQ(p.roughness_back, 0.892);
  // Default paper: mostly diffuse reflection, a visible share transmitted.
  const PaperBsdf bsdf(p);
  const auto a = bsdf.lobe_albedos(Vec3(0, 0, 1));
  EXPECT_GT(a[PaperBsdf::kDiffuseReflect], 0.6);
  EXPECT_GT(a[PaperBsdf::kDiffuseTransmit], 0.05);
  EXPECT_LT(a[PaperBsdf::kSpecularFront], 0.1);
}

TEST(PaperBsdf, InvalidDirectionsGiveNothing) {
  const PaperBsdf bsdf{PaperParams{}};
  const Vec3 flat(1, 0, 0), up(0, 0, 1);
  EXPECT_EQ(bsdf.eval(flat, up).maxCoeff(), 0);
  EXPECT_EQ(bsdf.eval(up, flat).maxCoeff(), 0);
  EXPECT_EQ(bsdf.pdf(flat, up), 0);
  EXPECT_FALSE(bsdf.sample(flat, 0.5, {0.5, 0.5}));
  EXPECT_EQ(bsdf.albedo(flat).maxCoeff(), 0);
}

}  // namespace
}  // namespace cf::render

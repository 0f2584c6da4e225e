#pragma once
// The per-material tables of the paper BSDF (single-scattering escape,
// diffusion inputs, GGX albedos over optical thickness τ and cosine μ), and
// the process-wide cache that builds each once (~0.1-0.3 s). Internal to
// lib/render.

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/paper_bsdf.h"
#include "render/paper_single_scattering.h"

namespace cf::render::detail {

// Per-material tables. Per face: the GGX lobe's directional albedo E(μ), and
// so the boundary transmittance T(μ) = 1 - E(μ), the fraction of light
// arriving at cosine μ that enters the slab (Fresnel and masking losses both
// go inside, so the faces neither create nor destroy energy). Over (optical
// thickness τ, cosine μ): what light entering at μ does in the slab: escapes
// by single scattering (reflected SS_r / transmitted SS_t) or, scattering at
// least once more, K(μ) = T(μ) (1 - e^{-τ/μ'}) - SS_r(μ) - SS_t(μ), which feeds
// the diffusion lobes; and k = 2 ∫ K μ dμ, the normalisation of K as an exit
// distribution. U(μ) = T(μ) e^{-τ/μ'} is the light that crosses the slab
// unscattered; the rough far face spreads it, and the model sends it out as a
// diffuse transmission with the same symmetric construction (u = 2 ∫ U μ dμ). τ is sampled
// uniformly in τ / (1 + τ), μ uniformly in √μ (the albedos bend most at grazing angles).
struct PaperTable {
  static constexpr int kTau = 32, kMu = 32;
  static constexpr int kQuadMu = 24, kQuadPhi = 24;  // integration over exit directions
  static constexpr int kAlbedoQuad = 96;             // GGX albedo quadrature (n × n)
  Optics key;
  std::vector<double> spec[2];                             // [mu]
  std::vector<double> ss_r[2], ss_t[2], k_in[2], u_in[2];  // [tau][mu]
  std::vector<double> k_norm[2], u_norm[2];                // [tau]

  static double tau_of(int t) {
    const double u = double(t) / (kTau - 1);
    return t == kTau - 1 ? 1e6 : u / (1 - u);
  }
  static double mu_of(int m) {
    const double x = double(m) / (kMu - 1);
    return x * x;
  }
  static void mu_cell(double mu, int& m, double& f) {
    const double x = std::sqrt(std::clamp(mu, 0.0, 1.0)) * (kMu - 1);
    m = std::min(int(x), kMu - 2);
    f = x - m;
  }
  static MuCell cell_of(double mu) {
    MuCell c;
    mu_cell(mu, c.m, c.f);
    return c;
  }
  double specular_albedo(int side, MuCell c) const {
    return (1 - c.f) * spec[side][c.m] + c.f * spec[side][c.m + 1];
  }
  double specular_albedo(int side, double mu) const { return specular_albedo(side, cell_of(mu)); }
  double transmittance(int side, MuCell c) const { return std::max(0.0, 1 - specular_albedo(side, c)); }
  double transmittance(int side, double mu) const { return transmittance(side, cell_of(mu)); }
  // A [tau][mu] table at row t (exact τ node), interpolated in μ as PaperBsdf does.
  static double row_at(const std::vector<double>& v, int t, double mu) {
    int m;
    double f;
    mu_cell(mu, m, f);
    return (1 - f) * v[t * kMu + m] + f * v[t * kMu + m + 1];
  }
  // 2 ∫ v μ dμ of row t; linear in the table, so interpolating it in τ is exact.
  static double hemispherical(const std::vector<double>& v, int t) {
    constexpr int kFine = 512;
    double sum = 0;
    for (int i = 0; i < kFine; ++i) {
      const double mu = (i + 0.5) / kFine;
      sum += row_at(v, t, mu) * mu;
    }
    return 2 * sum / kFine;
  }

  explicit PaperTable(const Optics& o);
};

/// The table for an optics key, built on first use; thread-safe, lives as
/// long as the process.
const PaperTable& paper_table(const Optics& o);

}  // namespace cf::render::detail

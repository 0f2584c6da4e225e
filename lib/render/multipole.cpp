#include "render/multipole.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cf::render {
namespace {

// Geometry shared by the three evaluations. Depth z runs from the lit face
// (z = 0) into the slab; the extrapolated boundaries sit at -zb_lit and
// thickness + zb_far.
struct Geometry {
  double alpha_reduced, sigma_tr, zr, zb_lit, zb_far, d, period;
};

Geometry geometry(const MultipoleSlab& s) {
  Geometry g;
  const double sigma_t_reduced = s.sigma_s_reduced + s.sigma_a;
  g.alpha_reduced = sigma_t_reduced > 0 ? s.sigma_s_reduced / sigma_t_reduced : 0;
  const double D = 1 / (3 * sigma_t_reduced);
  g.sigma_tr = std::sqrt(s.sigma_a / D);
  g.zr = std::min(1 / sigma_t_reduced, s.thickness);
  g.zb_lit = 2 * s.a_lit * D;
  g.zb_far = 2 * s.a_far * D;
  g.d = s.thickness;
  g.period = 2 * (g.d + g.zb_lit + g.zb_far);
  return g;
}

// cosh(x) sinh(a) / sinh(b) for x, a >= 0 and x + a <= b, written with
// exponentials of non-positive arguments only (no overflow for thick slabs).
double cosh_sinh_over_sinh(double x, double a, double b) {
  return std::exp(x + a - b) * (1 + std::exp(-2 * x)) * std::expm1(-2 * a) / (2 * std::expm1(-2 * b));
}

}  // namespace

MultipoleTotals multipole_slab_totals(const MultipoleSlab& slab) {
  const Geometry g = geometry(slab);
  if (!(g.alpha_reduced > 0)) return {};
  // Between the extrapolated boundaries (u = z + zb_lit in [0, L]) the fluence
  // of a unit source at u0 is the 1D Green's function of D φ'' = σa φ; the flux
  // -D φ' at each physical face is the closed sum of the image series.
  const double L = g.period / 2;
  const double u0 = g.zr + g.zb_lit;
  const double k = g.sigma_tr;
  MultipoleTotals t;
  if (k * L < 1e-12) {  // no absorption: the linear profile
    t.reflectance = g.alpha_reduced * (L - u0) / L;
    t.transmittance = g.alpha_reduced * u0 / L;
    return t;
  }
  t.reflectance = g.alpha_reduced * cosh_sinh_over_sinh(k * g.zb_lit, k * (L - u0), k * L);
  t.transmittance = g.alpha_reduced * cosh_sinh_over_sinh(k * g.zb_far, k * u0, k * L);
  return t;
}

MultipoleTotals multipole_slab_totals_summed(const MultipoleSlab& slab, int n) {
  const Geometry g = geometry(slab);
  auto source = [&](double z) {  // upward flux through a plane at height z above the source
    return 0.5 * (z > 0 ? 1.0 : -1.0) * std::exp(-g.sigma_tr * std::abs(z));
  };
  MultipoleTotals t;
  for (int i = -n; i <= n; ++i) {
    const double zr = g.zr + i * g.period;                  // real source
    const double zv = -2 * g.zb_lit - g.zr + i * g.period;  // its negative image
    t.reflectance += source(zr) - source(zv);
    t.transmittance += source(g.d - zr) - source(g.d - zv);
  }
  t.reflectance *= g.alpha_reduced;
  t.transmittance *= g.alpha_reduced;
  return t;
}

MultipoleTotals multipole_slab_profile(const MultipoleSlab& slab, double r, int n) {
  const Geometry g = geometry(slab);
  // Flux of a point source through a plane at signed height z: z (1 + σtr d) e^{-σtr d} / (4π d³).
  auto source = [&](double z) {
    const double dist = std::sqrt(r * r + z * z);
    return z * (1 + g.sigma_tr * dist) * std::exp(-g.sigma_tr * dist) /
           (4 * std::numbers::pi * dist * dist * dist);
  };
  MultipoleTotals t;
  for (int i = -n; i <= n; ++i) {
    const double zr = g.zr + i * g.period;
    const double zv = -2 * g.zb_lit - g.zr + i * g.period;
    t.reflectance += source(zr) - source(zv);
    t.transmittance += source(g.d - zr) - source(g.d - zv);
  }
  t.reflectance *= g.alpha_reduced;
  t.transmittance *= g.alpha_reduced;
  return t;
}

}  // namespace cf::render

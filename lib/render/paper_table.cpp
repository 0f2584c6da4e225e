#include "render/paper_table.h"

#include <memory>
#include <mutex>
#include <numbers>

#include "render/fresnel.h"
#include "render/microfacet.h"

namespace cf::render::detail {
namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

PaperTable::PaperTable(const Optics& o) : key(o) {
  for (int s = 0; s < 2; ++s) {
    spec[s].resize(kMu);
    for (int m = 0; m < kMu; ++m)
      spec[s][m] = ggx_reflection_albedo_quadrature(mu_of(m), o.alpha[s], o.eta[s], kAlbedoQuad);
  }
  // Exit transmittances at the quadrature nodes, per face.
  std::vector<double> mu_q(kQuadMu), t_q[2];
  for (int q = 0; q < kQuadMu; ++q) mu_q[q] = (q + 0.5) / kQuadMu;
  for (int s = 0; s < 2; ++s) {
    t_q[s].resize(kQuadMu);
    for (int q = 0; q < kQuadMu; ++q) t_q[s][q] = transmittance(s, mu_q[q]);
  }
  const double dmu = 1.0 / kQuadMu, dphi = kPi / kQuadPhi;
  for (int s = 0; s < 2; ++s) {
    ss_r[s].assign(kTau * kMu, 0);
    ss_t[s].assign(kTau * kMu, 0);
    k_in[s].assign(kTau * kMu, 0);
    u_in[s].assign(kTau * kMu, 0);
    k_norm[s].assign(kTau, 0);
    u_norm[s].assign(kTau, 0);
    const double zs = s == 0 ? 1 : -1;
    for (int t = 0; t < kTau; ++t) {
      const double tau = tau_of(t);
      for (int m = 0; m < kMu; ++m) {
        const double mu = std::max(mu_of(m), 1e-6);
        const Eigen::Vector3d wi(std::sqrt(1 - mu * mu), 0, zs * mu);  // global frame
        const double ti = transmittance(s, mu);
        double r = 0, tr = 0;
        if (tau > 0)
          for (int q = 0; q < kQuadMu; ++q) {
            const double mo = mu_q[q], so = std::sqrt(1 - mo * mo);
            for (int p = 0; p < kQuadPhi; ++p) {
              // wi lies in the xz-plane, so the integrand is even in φ: [0, π] twice.
              const double phi = (p + 0.5) * dphi;
              const Eigen::Vector3d w(so * std::cos(phi), so * std::sin(phi), mo);
              r += single_reflection(o, s, tau, w, to_face(wi, s), t_q[s][q], ti) * mo;
              tr += single_transmission(o, tau, to_face(w, 1 - s), wi, t_q[1 - s][q], ti) * mo;
            }
          }
        const double scale = 2 * dmu * dphi;
        r *= scale;
        tr *= scale;
        const double unscattered = std::exp(-tau / refracted_cosine(mu, o.eta[s]));
        ss_r[s][t * kMu + m] = r;
        ss_t[s][t * kMu + m] = tr;
        k_in[s][t * kMu + m] = std::max(0.0, ti * (1 - unscattered) - r - tr);
        u_in[s][t * kMu + m] = ti * unscattered;
      }
      k_norm[s][t] = hemispherical(k_in[s], t);
      u_norm[s][t] = hemispherical(u_in[s], t);
    }
  }
}

// The table for an optics key: a thread-local hit for the common case (every
// hit on one material), otherwise a locked search of the process-wide list,
// building on first use (~0.2 s per material).
const PaperTable& paper_table(const Optics& o) {
  thread_local const PaperTable* last = nullptr;
  if (last && last->key == o) return *last;
  static std::mutex mutex;
  static std::vector<std::unique_ptr<PaperTable>> tables;
  std::lock_guard<std::mutex> lock(mutex);
  for (const auto& t : tables)
    if (t->key == o) return *(last = t.get());
  tables.push_back(std::make_unique<PaperTable>(o));
  return *(last = tables.back().get());
}

}  // namespace cf::render::detail

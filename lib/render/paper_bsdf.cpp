#include "render/paper_bsdf.h"

// The paper BSDF of Papas, de Mesa and Jensen 2014 ("A Physically-Based BSDF
// for Modeling the Appearance of Paper"): a thin slab of fibres between two
// rough dielectric faces, seen from either side (z > 0 is the front face,
// z < 0 the back). Per face s (index η_s, GGX width α_s = roughness_s):
//
//  - specular: GGX reflection F(wo·h) D G2 / (4 |cos o| |cos i|), height-
//    correlated Smith G2, Fresnel at the microfacet angle (reciprocal).
//  - boundary transmittance T_s(μ) = 1 - E_s(μ), E_s the specular lobe's
//    directional albedo: what the face does not reflect enters the slab.
//  - single scattering (Hanrahan & Krueger 1993) in reflection and
//    transmission: directions refract at the mean surface, scatter once by
//    the two-lobe Henyey-Greenstein phase, attenuate along both internal
//    paths over the optical thickness τ = (σs + σa) thickness; weighted by
//    T on entry and exit and by the single-scattering albedo σs / σt.
//  - multiple scattering: the multipole diffusion totals R and T of the slab
//    (Donner & Jensen 2005, integrated over r in closed form, multipole.h)
//    distributed near-Lambertian as f = R K_s(μo) K_s(μi) / (π k_s) and
//    f = T K_f(μf) K_b(μb) / (π max(k_f, k_b)), where K_s(μ) is the light
//    entering at μ that neither escapes by single scattering nor crosses the
//    slab unscattered, and k_s = 2 ∫ K_s μ dμ. This symmetric product is
//    reciprocal, and its integral over wi is exactly R K_s(μo): without
//    absorption (R + T = 1) every bit of light that enters comes out.
//  - unscattered light U(μ) = T(μ) e^{-τ/μ'} crosses the sheet; the rough far
//    face spreads it, and it leaves through the diffuse transmission lobe with
//    the same product construction.
//  - tints multiply the subsurface lobes: tint_s for reflection on side s,
//    sqrt(tint_front tint_back) for transmission (symmetric, so reciprocal).
//
// Energy: with σa = 0 and white tints the furnace is 1 (to the ~1e-3 of the
// tables) whenever the faces agree; with unequal faces the transmission lobes
// use the smaller of the two directions' totals (reciprocity) and the
// multiple-scattering remainder goes to reflection, while a little of the
// unscattered light is lost (negligible unless the sheet is nearly clear).
// Approximations: the published model's structure with the above energy
// bookkeeping; refraction at the smooth mean surface for single scattering;
// diffusion exit distribution shaped by K rather than by T alone; tables in
// τ and μ per material (built once, ~0.1-0.3 s, shared by all threads).
//
// Indices below 1 are taken as 1, roughness is clamped to [1e-3, 1].
// Units: only optical depths σ · thickness enter, so σ and thickness need
// only be reciprocal units of each other (σ per mm, thickness in mm assumed).

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "render/fresnel.h"
#include "render/henyey_greenstein.h"
#include "render/microfacet.h"
#include "render/multipole.h"
#include "render/paper_single_scattering.h"
#include "render/paper_table.h"
#include "render/sampling.h"
#include "util/check.h"

namespace cf::render {
namespace {

constexpr double kPi = std::numbers::pi;
using detail::Optics;
using detail::paper_table;
using detail::PaperTable;
using detail::side_of;
using detail::single_reflection;
using detail::single_transmission;
using detail::to_face;

double mean(const Color& c) { return c.mean(); }

}  // namespace

PaperBsdf::PaperBsdf(const PaperParams& p) : m_p(p) {
  static std::atomic<std::uint64_t> next_id{1};
  m_id = next_id.fetch_add(1, std::memory_order_relaxed);
  // The scene loader reports bad values to the user; here they are bugs.
  CHECK(p.thickness >= 0 && p.sigma_s >= 0 && p.sigma_a >= 0);
  CHECK(std::abs(p.g_forward) < 1 && std::abs(p.g_backward) < 1);
  CHECK(p.forward_weight >= 0 && p.forward_weight <= 1);
  const double sigma_t = p.sigma_s + p.sigma_a;
  Optics o;
  o.albedo = sigma_t > 0 ? p.sigma_s / sigma_t : 0;
  o.g_forward = p.g_forward;
  o.g_backward = p.g_backward;
  o.w_forward = p.forward_weight;
  // Fibres are denser than air; an index below 1 (not paper) is taken as 1.
  o.eta[0] = std::max(1.0, p.ior_front);
  o.eta[1] = std::max(1.0, p.ior_back);
  o.alpha[0] = std::clamp(p.roughness_front, 1e-3, 1.0);
  o.alpha[1] = std::clamp(p.roughness_back, 1e-3, 1.0);
  m_table = &paper_table(o);
  m_tau = sigma_t * p.thickness;

  const double u = std::clamp(m_tau / (1 + m_tau), 0.0, 1.0) * (PaperTable::kTau - 1);
  m_tau_index = std::min(int(u), PaperTable::kTau - 2);
  m_tau_frac = u - m_tau_index;

  // Multipole totals for light entering each face.
  const double g = henyey_greenstein_two_lobe_mean(p.g_forward, p.g_backward, p.forward_weight);
  // Consecutive hits on one material usually share the thickness (unless a
  // thickness texture varies it): remember the last totals per thread.
  struct Memo {
    const detail::PaperTable* table = nullptr;
    double sigma_s = 0, sigma_a = 0, thickness = -1;
    MultipoleTotals front, back;
  };
  thread_local Memo memo;
  if (memo.table != m_table || memo.sigma_s != p.sigma_s || memo.sigma_a != p.sigma_a ||
      memo.thickness != p.thickness) {
    MultipoleSlab slab{p.sigma_s * (1 - g), p.sigma_a, p.thickness, diffusion_boundary_a(o.eta[0]),
                       diffusion_boundary_a(o.eta[1])};
    memo.front = multipole_slab_totals(slab);
    std::swap(slab.a_lit, slab.a_far);
    memo.back = slab.a_lit == slab.a_far ? memo.front : multipole_slab_totals(slab);
    memo.table = m_table;
    memo.sigma_s = p.sigma_s;
    memo.sigma_a = p.sigma_a;
    memo.thickness = p.thickness;
  }
  const MultipoleTotals front = memo.front, back = memo.back;
  m_Rd = front.reflectance;
  m_Td = front.transmittance;

  for (int s = 0; s < 2; ++s) {
    const auto& kn = m_table->k_norm[s];
    m_k[s] = (1 - m_tau_frac) * kn[m_tau_index] + m_tau_frac * kn[m_tau_index + 1];
  }
  m_k_max = std::max(m_k[0], m_k[1]);
  for (int s = 0; s < 2; ++s) {
    const auto& un = m_table->u_norm[s];
    m_u[s] = (1 - m_tau_frac) * un[m_tau_index] + m_tau_frac * un[m_tau_index + 1];
  }
  m_u_max = std::max(m_u[0], m_u[1]);
  // With different faces the two transmittances differ slightly; the lobe
  // uses the smaller so that it can be reciprocal, and each side's
  // reflection keeps the rest of its multiple-scattering total.
  m_ms_t = std::min(front.transmittance, back.transmittance);
  const double total[2] = {front.reflectance + front.transmittance, back.reflectance + back.transmittance};
  for (int s = 0; s < 2; ++s) m_ms_r[s] = m_k_max > 0 ? total[s] - m_ms_t * m_k[1 - s] / m_k_max : 0;
  m_tint_t = (p.tint_front * p.tint_back).sqrt();
}

double PaperBsdf::table_value(const std::vector<double>& values, double mu) const {
  return table_value(values, PaperTable::cell_of(mu));
}

// The μ cell is found once per direction (a square root) and shared by the
// lookups at that direction.
double PaperBsdf::table_value(const std::vector<double>& values, detail::MuCell c) const {
  const int m = c.m;
  const double f = c.f;
  const double* row0 = &values[m_tau_index * PaperTable::kMu];
  const double* row1 = row0 + PaperTable::kMu;
  const double v0 = (1 - f) * row0[m] + f * row0[m + 1];
  const double v1 = (1 - f) * row1[m] + f * row1[m + 1];
  return (1 - m_tau_frac) * v0 + m_tau_frac * v1;
}

double PaperBsdf::multiple_in(int side, double mu) const { return table_value(m_table->k_in[side], mu); }
double PaperBsdf::multiple_in(int side, detail::MuCell c) const { return table_value(m_table->k_in[side], c); }

Color PaperBsdf::eval_lobe(Lobe lobe, const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  if (wo.z() == 0 || wi.z() == 0) return Color::Zero();
  const int so = side_of(wo), si = side_of(wi);
  const Optics& o = m_table->key;
  const Color& tint = so == 0 ? m_p.tint_front : m_p.tint_back;
  switch (lobe) {
    case kSpecularFront:
    case kSpecularBack: {
      const int s = lobe == kSpecularFront ? 0 : 1;
      if (so != s || si != s) return Color::Zero();
      return Color::Constant(GgxReflection(o.alpha[s], o.eta[s]).eval(to_face(wo, s), to_face(wi, s)));
    }
    case kSingleReflect: {
      if (so != si) return Color::Zero();
      const Eigen::Vector3d a = to_face(wo, so), b = to_face(wi, so);
      return tint * single_reflection(o, so, m_tau, a, b, m_table->transmittance(so, a.z()),
                                      m_table->transmittance(so, b.z()));
    }
    case kSingleTransmit: {
      if (so == si) return Color::Zero();
      return m_tint_t * single_transmission(o, m_tau, wo, wi, m_table->transmittance(so, std::abs(wo.z())),
                                            m_table->transmittance(si, std::abs(wi.z())));
    }
    case kDiffuseReflect: {
      if (so != si || !(m_k[so] > 0)) return Color::Zero();
      return tint * (m_ms_r[so] * multiple_in(so, std::abs(wo.z())) * multiple_in(so, std::abs(wi.z())) /
                     (kPi * m_k[so]));
    }
    case kDiffuseTransmit: {
      if (so == si) return Color::Zero();
      const double mo = std::abs(wo.z()), mi = std::abs(wi.z());
      double f = 0;
      if (m_k_max > 0) f += m_ms_t * multiple_in(so, mo) * multiple_in(si, mi) / (kPi * m_k_max);
      if (m_u_max > 0)
        f += table_value(m_table->u_in[so], mo) * table_value(m_table->u_in[si], mi) / (kPi * m_u_max);
      return m_tint_t * f;
    }
    default:
      return Color::Zero();
  }
}

double PaperBsdf::pdf_lobe(Lobe lobe, const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  if (wo.z() == 0 || wi.z() == 0) return 0;
  const int so = side_of(wo), si = side_of(wi);
  const Optics& o = m_table->key;
  switch (lobe) {
    case kSpecularFront:
    case kSpecularBack: {
      const int s = lobe == kSpecularFront ? 0 : 1;
      if (so != s || si != s) return 0;
      return GgxReflection(o.alpha[s], o.eta[s]).pdf(to_face(wo, s), to_face(wi, s));
    }
    case kSingleReflect:
    case kDiffuseReflect:
      return so == si ? std::abs(wi.z()) / kPi : 0;
    case kSingleTransmit:
    case kDiffuseTransmit:
      return so != si ? std::abs(wi.z()) / kPi : 0;
    default:
      return 0;
  }
}

std::optional<Eigen::Vector3d> PaperBsdf::sample_lobe(Lobe lobe, const Eigen::Vector3d& wo,
                                                      const Eigen::Vector2d& u) const {
  return lobe_direction(lobe, wo, u);
}

// Inline in sample() (measured: fewer instructions than GCC's own choice
// to call it; the same for eval_pdf(at_wo, ...) below).
[[gnu::always_inline]] inline std::optional<Eigen::Vector3d> PaperBsdf::lobe_direction(
    Lobe lobe, const Eigen::Vector3d& wo, const Eigen::Vector2d& u) const {
  if (wo.z() == 0) return std::nullopt;
  const int so = side_of(wo);
  const Optics& o = m_table->key;
  switch (lobe) {
    case kSpecularFront:
    case kSpecularBack: {
      const int s = lobe == kSpecularFront ? 0 : 1;
      if (so != s) return std::nullopt;
      const auto wi = GgxReflection(o.alpha[s], o.eta[s]).sample(to_face(wo, s), u);
      if (!wi) return std::nullopt;
      return to_face(*wi, s);
    }
    case kSingleReflect:
    case kDiffuseReflect:
      return to_face(square_to_cosine_hemisphere(u), so);
    case kSingleTransmit:
    case kDiffuseTransmit:
      return to_face(square_to_cosine_hemisphere(u), 1 - so);
    default:
      return std::nullopt;
  }
}

// The id, not only the address, names the BSDF in the memo: a per-hit one
// may be rebuilt with other parameters where the last was.
const PaperBsdf::WoTerms& PaperBsdf::wo_terms(const Eigen::Vector3d& wo) const {
  struct Memo {
    std::uint64_t id = 0;
    Eigen::Vector3d wo;
    WoTerms terms;
  };
  thread_local Memo memo;
  if (memo.id == m_id && memo.wo == wo) return memo.terms;
  memo.terms = compute_wo_terms(wo);
  memo.id = m_id;
  memo.wo = wo;
  return memo.terms;
}

std::array<double, PaperBsdf::kLobeCount> PaperBsdf::lobe_albedos(const Eigen::Vector3d& wo) const {
  return wo_terms(wo).albedos;
}

std::array<double, PaperBsdf::kLobeCount> PaperBsdf::lobe_probabilities(const Eigen::Vector3d& wo) const {
  return wo_terms(wo).prob;
}

PaperBsdf::WoTerms PaperBsdf::compute_wo_terms(const Eigen::Vector3d& wo) const {
  WoTerms w;
  if (wo.z() == 0) return w;
  const int s = side_of(wo);
  const detail::MuCell mu = PaperTable::cell_of(std::abs(wo.z()));
  auto& a = w.albedos;
  const Lobe spec = s == 0 ? kSpecularFront : kSpecularBack;
  a[spec] = m_table->specular_albedo(s, mu);
  a[kSingleReflect] = table_value(m_table->ss_r[s], mu);
  a[kSingleTransmit] = table_value(m_table->ss_t[s], mu);
  const double k = multiple_in(s, mu);
  const double u = table_value(m_table->u_in[s], mu);
  a[kDiffuseReflect] = m_ms_r[s] * k;
  a[kDiffuseTransmit] =
      (m_k_max > 0 ? m_ms_t * k * m_k[1 - s] / m_k_max : 0) + (m_u_max > 0 ? u * m_u[1 - s] / m_u_max : 0);
  w.cell = mu;
  w.t = std::max(0.0, 1 - a[spec]);  // m_table->transmittance(s, mu)
  w.k = k;
  w.u = u;

  // The lobe choice: albedos times the tints' means, normalised.
  auto& p = w.prob;
  p = a;
  const double tr = mean(s == 0 ? m_p.tint_front : m_p.tint_back), tt = mean(m_tint_t);
  p[kSingleReflect] *= tr;
  p[kDiffuseReflect] *= tr;
  p[kSingleTransmit] *= tt;
  p[kDiffuseTransmit] *= tt;
  double sum = 0;
  for (double& x : p) sum += (x = std::max(0.0, x));
  if (!(sum > 0)) {
    p = {};
    return w;
  }
  for (double& x : p) x /= sum;
  return w;
}

// The sum of eval_lobe over the lobes, sharing the per-direction lookups
// (the path tracer calls this once per light sample and bounce).
Color PaperBsdf::eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  return eval_pdf(wo_terms(wo), wo, wi, nullptr);
}

double PaperBsdf::pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  return mixture_pdf(lobe_probabilities(wo), wo, wi);
}

Color PaperBsdf::eval_pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double& pdf) const {
  return eval_pdf(wo_terms(wo), wo, wi, &pdf);
}

// eval(), and with pdf also mixture_pdf() into *pdf (the same expressions):
// wo's cell and lookups from at_wo, wi's and the face's GGX half vector
// computed once. Inline in its callers (measured, as lobe_direction()).
[[gnu::always_inline]] inline Color PaperBsdf::eval_pdf(const WoTerms& at_wo, const Eigen::Vector3d& wo,
                                                        const Eigen::Vector3d& wi, double* pdf) const {
  if (pdf) *pdf = 0;
  if (wo.z() == 0 || wi.z() == 0) return Color::Zero();
  const int so = side_of(wo), si = side_of(wi);
  const Optics& o = m_table->key;
  const double mi = std::abs(wi.z());
  const detail::MuCell ci = PaperTable::cell_of(mi);
  const double to = at_wo.t, ti = m_table->transmittance(si, ci);
  const double ko = at_wo.k, ki = multiple_in(si, ci);
  const auto& prob = at_wo.prob;
  if (so == si) {
    const Eigen::Vector3d a = to_face(wo, so), b = to_face(wi, so);
    const GgxReflection ggx(o.alpha[so], o.eta[so]);
    double spec;
    if (pdf) {
      double spec_pdf = 0;
      spec = ggx.eval_pdf(a, b, spec_pdf);
      const Lobe spec_lobe = so == 0 ? kSpecularFront : kSpecularBack;
      *pdf = (prob[kSingleReflect] + prob[kDiffuseReflect]) * (mi / kPi);
      if (prob[spec_lobe] > 0) *pdf += prob[spec_lobe] * spec_pdf;
    } else {
      spec = ggx.eval(a, b);
    }
    double sub = single_reflection(o, so, m_tau, a, b, to, ti);
    if (m_k[so] > 0) sub += m_ms_r[so] * ko * ki / (kPi * m_k[so]);
    return spec + (so == 0 ? m_p.tint_front : m_p.tint_back) * sub;
  }
  if (pdf) *pdf = (prob[kSingleTransmit] + prob[kDiffuseTransmit]) * (mi / kPi);
  double sub = single_transmission(o, m_tau, wo, wi, to, ti);
  if (m_k_max > 0) sub += m_ms_t * ko * ki / (kPi * m_k_max);
  if (m_u_max > 0) sub += at_wo.u * table_value(m_table->u_in[si], ci) / (kPi * m_u_max);
  return m_tint_t * sub;
}

// Every lobe but the face's own GGX samples the cosine hemisphere of the
// side it leaves on, so they share one density: one GGX pdf per call instead
// of a pdf_lobe() per lobe (the other face's GGX lobe has probability 0).
double PaperBsdf::mixture_pdf(const std::array<double, kLobeCount>& prob, const Eigen::Vector3d& wo,
                              const Eigen::Vector3d& wi) const {
  if (wo.z() == 0 || wi.z() == 0) return 0;
  const int so = side_of(wo), si = side_of(wi);
  const double cosine = std::abs(wi.z()) / kPi;
  if (so != si) return (prob[kSingleTransmit] + prob[kDiffuseTransmit]) * cosine;
  const Lobe spec = so == 0 ? kSpecularFront : kSpecularBack;
  double p = (prob[kSingleReflect] + prob[kDiffuseReflect]) * cosine;
  if (prob[spec] > 0) p += prob[spec] * pdf_lobe(spec, wo, wi);
  return p;
}

std::optional<BsdfSample> PaperBsdf::sample(const Eigen::Vector3d& wo, double u_lobe,
                                            const Eigen::Vector2d& u) const {
  const WoTerms& at_wo = wo_terms(wo);  // nothing below asks the memo again
  const auto& prob = at_wo.prob;
  int lobe = -1;
  double acc = 0;
  for (int l = 0; l < kLobeCount; ++l) {
    if (prob[l] <= 0) continue;
    acc += prob[l];
    lobe = l;
    if (u_lobe < acc) break;
  }
  if (lobe < 0) return std::nullopt;
  const auto wi = lobe_direction(Lobe(lobe), wo, u);
  if (!wi || wi->z() == 0) return std::nullopt;
  BsdfSample s;
  s.wi = *wi;
  const Color f = eval_pdf(at_wo, wo, *wi, &s.pdf);
  if (!(s.pdf > 0)) return std::nullopt;
  s.weight = f * std::abs(wi->z()) / s.pdf;
  return s;
}

Color PaperBsdf::albedo(const Eigen::Vector3d& wo) const {
  const auto& a = wo_terms(wo).albedos;
  if (wo.z() == 0) return Color::Zero();
  const Color& tint = side_of(wo) == 0 ? m_p.tint_front : m_p.tint_back;
  return Color::Constant(a[kSpecularFront] + a[kSpecularBack]) + tint * (a[kSingleReflect] + a[kDiffuseReflect]) +
         m_tint_t * (a[kSingleTransmit] + a[kDiffuseTransmit]);
}

}  // namespace cf::render

#include "render/paper_single_scattering.h"

#include <algorithm>
#include <cmath>

#include "render/fresnel.h"
#include "render/henyey_greenstein.h"

namespace cf::render::detail {
namespace {

double phase(const Optics& o, double cos_theta) {
  return henyey_greenstein_two_lobe(cos_theta, o.g_forward, o.g_backward, o.w_forward);
}

// Attenuation factor of single scattering through the slab between internal
// cosines a and b: (e^{-τ/b} - e^{-τ/a}) / (b - a), symmetric in a and b.
double transmission_attenuation(double tau, double a, double b) {
  if (b < a) std::swap(a, b);                // factor out the larger exponential: no 0 · ∞
  const double x = tau * (b - a) / (a * b);  // τ/a - τ/b >= 0
  const double eb = std::exp(-tau / b);
  if (std::abs(x) < 1e-9) return eb * tau / (a * b);
  return eb * (x > 38 ? 1.0 : -std::expm1(-x)) / (b - a);  // 1 - e^{-x} rounds to 1 beyond 38
}

}  // namespace

// Single scattering back out of the face it entered (Hanrahan & Krueger 1993
// with refraction at the face): directions refract at the smooth mean
// surface, scatter once by the phase function, attenuate along both paths.
// wo, wi in the face frame (z > 0); to, ti the boundary transmittances.
double single_reflection(const Optics& o, int side, double tau, const Eigen::Vector3d& wo,
                         const Eigen::Vector3d& wi, double to, double ti) {
  const double eta = o.eta[side];
  const double mo = refracted_cosine(wo.z(), eta), mi = refracted_cosine(wi.z(), eta);
  const Eigen::Vector3d t_in(-wi.x() / eta, -wi.y() / eta, -mi);  // propagating into the slab
  const Eigen::Vector3d t_out(wo.x() / eta, wo.y() / eta, mo);    // propagating out
  // Beyond x = 38, e^{-x} < 2^-54 and 1 - e^{-x} rounds to 1: the same bits
  // without the call (thick sheets are almost always there).
  const double x = tau * (1 / mi + 1 / mo);
  const double att = (x > 38 ? 1.0 : -std::expm1(-x)) / (mi + mo);
  // 1/η²: the solid-angle compression at the entry face (the radiance gain η²
  // on entry and loss 1/η² on exit cancel).
  return o.albedo * ti * to * phase(o, t_in.dot(t_out)) * att / (eta * eta);
}

// Single scattering through the sheet, wi and wo on opposite sides (global
// frame). With different face indices the Jacobian 1/η² becomes 1/(η_i η_o),
// the symmetric choice (exact when the indices agree).
double single_transmission(const Optics& o, double tau, const Eigen::Vector3d& wo, const Eigen::Vector3d& wi,
                           double to, double ti) {
  const int so = side_of(wo), si = side_of(wi);
  const double eo = o.eta[so], ei = o.eta[si];
  const double mo = refracted_cosine(std::abs(wo.z()), eo), mi = refracted_cosine(std::abs(wi.z()), ei);
  const double zi = wi.z() > 0 ? 1.0 : -1.0, zo = -zi;
  const Eigen::Vector3d t_in(-wi.x() / ei, -wi.y() / ei, -zi * mi);
  const Eigen::Vector3d t_out(wo.x() / eo, wo.y() / eo, zo * mo);
  return o.albedo * ti * to * phase(o, t_in.dot(t_out)) * transmission_attenuation(tau, mi, mo) / (ei * eo);
}

}  // namespace cf::render::detail

#include "render/diffuse_bsdf.h"

#include <cmath>
#include <numbers>

#include "render/sampling.h"

namespace cf::render {

Color DiffuseBsdf::eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  if (wo.z() * wi.z() <= 0) return Color::Zero();
  return m_albedo * std::numbers::inv_pi;
}

double DiffuseBsdf::pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  if (wo.z() * wi.z() <= 0) return 0;
  return std::abs(wi.z()) * std::numbers::inv_pi;
}

Color DiffuseBsdf::eval_pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double& pdf) const {
  if (wo.z() * wi.z() <= 0) {
    pdf = 0;
    return Color::Zero();
  }
  pdf = std::abs(wi.z()) * std::numbers::inv_pi;
  return m_albedo * std::numbers::inv_pi;
}

std::optional<BsdfSample> DiffuseBsdf::sample(const Eigen::Vector3d& wo, double, const Eigen::Vector2d& u) const {
  if (wo.z() == 0) return std::nullopt;
  // Cosine-weighted hemisphere (Malley), on wo's side of the sheet.
  const double r = std::sqrt(u.x());
  const double z = std::sqrt(std::max(0.0, 1 - u.x()));
  if (z <= 0) return std::nullopt;
  double sin_phi, cos_phi;
  sincos_2pi(u.y(), sin_phi, cos_phi);
  BsdfSample s;
  s.wi = {r * cos_phi, r * sin_phi, wo.z() > 0 ? z : -z};
  s.pdf = z * std::numbers::inv_pi;
  s.weight = m_albedo;
  return s;
}

}  // namespace cf::render

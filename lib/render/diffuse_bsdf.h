#pragma once
// A two-sided Lambertian reflector: the validation material (its furnace and
// analytic-scene answers are known exactly) and a ground for the studio.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/bsdf.h"
#include "render/sampling.h"

namespace cf::render {

/// f = albedo / π for wo and wi on the same side of the sheet, 0 across it.
/// eval_pdf() and sample() are inline: the path tracer calls them directly
/// (the class is final) at every vertex on a Lambertian surface.
class DiffuseBsdf final : public Bsdf {
 public:
  explicit DiffuseBsdf(const Color& albedo) : m_albedo(albedo) {}

  Color eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override;
  double pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override;
  Color eval_pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double& pdf) const override;
  std::optional<BsdfSample> sample(const Eigen::Vector3d& wo, double u_lobe,
                                   const Eigen::Vector2d& u) const override;
  Color albedo(const Eigen::Vector3d& wo) const override { return m_albedo; }

 private:
  Color m_albedo;
};

inline Color DiffuseBsdf::eval_pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double& pdf) const {
  if (wo.z() * wi.z() <= 0) {
    pdf = 0;
    return Color::Zero();
  }
  pdf = std::abs(wi.z()) * std::numbers::inv_pi;
  return m_albedo * std::numbers::inv_pi;
}

inline std::optional<BsdfSample> DiffuseBsdf::sample(const Eigen::Vector3d& wo, double,
                                                     const Eigen::Vector2d& u) const {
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

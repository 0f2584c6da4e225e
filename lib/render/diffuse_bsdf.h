#pragma once
// A two-sided Lambertian reflector: the validation material (its furnace and
// analytic-scene answers are known exactly) and a ground for the studio.

#include "render/bsdf.h"

namespace cf::render {

/// f = albedo / π for wo and wi on the same side of the sheet, 0 across it.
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

}  // namespace cf::render

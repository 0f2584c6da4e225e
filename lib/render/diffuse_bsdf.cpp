#include "render/diffuse_bsdf.h"

#include <cmath>
#include <numbers>

namespace cf::render {

Color DiffuseBsdf::eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  if (wo.z() * wi.z() <= 0) return Color::Zero();
  return m_albedo * std::numbers::inv_pi;
}

double DiffuseBsdf::pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  if (wo.z() * wi.z() <= 0) return 0;
  return std::abs(wi.z()) * std::numbers::inv_pi;
}

}  // namespace cf::render

#include "render/microfacet.h"

#include "render/fresnel.h"
#include "render/sampling.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cf::render {

double GgxReflection::eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  if (wo.z() <= 0 || wi.z() <= 0) return 0;
  const Eigen::Vector3d h = (wo + wi).normalized();
  // F at the microfacet's own angle, the same seen from either direction, so
  // the lobe stays reciprocal.
  const double F = fresnel_dielectric(wo.dot(h), m_eta);
  const double G2 = 1 / (1 + smith_lambda(wo) + smith_lambda(wi));
  return F * distribution(h) * G2 / (4 * wo.z() * wi.z());
}

double GgxReflection::pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
  if (wo.z() <= 0 || wi.z() <= 0) return 0;
  const Eigen::Vector3d h = (wo + wi).normalized();
  // Visible normals: D_wo(h) = G1(wo) max(0, wo·h) D(h) / cos θo, and the
  // reflection Jacobian 1 / (4 wo·h) cancels wo·h.
  const double G1 = 1 / (1 + smith_lambda(wo));
  return G1 * distribution(h) / (4 * wo.z());
}

Eigen::Vector3d GgxReflection::visible_normal(const Eigen::Vector3d& wo, const Eigen::Vector2d& u) const {
  // Stretch to the hemisphere configuration, sample the projected disk, unstretch.
  const Eigen::Vector3d vh = Eigen::Vector3d(m_alpha * wo.x(), m_alpha * wo.y(), wo.z()).normalized();
  const double len2 = vh.x() * vh.x() + vh.y() * vh.y();
  const Eigen::Vector3d t1 =
      len2 > 0 ? Eigen::Vector3d(-vh.y(), vh.x(), 0) / std::sqrt(len2) : Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3d t2 = vh.cross(t1);
  const double r = std::sqrt(u.x());
  double sin_phi, cos_phi;
  sincos_2pi(u.y(), sin_phi, cos_phi);
  const double p1 = r * cos_phi;
  double p2 = r * sin_phi;
  const double s = 0.5 * (1 + vh.z());
  p2 = (1 - s) * std::sqrt(std::max(0.0, 1 - p1 * p1)) + s * p2;
  const Eigen::Vector3d nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1 - p1 * p1 - p2 * p2)) * vh;
  return Eigen::Vector3d(m_alpha * nh.x(), m_alpha * nh.y(), std::max(1e-12, nh.z())).normalized();
}

std::optional<Eigen::Vector3d> GgxReflection::sample(const Eigen::Vector3d& wo, const Eigen::Vector2d& u) const {
  if (wo.z() <= 0) return std::nullopt;
  const Eigen::Vector3d h = visible_normal(wo, u);
  const Eigen::Vector3d wi = 2 * wo.dot(h) * h - wo;
  if (wi.z() <= 0) return std::nullopt;
  return wi;
}

double ggx_reflection_albedo_quadrature(double mu, double alpha, double eta, int n) {
  mu = std::clamp(mu, 1e-4, 1.0);
  const GgxReflection lobe(alpha, eta);
  const Eigen::Vector3d wo(std::sqrt(1 - mu * mu), 0, mu);
  const double G1 = 1 / (1 + lobe.smith_lambda(wo));
  // Under visible-normal sampling f cos θi / pdf = F G2 / G1: smooth, so a
  // midpoint rule over the square is accurate at every roughness.
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto wi = lobe.sample(wo, {(i + 0.5) / n, (j + 0.5) / n});
      if (!wi) continue;
      const Eigen::Vector3d h = (wo + *wi).normalized();
      const double G2 = 1 / (1 + lobe.smith_lambda(wo) + lobe.smith_lambda(*wi));
      sum += fresnel_dielectric(wo.dot(h), eta) * G2 / G1;
    }
  return sum / (n * n);
}

}  // namespace cf::render

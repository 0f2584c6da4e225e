#pragma once
// GGX (Trowbridge-Reitz) reflection off a rough dielectric face, with
// height-correlated Smith masking-shadowing and sampling of the distribution
// of visible normals (Heitz 2018). All directions are in the face's frame:
// z is the face normal, both directions on the z > 0 side.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "render/fresnel.h"

namespace cf::render {

/// GGX reflection lobe of one face: f = F(wo·h) D(h) G2(wo, wi) / (4 cos θo cos θi).
class GgxReflection {
 public:
  /// alpha: GGX width (clamped to [1e-3, 1]), eta: relative index of the face (> 0).
  GgxReflection(double alpha, double eta);

  /// Normal distribution D(h) per steradian of projected area (h unit, z > 0).
  double distribution(const Eigen::Vector3d& h) const;
  /// Smith Λ(w), the masking auxiliary function.
  double smith_lambda(const Eigen::Vector3d& w) const;
  /// BRDF value without the cosine; 0 unless both directions have z > 0.
  double eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const;
  /// Density of sample(wo, ·) at wi (per steradian).
  double pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const;
  /// eval() and pdf() together, sharing the half vector, D and Λ(wo).
  double eval_pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double& pdf) const;
  /// Visible-normal sample of wi for wo (z > 0); empty when wi falls below the face.
  std::optional<Eigen::Vector3d> sample(const Eigen::Vector3d& wo, const Eigen::Vector2d& u) const;

  double alpha() const { return m_alpha; }
  double eta() const { return m_eta; }

 private:
  Eigen::Vector3d visible_normal(const Eigen::Vector3d& wo, const Eigen::Vector2d& u) const;
  double m_alpha, m_eta;
};

// Inline: the paper BSDF evaluates a face at every light sample and bounce.
inline GgxReflection::GgxReflection(double alpha, double eta)
    : m_alpha(std::clamp(alpha, 1e-3, 1.0)), m_eta(eta) {}

inline double GgxReflection::distribution(const Eigen::Vector3d& h) const {
  const double c2 = h.z() * h.z();
  if (c2 <= 0) return 0;
  const double a2 = m_alpha * m_alpha;
  const double d = c2 * (a2 - 1) + 1;
  return a2 / (std::numbers::pi * d * d);
}

inline double GgxReflection::smith_lambda(const Eigen::Vector3d& w) const {
  const double c2 = w.z() * w.z();
  if (c2 <= 0) return 1e30;
  const double t2 = std::max(0.0, 1 - c2) / c2;
  return 0.5 * (-1 + std::sqrt(1 + m_alpha * m_alpha * t2));
}

inline double GgxReflection::eval_pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double& pdf) const {
  pdf = 0;
  if (wo.z() <= 0 || wi.z() <= 0) return 0;
  const Eigen::Vector3d h = (wo + wi).normalized();
  const double D = distribution(h), lambda_o = smith_lambda(wo);
  pdf = 1 / (1 + lambda_o) * D / (4 * wo.z());
  const double F = fresnel_dielectric(wo.dot(h), m_eta);
  const double G2 = 1 / (1 + lambda_o + smith_lambda(wi));
  return F * D * G2 / (4 * wo.z() * wi.z());
}

/// Directional albedo ∫ f cos θi dωi of GgxReflection(alpha, eta) at cos θo = mu
/// by a midpoint rule over the visible-normal square (n × n points; the error
/// falls like 1/n near grazing, where reflected directions start to leave the
/// hemisphere).
double ggx_reflection_albedo_quadrature(double mu, double alpha, double eta, int n);

}  // namespace cf::render

#pragma once
// The material interface of the path tracer: a BSDF evaluated in a local
// shading frame where z is the geometric front normal of the sheet. Both
// hemispheres are valid: wo and wi on opposite sides is transmission.
// Directions point away from the surface; eval() excludes the cosine.

#include <Eigen/Core>
#include <optional>

namespace cf::render {

using Color = Eigen::Array3d;  ///< linear RGB

struct BsdfSample {
  Eigen::Vector3d wi;  ///< sampled incident direction (unit, local frame)
  Color weight;        ///< f(wo, wi) |cos θi| / pdf
  double pdf = 0;      ///< solid-angle density of wi under sample()
};

class Bsdf {
 public:
  virtual ~Bsdf() = default;
  /// f(wo, wi), per steradian, no cosine factor. Reciprocal: f(wo, wi) = f(wi, wo).
  virtual Color eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const = 0;
  /// Solid-angle density with which sample(wo, ·) picks wi.
  virtual double pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const = 0;
  /// eval() and pdf() at once (next-event estimation needs both); a BSDF
  /// that shares work between them overrides it.
  virtual Color eval_pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double& pdf) const {
    pdf = this->pdf(wo, wi);
    return eval(wo, wi);
  }
  /// Samples wi from uniform numbers u (lobe choice and direction: u_lobe in [0,1),
  /// u in [0,1)²). Empty when the sample is absorbed or invalid.
  virtual std::optional<BsdfSample> sample(const Eigen::Vector3d& wo, double u_lobe,
                                           const Eigen::Vector2d& u) const = 0;
  /// Directional-hemispherical reflectance + transmittance estimate for AOVs
  /// (the "albedo" layer denoisers expect); need not be exact.
  virtual Color albedo(const Eigen::Vector3d& wo) const = 0;
};

}  // namespace cf::render

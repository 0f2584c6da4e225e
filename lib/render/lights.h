#pragma once
// The emitters of a scene and their sampling for next-event estimation:
// quad area lights (uniform in area), sun discs (uniform in the cone; a delta
// direction when the angle is 0) and the environment (uniform sphere when
// constant, the luminance·sinθ distribution of a lat-long map otherwise).
// One light is chosen per estimate, with probability proportional to its
// power (the flux it sends into the scene's bounding sphere) or uniformly;
// every pdf here includes that choice, so the integrator's MIS weights compare
// like with like.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "render/sampling.h"
#include "render/scene.h"

namespace cf::render {

struct LightSample {
  Eigen::Vector3d wi;   ///< unit, from the shaded point towards the light
  double distance = 0;  ///< to the light point; infinity for distant lights
  Color radiance;       ///< emitted radiance (irradiance for a delta sun)
  double pdf = 0;       ///< solid-angle density incl. the light choice (choice probability when delta)
  bool delta = false;   ///< no BSDF sample can find it (no MIS)
  int quad = -1;        ///< the quad light sampled; -1 for a distant light
};

/// How next-event estimation picks one light.
enum class LightChoice {
  kPower,    ///< proportional to emitted power (luminance · area · π, ...)
  kUniform,  ///< every light equally likely (for comparison)
};

class Lights {
 public:
  explicit Lights(const Scene& scene, LightChoice choice = LightChoice::kPower);
  ~Lights();
  Lights(Lights&&) noexcept;

  /// Number of lights next-event estimation chooses from.
  int count() const { return static_cast<int>(m_entries.size()); }
  /// Probability that sample() picks light entry i (in [0, count())).
  double choice_probability(int i) const { return m_entries[static_cast<size_t>(i)].probability; }
  /// A light sample for shading point p; empty when nothing can be sampled.
  std::optional<LightSample> sample(const Eigen::Vector3d& p, double u_choice, const Eigen::Vector2d& u) const;

  /// Radiance of the environment alone along a direction that escaped the scene.
  Color environment(const Eigen::Vector3d& dir) const {
    return m_env.map ? environment_map(dir) : m_env_constant;  // inline: most camera rays of a framed sheet escape
  }
  /// Radiance of sun i along dir (0 outside its disc).
  Color sun(int i, const Eigen::Vector3d& dir) const {  // inline: asked for every escaped ray
    const Sun& s = m_suns[static_cast<size_t>(i)];
    if (s.cos_max >= 1 || dir.dot(s.dir) < s.cos_max) return Color::Zero();
    return s.radiance;
  }
  int sun_count() const { return static_cast<int>(m_suns.size()); }
  /// Densities with which sample() would pick dir (incl. the light choice).
  double environment_pdf(const Eigen::Vector3d& dir) const {  // inline when constant
    if (!m_env_on) return 0;
    if (!m_env_dist) return uniform_sphere_pdf() * m_env_choice;
    return environment_map_pdf(dir);
  }
  double sun_pdf(int i, const Eigen::Vector3d& dir) const;

  /// Quad i: emitted radiance towards -dir at a point hit by a ray with
  /// direction dir, and the density sample() gives that point from a shading
  /// point at `distance` (incl. the light choice).
  Color quad_radiance(int i, const Eigen::Vector3d& dir) const;
  double quad_pdf(int i, const Eigen::Vector3d& dir, double distance) const;

 private:
  // quad_radiance() and quad_pdf() from cos_n, dir · the quad's normal
  // (sample() takes it once for both). Inline: sample() is on the hot path.
  Color quad_radiance_at(int i, double cos_n) const {
    const auto& q = m_quads[static_cast<size_t>(i)];
    if (!q.two_sided && cos_n >= 0) return Color::Zero();
    return q.radiance;
  }
  double quad_pdf_at(int i, double cos_n, double distance) const {
    // A quad is chosen (choice > 0) exactly when some channel of its radiance is positive.
    const double choice = m_quad_choice[static_cast<size_t>(i)];
    if (!(choice > 0)) return 0;
    const double cos_l = std::abs(cos_n);
    if (cos_l <= 0) return 0;
    return distance * distance / (cos_l * m_quad_area[static_cast<size_t>(i)]) * choice;
  }
  struct Distribution2D;
  enum class Kind { kQuad, kSun, kEnvironment };
  struct Entry {
    Kind kind;
    int index;
    double probability = 0;  // of being chosen
  };
  // sample() for a sun or the environment (quads are sampled inline).
  std::optional<LightSample> sample_distant(const Entry& e, const Eigen::Vector2d& u) const;
  struct Sun {
    Eigen::Vector3d dir, s, t;
    Color radiance, irradiance;
    double cos_max;
  };
  std::vector<Entry> m_entries;
  std::vector<double> m_choice_cdf;  // count() + 1, ends at 1
  // Choice probability per quad, per sun and of the environment (0: not a light).
  std::vector<double> m_quad_choice, m_sun_choice;
  double m_env_choice = 0;
  Color m_env_constant = Color::Zero();  // constant · intensity
  Color environment_map(const Eigen::Vector3d& dir) const;
  double environment_map_pdf(const Eigen::Vector3d& dir) const;  // environment_pdf() of a map
  std::vector<QuadLightDesc> m_quads;
  std::vector<Eigen::Vector3d> m_quad_normal;
  std::vector<double> m_quad_area;
  std::vector<Sun> m_suns;
  EnvironmentDesc m_env;
  bool m_env_on = false;
  double m_cos_rot = 1, m_sin_rot = 0;
  std::unique_ptr<Distribution2D> m_env_dist;
  double environment_mean_luminance() const;
  Eigen::Vector2d env_uv(const Eigen::Vector3d& dir) const;
  Eigen::Vector3d env_dir(const Eigen::Vector2d& uv) const;
};

// Inline: one call per path vertex, and the quad's case is short.
inline std::optional<LightSample> Lights::sample(const Eigen::Vector3d& p, double u_choice,
                                                 const Eigen::Vector2d& u) const {
  if (m_entries.empty()) return std::nullopt;
  // The entry whose cdf interval holds u_choice (in [0, 1)): how many of the
  // inner bounds it has passed, counted without branches (the same entry
  // as a bisection; a handful of lights).
  const size_t n = m_entries.size();
  const double* cdf = m_choice_cdf.data();
  size_t k = 0;
  for (size_t i = 1; i < n; ++i) k += cdf[i] <= u_choice;
  const Entry& e = m_entries[k];
  if (e.kind != Kind::kQuad) return sample_distant(e, u);
  const auto& q = m_quads[static_cast<size_t>(e.index)];
  const Eigen::Vector3d x = q.corner + u.x() * q.u + u.y() * q.v;
  const Eigen::Vector3d d = x - p;
  const double dist = d.norm();
  if (!(dist > 0)) return std::nullopt;
  LightSample ls;
  ls.wi = d / dist;
  ls.distance = dist;
  ls.quad = e.index;
  // One cosine for both (e.probability is m_quad_choice[e.index]).
  const double cos_n = ls.wi.dot(m_quad_normal[static_cast<size_t>(e.index)]);
  ls.radiance = quad_radiance_at(e.index, cos_n);
  if (!(ls.radiance > 0).any()) return std::nullopt;
  ls.pdf = quad_pdf_at(e.index, cos_n, dist);
  if (!(ls.pdf > 0)) return std::nullopt;
  return ls;
}

}  // namespace cf::render

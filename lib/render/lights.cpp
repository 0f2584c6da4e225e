#include "render/lights.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/sampling.h"

namespace cf::render {
namespace {
double luminance(const Color& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }
}  // namespace

// Piecewise-constant density over a w by h grid: a marginal over rows and a
// conditional over the columns of each row, sampled by inverting their CDFs.
struct Lights::Distribution2D {
  int w = 0, h = 0;
  std::vector<double> row_cdf;  // h + 1
  std::vector<double> col_cdf;  // h * (w + 1)
  std::vector<double> density;  // w * h, normalised so that the mean over cells is 1

  Distribution2D(const std::vector<double>& weight, int w_, int h_) : w(w_), h(h_) {
    col_cdf.assign(static_cast<size_t>(h) * (w + 1), 0);
    row_cdf.assign(static_cast<size_t>(h) + 1, 0);
    double total = 0;
    for (int y = 0; y < h; ++y) {
      double* c = &col_cdf[static_cast<size_t>(y) * (w + 1)];
      for (int x = 0; x < w; ++x) c[x + 1] = c[x] + weight[static_cast<size_t>(y) * w + x];
      row_cdf[static_cast<size_t>(y) + 1] = row_cdf[static_cast<size_t>(y)] + c[w];
      total += c[w];
    }
    density.resize(weight.size());
    for (size_t i = 0; i < weight.size(); ++i) density[i] = weight[i] / total * static_cast<double>(w) * h;
  }

  // Index i with cdf[i] <= x < cdf[i+1] among n cells, and the position in it.
  static int invert(const double* cdf, int n, double x, double& frac) {
    const double target = x * cdf[n];
    int i = static_cast<int>(std::upper_bound(cdf, cdf + n + 1, target) - cdf) - 1;
    i = std::clamp(i, 0, n - 1);
    while (i < n - 1 && cdf[i + 1] - cdf[i] <= 0) ++i;  // never a zero-weight cell
    const double width = cdf[i + 1] - cdf[i];
    frac = width > 0 ? std::clamp((target - cdf[i]) / width, 0.0, std::nextafter(1.0, 0.0)) : 0.5;
    return i;
  }

  // uv in [0,1)² and the density per unit uv area.
  Eigen::Vector2d sample(const Eigen::Vector2d& u, double& pdf) const {
    double fy, fx;
    const int y = invert(row_cdf.data(), h, u.y(), fy);
    const int x = invert(&col_cdf[static_cast<size_t>(y) * (w + 1)], w, u.x(), fx);
    pdf = density[static_cast<size_t>(y) * w + x];
    return {(x + fx) / w, (y + fy) / h};
  }
  double pdf(const Eigen::Vector2d& uv) const {
    const int x = std::clamp(static_cast<int>(uv.x() * w), 0, w - 1);
    const int y = std::clamp(static_cast<int>(uv.y() * h), 0, h - 1);
    return density[static_cast<size_t>(y) * w + x];
  }
};

Lights::~Lights() = default;
Lights::Lights(Lights&&) noexcept = default;

Lights::Lights(const Scene& scene, LightChoice choice) : m_quads(scene.quads), m_env(scene.environment) {
  for (size_t i = 0; i < m_quads.size(); ++i) {
    const Eigen::Vector3d n = m_quads[i].u.cross(m_quads[i].v);
    m_quad_area.push_back(n.norm());
    m_quad_normal.push_back(n.normalized());
    if ((m_quads[i].radiance > 0).any()) m_entries.push_back({Kind::kQuad, static_cast<int>(i)});
  }
  for (const auto& s : scene.suns) {
    Sun sun;
    sun.dir = s.direction;
    orthonormal_basis(sun.dir, sun.s, sun.t);
    sun.radiance = s.radiance;
    sun.irradiance = s.irradiance;
    sun.cos_max = std::cos(s.angle_deg * std::numbers::pi / 360);
    m_suns.push_back(sun);
    if ((s.irradiance > 0).any()) m_entries.push_back({Kind::kSun, static_cast<int>(m_suns.size() - 1)});
  }
  m_env_constant = m_env.constant * m_env.intensity;
  const double rot = m_env.rotation_deg * std::numbers::pi / 180;
  m_cos_rot = std::cos(rot);
  m_sin_rot = std::sin(rot);
  if (m_env.map) {
    const Image& img = *m_env.map;
    std::vector<double> weight(static_cast<size_t>(img.width) * img.height);
    double total = 0;
    for (int y = 0; y < img.height; ++y) {
      const double sin_theta = std::sin(std::numbers::pi * (y + 0.5) / img.height);
      for (int x = 0; x < img.width; ++x) {
        const double wgt = luminance(img.at(x, y)) * sin_theta;
        weight[static_cast<size_t>(y) * img.width + x] = wgt;
        total += wgt;
      }
    }
    if (total > 0 && m_env.intensity > 0) {
      // A floor keeps every direction reachable, so a pixel the map calls
      // black can never carry an unsampled colour channel.
      const double floor = total / static_cast<double>(weight.size()) * 1e-3;
      for (auto& wgt : weight) wgt = std::max(wgt, floor);
      m_env_dist = std::make_unique<Distribution2D>(weight, img.width, img.height);
      m_env_on = true;
    }
  } else {
    m_env_on = (m_env.constant * m_env.intensity > 0).any();
  }
  if (m_env_on) m_entries.push_back({Kind::kEnvironment, 0});

  // Power of each light into the bounding sphere of radius r (pbrt's
  // heuristic): a quad sends π·L·A (twice when two-sided), a sun E·πr², an
  // environment of mean radiance L̄ sends 4π²r²·L̄ through the sphere.
  const double r = scene.bounds_radius;
  std::vector<double> power;
  for (const Entry& e : m_entries) {
    switch (e.kind) {
      case Kind::kQuad: {
        const auto& q = m_quads[static_cast<size_t>(e.index)];
        power.push_back(std::numbers::pi * luminance(q.radiance) * m_quad_area[static_cast<size_t>(e.index)] *
                        (q.two_sided ? 2 : 1));
        break;
      }
      case Kind::kSun:
        power.push_back(luminance(m_suns[static_cast<size_t>(e.index)].irradiance) * std::numbers::pi * r * r);
        break;
      case Kind::kEnvironment:
        power.push_back(4 * std::numbers::pi * std::numbers::pi * r * r * environment_mean_luminance());
        break;
    }
  }
  double total = 0;
  for (double& w : power) {
    // Every light keeps a share (a colour luminance calls dark is still a light).
    w = std::max(w, 1e-300);
    total += w;
  }
  m_quad_choice.assign(m_quads.size(), 0);
  m_sun_choice.assign(m_suns.size(), 0);
  m_choice_cdf.assign(1, 0);
  for (size_t i = 0; i < m_entries.size(); ++i) {
    Entry& e = m_entries[i];
    e.probability = choice == LightChoice::kPower ? power[i] / total : 1.0 / static_cast<double>(m_entries.size());
    m_choice_cdf.push_back(m_choice_cdf.back() + e.probability);
    switch (e.kind) {
      case Kind::kQuad:
        m_quad_choice[static_cast<size_t>(e.index)] = e.probability;
        break;
      case Kind::kSun:
        m_sun_choice[static_cast<size_t>(e.index)] = e.probability;
        break;
      case Kind::kEnvironment:
        m_env_choice = e.probability;
        break;
    }
  }
  if (!m_entries.empty()) m_choice_cdf.back() = 1;
}

double Lights::environment_mean_luminance() const {
  if (!m_env.map) return luminance(m_env.constant * m_env.intensity);
  // Mean over the sphere: rows weighted by sinθ (the area of their band).
  const Image& img = *m_env.map;
  double sum = 0, weight = 0;
  for (int y = 0; y < img.height; ++y) {
    const double sin_theta = std::sin(std::numbers::pi * (y + 0.5) / img.height);
    for (int x = 0; x < img.width; ++x) sum += luminance(img.at(x, y)) * sin_theta;
    weight += sin_theta * img.width;
  }
  return weight > 0 ? sum / weight * m_env.intensity : 0;
}

Eigen::Vector2d Lights::env_uv(const Eigen::Vector3d& d) const {
  // Undo the rotation about z, then lat-long with +z at the top row.
  const double x = m_cos_rot * d.x() + m_sin_rot * d.y();
  const double y = -m_sin_rot * d.x() + m_cos_rot * d.y();
  double u = std::atan2(y, x) / (2 * std::numbers::pi);
  if (u < 0) u += 1;
  // θ by atan2, not acos(z): acos loses digits near the poles (θ ~ 3e-4 was
  // 1e-9 off in relative sin θ, and with it in the density there).
  const double v = std::atan2(std::hypot(d.x(), d.y()), d.z()) / std::numbers::pi;
  return {std::min(u, std::nextafter(1.0, 0.0)), std::min(v, std::nextafter(1.0, 0.0))};
}

Eigen::Vector3d Lights::env_dir(const Eigen::Vector2d& uv) const {
  const double phi = 2 * std::numbers::pi * uv.x(), theta = std::numbers::pi * uv.y();
  const double x = std::sin(theta) * std::cos(phi), y = std::sin(theta) * std::sin(phi);
  return {m_cos_rot * x - m_sin_rot * y, m_sin_rot * x + m_cos_rot * y, std::cos(theta)};
}

Color Lights::environment_map(const Eigen::Vector3d& dir) const {
  const Eigen::Vector2d uv = env_uv(dir);
  const Image& img = *m_env.map;
  const int x = std::clamp(static_cast<int>(uv.x() * img.width), 0, img.width - 1);
  const int y = std::clamp(static_cast<int>(uv.y() * img.height), 0, img.height - 1);
  return img.at(x, y) * m_env.intensity;
}

double Lights::environment_map_pdf(const Eigen::Vector3d& dir) const {
  const Eigen::Vector2d uv = env_uv(dir);
  const double sin_theta = std::sin(std::numbers::pi * uv.y());
  if (sin_theta <= 0) return 0;
  return m_env_dist->pdf(uv) / (2 * std::numbers::pi * std::numbers::pi * sin_theta) * m_env_choice;
}

double Lights::sun_pdf(int i, const Eigen::Vector3d& dir) const {
  const Sun& s = m_suns[static_cast<size_t>(i)];
  if (s.cos_max >= 1 || dir.dot(s.dir) < s.cos_max || !(s.irradiance > 0).any()) return 0;
  return 1 / (2 * std::numbers::pi * (1 - s.cos_max)) * m_sun_choice[static_cast<size_t>(i)];
}

Color Lights::quad_radiance(int i, const Eigen::Vector3d& dir) const {
  return quad_radiance_at(i, dir.dot(m_quad_normal[static_cast<size_t>(i)]));
}

double Lights::quad_pdf(int i, const Eigen::Vector3d& dir, double distance) const {
  return quad_pdf_at(i, dir.dot(m_quad_normal[static_cast<size_t>(i)]), distance);
}

std::optional<LightSample> Lights::sample_distant(const Entry& e, const Eigen::Vector2d& u) const {
  LightSample ls;
  switch (e.kind) {
    case Kind::kQuad:
      break;  // sample() takes quads inline
    case Kind::kSun: {
      const Sun& s = m_suns[static_cast<size_t>(e.index)];
      ls.distance = INFINITY;
      if (s.cos_max >= 1) {
        ls.wi = s.dir;
        ls.radiance = s.irradiance;
        ls.pdf = e.probability;
        ls.delta = true;
        return ls;
      }
      const double cos_t = 1 - u.x() * (1 - s.cos_max);
      const double sin_t = std::sqrt(std::max(0.0, 1 - cos_t * cos_t));
      double sin_phi, cos_phi;
      sincos_2pi(u.y(), sin_phi, cos_phi);
      ls.wi = (s.dir * cos_t + s.s * (sin_t * cos_phi) + s.t * (sin_t * sin_phi)).normalized();
      ls.radiance = s.radiance;
      ls.pdf = 1 / (2 * std::numbers::pi * (1 - s.cos_max)) * e.probability;
      return ls;
    }
    case Kind::kEnvironment: {
      ls.distance = INFINITY;
      if (!m_env_dist) {
        ls.wi = square_to_uniform_sphere(u);
        ls.pdf = uniform_sphere_pdf() * e.probability;
      } else {
        double pdf_uv = 0;
        const Eigen::Vector2d uv = m_env_dist->sample(u, pdf_uv);
        const double sin_theta = std::sin(std::numbers::pi * uv.y());
        if (!(sin_theta > 0)) return std::nullopt;
        ls.wi = env_dir(uv);
        ls.pdf = pdf_uv / (2 * std::numbers::pi * std::numbers::pi * sin_theta) * e.probability;
      }
      ls.radiance = environment(ls.wi);
      if (!(ls.pdf > 0)) return std::nullopt;
      return ls;
    }
  }
  return std::nullopt;
}

}  // namespace cf::render

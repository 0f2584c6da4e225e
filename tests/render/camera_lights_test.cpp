// Camera rays (pinhole through pixel centres, thin lens focused on its
// plane), the samplers' sine and cosine, and light sampling: every pdf a sample reports is the pdf the
// integrator later asks for, and each density integrates to one.

#include "render/camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/exr_output.h"
#include "render/lights.h"
#include "render/rng.h"
#include "render/sampling.h"
#include "test_meshes.h"

namespace cf::render {
namespace {

TEST(Sampling, SinCosOfTurnsMatchesLibmToTheLastBits) {
  // Every quarter turn, both ends of each, and a dense sweep of [-1, 1].
  double worst = 0;
  auto check = [&](double u) {
    double s, c;
    sincos_2pi(u, s, c);
    const double phi = 2 * std::numbers::pi * u;
    worst = std::max({worst, std::abs(s - std::sin(phi)), std::abs(c - std::cos(phi))});
  };
  for (int k = -4; k <= 4; ++k) {
    check(k / 4.0);
    check(std::nextafter(k / 4.0, -2.0));
    check(std::nextafter(k / 4.0, 2.0));
    check(k / 4.0 + 0.125);
  }
  for (int i = 0; i <= 200000; ++i) check(-1 + 2.0 * i / 200000);
  PixelSampler rng(9, 0, 0, 0);
  for (int i = 0; i < 100000; ++i) check(rng.next());
  // libm is correctly rounded to about 1 ulp; φ = 2πu itself rounds by up to 2^-50 at |φ| near 2π.
  EXPECT_LT(worst, 2e-15);
}

TEST(Sampling, PremixedSeedKeyGivesTheSameNumbers) {
  const auto key = PixelSampler::seed_key(42);
  PixelSampler a(42, 3, -7, 11), b(key, 3, -7, 11), c(PixelSampler::pixel_key(key, 3, -7), 11);
  for (int i = 0; i < 8; ++i) {
    const double x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_EQ(x, c.next());
  }
}

TEST(Camera, PinholeCentreRayIsTheViewAxisAndCornersSpanTheFov) {
  CameraDesc d;
  d.eye = {1, -5, 2};
  d.target = {1, 0, 2};
  d.fov_deg = 60;
  const Camera cam(d, 200, 100);
  Eigen::Vector3d o, dir;
  cam.ray(100, 50, {0.5, 0.5}, o, dir);
  EXPECT_NEAR((dir - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-12);
  EXPECT_EQ(o, d.eye);
  cam.ray(100, 0, {0.5, 0.5}, o, dir);  // top edge: half the vertical fov, upwards
  EXPECT_NEAR(std::atan2(dir.z(), dir.y()), 30 * std::numbers::pi / 180, 1e-12);
  cam.ray(200, 50, {0.5, 0.5}, o, dir);  // right edge: x grows to the right
  EXPECT_GT(dir.x(), 0);
}

TEST(Camera, ThinLensRaysOfOneFilmPointMeetOnTheFocusPlane) {
  CameraDesc d;
  d.eye = {0, 0, 0};
  d.target = {0, 10, 0};
  d.aperture = 2;
  d.focus_distance = 7;
  const Camera cam(d, 64, 48);
  Eigen::Vector3d first;
  for (int i = 0; i < 50; ++i) {
    PixelSampler rng(1, 3, 4, i);
    Eigen::Vector3d o, dir;
    cam.ray(13.3, 40.1, rng.next2(), o, dir);
    EXPECT_LE(o.norm(), 1 + 1e-12);  // on the lens
    const Eigen::Vector3d at_focus = o + dir * ((7 - o.y()) / dir.y());
    if (i == 0) first = at_focus;
    EXPECT_NEAR((at_focus - first).norm(), 0, 1e-9);
  }
}

Scene lights_scene() {
  Scene s;
  s.quads.push_back({{-1, -1, 4}, {0, 3, 0}, {2, 0, 0}, Color(1, 2, 3), false});  // faces -z
  s.suns.push_back({Eigen::Vector3d(1, 1, 2).normalized(), Color::Constant(50), Color::Constant(2), 8});
  Image map;
  map.width = 16;
  map.height = 8;
  map.rgb.resize(16 * 8 * 3);
  for (size_t i = 0; i < map.rgb.size(); ++i) map.rgb[i] = static_cast<float>((i * 7919) % 13) * 0.1f;
  s.environment.map = std::make_shared<Image>(map);
  s.environment.rotation_deg = 40;
  return s;
}

// Under both choices (the entries are the quad, the sun, the environment).
class LightsTest : public ::testing::TestWithParam<LightChoice> {};

TEST_P(LightsTest, SampledPdfsAreTheEvaluatedPdfs) {
  const Scene s = lights_scene();
  const Lights lights(s, GetParam());
  ASSERT_EQ(lights.count(), 3);
  const double p_quad = lights.choice_probability(0), p_sun = lights.choice_probability(1);
  const Eigen::Vector3d p(0.2, 0.1, 0);
  int kinds[3] = {0, 0, 0};
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    PixelSampler rng(3, i, 0, 0);
    const double uc = rng.next();
    const auto ls = lights.sample(p, uc, rng.next2());
    if (!ls) continue;
    ASSERT_GT(ls->pdf, 0);
    if (std::isinf(ls->distance)) {
      // A distant sample: sun or environment, whichever densities apply.
      const double sum = lights.environment_pdf(ls->wi) + lights.sun_pdf(0, ls->wi);
      const bool sun = lights.sun(0, ls->wi)[0] > 0 && uc >= p_quad && uc < p_quad + p_sun;
      ++kinds[sun ? 1 : 2];
      EXPECT_NEAR(sun ? lights.sun_pdf(0, ls->wi) : lights.environment_pdf(ls->wi), ls->pdf, 1e-9 * ls->pdf);
      EXPECT_GE(sum, ls->pdf * (1 - 1e-12));
      if (!sun) {
        EXPECT_NEAR(lights.environment(ls->wi)[0], ls->radiance[0], 1e-12);
      }
    } else {
      ++kinds[0];
      EXPECT_NEAR(lights.quad_pdf(0, ls->wi, ls->distance), ls->pdf, 1e-9 * ls->pdf);
      EXPECT_EQ(lights.quad_radiance(0, ls->wi)[2], 3);
    }
  }
  // Each light is picked about as often as its probability says.
  for (int k = 0; k < 3; ++k) EXPECT_GT(kinds[k], 0.8 * n * lights.choice_probability(k)) << "light " << k;
  // Above the one-sided quad, only its unlit back is seen: no quad samples.
  for (int i = 0; i < 300; ++i) {
    PixelSampler rng(4, i, 0, 0);
    const auto ls = lights.sample({0, 0, 8}, rng.next() * p_quad * (1 - 1e-9), rng.next2());
    EXPECT_FALSE(ls.has_value());
  }
}

TEST_P(LightsTest, EnvironmentAndSunDensitiesIntegrateToTheirChoiceProbability) {
  const Scene s = lights_scene();
  const Lights lights(s, GetParam());
  // Stratified uniform directions: ∫ pdf dω = each distant light's choice probability.
  const int n = 400;
  double env = 0, sun = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double z = 1 - 2 * (i + 0.5) / n, phi = 2 * std::numbers::pi * (j + 0.5) / n;
      const double r = std::sqrt(1 - z * z);
      const Eigen::Vector3d w(r * std::cos(phi), r * std::sin(phi), z);
      env += lights.environment_pdf(w);
      sun += lights.sun_pdf(0, w);
    }
  const double dw = 4 * std::numbers::pi / (n * n);
  const double p_sun = lights.choice_probability(1), p_env = lights.choice_probability(2);
  EXPECT_NEAR(env * dw, p_env, 6e-3 * p_env);
  EXPECT_NEAR(sun * dw, p_sun, 4.5e-2 * p_sun);  // an 8° disc on a 400² grid
}

INSTANTIATE_TEST_SUITE_P(Choice, LightsTest, ::testing::Values(LightChoice::kPower, LightChoice::kUniform),
                         [](const auto& info) { return info.param == LightChoice::kPower ? "Power" : "Uniform"; });

TEST(Lights, PowerChoiceFollowsEmittedPower) {
  Scene s;
  s.bounds_radius = 2;
  // Same size, ten times the radiance; a two-sided one of the dim radiance; a sun.
  s.quads.push_back({{0, 0, 4}, {1, 0, 0}, {0, 1, 0}, Color::Constant(10), false});
  s.quads.push_back({{0, 0, 5}, {1, 0, 0}, {0, 1, 0}, Color::Constant(1), false});
  s.quads.push_back({{0, 0, 6}, {1, 0, 0}, {0, 1, 0}, Color::Constant(1), true});
  s.suns.push_back({Eigen::Vector3d(0, 0, 1), Color::Zero(), Color::Constant(1 / std::numbers::pi), 0});
  const Lights lights(s);
  ASSERT_EQ(lights.count(), 4);
  // Powers π·10, π, 2π and E·π r² = 4: shares of 10π + 3π + 4.
  const double total = 13 * std::numbers::pi + 4;
  EXPECT_NEAR(lights.choice_probability(0), 10 * std::numbers::pi / total, 1e-12);
  EXPECT_NEAR(lights.choice_probability(1), std::numbers::pi / total, 1e-12);
  EXPECT_NEAR(lights.choice_probability(2), 2 * std::numbers::pi / total, 1e-12);
  EXPECT_NEAR(lights.choice_probability(3), 4 / total, 1e-12);
  const Lights uniform(s, LightChoice::kUniform);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(uniform.choice_probability(i), 0.25);
}

}  // namespace
}  // namespace cf::render

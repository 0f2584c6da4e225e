// The path tracer against answers known in closed form (a convex Lambertian
// object under a uniform environment shows its albedo; a plane under a sun
// shows albedo·E/π), strategies against each other (light sampling + MIS vs
// BSDF sampling alone must agree in expectation), and determinism (threads,
// tiles and crops never change a pixel).

#include "render/integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "render/camera.h"
#include "render/exr_output.h"
#include "render/rng.h"
#include "render/scene.h"
#include "test_dir.h"
#include "test_meshes.h"

namespace cf::render {
namespace {

using testing::folded_sheet_mesh;
using testing::sphere_mesh;

// Mean of the beauty's channel c over pixels the object covers completely.
double covered_mean(const Film& film, int c, int* count = nullptr) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < film.pixel_count(); ++i)
    if (film.alpha[i] == 1.0f) {
      sum += film.rgb[3 * i + c];
      ++n;
    }
  if (count) *count = n;
  return n > 0 ? sum / n : NAN;
}

double image_mean(const Film& film) {
  double sum = 0;
  for (float v : film.rgb) sum += v;
  return sum / static_cast<double>(film.rgb.size());
}

RenderOptions quiet(int threads = 2) {
  RenderOptions o;
  o.threads = threads;
  o.progress = false;
  return o;
}

class IntegratorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = cf::test::test_subdir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    io::write_obj(dir / "sphere.obj", sphere_mesh(1, 48, 96));
    io::write_obj(dir / "sheet.obj", folded_sheet_mesh(40, 20, 4, 40));
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  Scene scene(const std::string& json) { return parse_scene(json, dir / "scene.json"); }
  std::filesystem::path dir;
};

const char* kFurnace = R"({
  "camera": {"eye": [0, -3.2, 0.4], "target": [0, 0, 0], "up": [0, 0, 1], "fov_deg": 40},
  "film": {"width": 40, "height": 40, "spp": 32, "seed": 7, "max_depth": 8},
  "environment": {"constant": [1, 1, 1]},
  "materials": {"grey": {"type": "diffuse", "albedo": [0.6, 0.6, 0.6]}},
  "objects": [{"mesh": "sphere.obj", "material": "grey"}]})";

TEST_F(IntegratorTest, ConvexDiffuseObjectUnderUniformEnvironmentShowsItsAlbedo) {
  const Scene s = scene(kFurnace);
  const Renderer r(s);
  for (const bool nee : {true, false}) {
    RenderOptions o = quiet();
    o.next_event = nee;
    const Film film = r.render(o);
    int n = 0;
    for (int c = 0; c < 3; ++c) {
      const double mean = covered_mean(film, c, &n);
      EXPECT_NEAR(mean, 0.6, 0.006) << "channel " << c << (nee ? " with" : " without") << " light sampling";
    }
    EXPECT_GT(n, 600);  // the sphere fills a good part of the frame
    // The background is the environment itself, seen directly.
    EXPECT_EQ(film.rgb[0], 1.0f);
    EXPECT_EQ(film.alpha[0], 0.0f);
  }
}

TEST_F(IntegratorTest, FurnaceHoldsForEveryAlbedo) {
  for (const double a : {0.1, 0.35, 0.9}) {
    std::string json = kFurnace;
    json.replace(json.find("[0.6, 0.6, 0.6]"), 15, "[" + std::to_string(a) + ", 0.5, 0.2]");
    const Scene s = scene(json);
    const Film film = Renderer(s).render(quiet());
    EXPECT_NEAR(covered_mean(film, 0), a, 0.01 * a);
    EXPECT_NEAR(covered_mean(film, 1), 0.5, 0.005);
    EXPECT_NEAR(covered_mean(film, 2), 0.2, 0.002);
  }
}

TEST_F(IntegratorTest, PlaneUnderSunShowsAlbedoTimesIrradianceOverPi) {
  // Delta sun (angle 0) and a disc sun of 12°: same irradiance, same answer.
  for (const char* sun : {R"("angle_deg": 0)", R"("angle_deg": 12)"}) {
    const Scene s = scene(std::string(R"({
      "camera": {"eye": [0, 0, 10], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 20},
      "film": {"width": 24, "height": 24, "spp": 16, "max_depth": 4},
      "lights": [{"type": "sun", "direction": [0, 0, 1], "irradiance": [3.14159265358979, 1, 2], )") +
                          sun + R"(}],
      "materials": {"g": {"type": "diffuse", "albedo": 0.5}},
      "objects": [{"mesh": "sphere.obj", "material": "g"}],
      "ground": {"height": -50, "material": "g"}})");
    const Film film = Renderer(s).render(quiet());
    // Corner pixels see the ground, unshadowed: the sphere hides the centre
    // and its shadow falls straight below it.
    for (const int i : {0, 23, 24 * 23, 24 * 24 - 1}) {
      EXPECT_NEAR(film.rgb[3 * i + 0], 0.5, 0.5 * 0.02) << sun;
      EXPECT_NEAR(film.rgb[3 * i + 1], 0.5 / std::numbers::pi, 0.02 * 0.5 / std::numbers::pi) << sun;
    }
  }
}

TEST_F(IntegratorTest, LightSamplingAgreesWithBsdfSamplingForQuadLights) {
  const Scene s = scene(R"({
    "camera": {"eye": [0, -6, 3], "target": [0, 0, 0], "up": [0, 0, 1], "fov_deg": 40},
    "film": {"width": 24, "height": 18, "spp": 256, "max_depth": 3},
    "lights": [{"type": "quad", "corner": [-2, -2, 3], "u": [0, 4, 0], "v": [4, 0, 0], "radiance": [2, 2, 2]}],
    "materials": {"g": {"type": "diffuse", "albedo": 0.7}},
    "objects": [{"mesh": "sphere.obj", "material": "g"}],
    "ground": {"material": "g"}})");
  const Renderer r(s);
  RenderOptions with = quiet(), without = quiet();
  without.next_event = false;
  const double a = image_mean(r.render(with)), b = image_mean(r.render(without));
  EXPECT_GT(a, 0.05);
  EXPECT_NEAR(a, b, 0.03 * a);
}

TEST_F(IntegratorTest, AQuadLightShadowsTheOtherQuadsShadowRays) {
  // Shadow rays aimed at a quad end at the box of every other triangle
  // (nothing beyond can block them): that box must hold the other quads too.
  // A dim quad between the ground and a bright one shadows the ground.
  const std::string common = R"(
    "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 10},
    "film": {"width": 8, "height": 8, "spp": 64, "max_depth": 1},
    "materials": {"g": {"type": "diffuse", "albedo": 0.5}},
    "objects": [{"mesh": "sphere.obj", "material": "g"}],
    "ground": {"material": "g"},)";
  const std::string bright =
      R"({"type": "quad", "corner": [-10, -10, 10], "u": [0, 20, 0], "v": [20, 0, 0], "radiance": [1, 1, 1]})";
  const std::string dim =
      R"({"type": "quad", "corner": [-4, -4, 5], "u": [0, 8, 0], "v": [8, 0, 0], "radiance": [0.001, 0.001, 0.001]})";
  const double open = image_mean(Renderer(scene("{" + common + R"("lights": [)" + bright + "]}")).render(quiet()));
  const double shadowed =
      image_mean(Renderer(scene("{" + common + R"("lights": [)" + bright + ", " + dim + "]}")).render(quiet()));
  EXPECT_GT(open, 0.05);
  EXPECT_LT(shadowed, 0.5 * open);
}

TEST_F(IntegratorTest, LightSamplingAgreesWithBsdfSamplingForEnvironmentMaps) {
  // A lat-long map with a bright band: written as an EXR through the film.
  Film map(32, 16, {0, 0, 32, 16});
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      const size_t i = map.index(x, y);
      const float v = (y >= 2 && y < 7 && x >= 4 && x < 16) ? 4.f : 0.3f;
      map.rgb[3 * i] = v;
      map.rgb[3 * i + 1] = v * 0.5f;
      map.rgb[3 * i + 2] = 0.3f;
    }
  write_exr(dir / "sky.exr", map);
  const Scene s = scene(R"({
    "camera": {"eye": [0, -3.2, 0.4], "target": [0, 0, 0], "up": [0, 0, 1], "fov_deg": 40},
    "film": {"width": 20, "height": 20, "spp": 256, "max_depth": 2},
    "environment": {"map": "sky.exr", "intensity": 1.5, "rotation_deg": 30},
    "materials": {"g": {"type": "diffuse", "albedo": 0.8}},
    "objects": [{"mesh": "sphere.obj", "material": "g"}]})");
  const Renderer r(s);
  RenderOptions with = quiet(), without = quiet();
  without.next_event = false;
  const Film fa = r.render(with), fb = r.render(without);
  for (int c = 0; c < 3; ++c) {
    const double a = covered_mean(fa, c), b = covered_mean(fb, c);
    EXPECT_GT(a, 0.1);
    EXPECT_NEAR(a, b, 0.03 * a) << "channel " << c;
  }
}

const char* kSheet = R"({
  "camera": {"auto": true, "direction": [0.4, -1, 0.8], "fov_deg": 35, "aperture": 4},
  "film": {"width": 37, "height": 23, "spp": 3, "seed": 11, "max_depth": 6},
  "environment": {"constant": [0.3, 0.35, 0.4]},
  "lights": [{"type": "quad", "space": "bounds", "corner": [-0.5, -0.5, 1.5], "u": [1, 0, 0], "v": [0, 1, 0],
              "radiance": [8, 8, 8], "two_sided": true},
             {"type": "sun", "direction": [1, -1, 2], "irradiance": 2, "angle_deg": 5}],
  "materials": {"p": {"type": "diffuse", "albedo": 0.8,
                      "front_texture": {"type": "checker", "cells": 6, "values": [0.3, 1]}},
                "g": {"type": "diffuse", "albedo": 0.4}},
  "objects": [{"mesh": "sheet.obj", "material": "p"}],
  "ground": {"material": "g"}})";

void expect_same_pixels(const Film& a, const Film& b, const PixelRect& r) {
  int diffs = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const size_t i = a.index(x, y), j = b.index(x, y);
      for (int c = 0; c < 3; ++c) {
        diffs += a.rgb[3 * i + c] != b.rgb[3 * j + c];
        diffs += a.albedo[3 * i + c] != b.albedo[3 * j + c];
        diffs += a.normal[3 * i + c] != b.normal[3 * j + c];
      }
      diffs += a.alpha[i] != b.alpha[j];
      diffs += a.depth[i] != b.depth[j];
    }
  EXPECT_EQ(diffs, 0);
}

TEST_F(IntegratorTest, ThreadCountAndTileSizeNeverChangeAPixel) {
  const Scene s = scene(kSheet);
  const Renderer r(s);
  RenderOptions one = quiet(1), two = quiet(2);
  two.tile_size = 5;
  const Film a = r.render(one), b = r.render(two);
  expect_same_pixels(a, b, a.window());
  EXPECT_GT(image_mean(a), 0.01);
}

TEST_F(IntegratorTest, CropEqualsTheSameRegionOfTheFullFrame) {
  const Scene s = scene(kSheet);
  const Renderer r(s);
  RenderOptions crop = quiet();
  crop.crop = PixelRect{5, 3, 30, 19};
  const Film full = r.render(quiet()), part = r.render(crop);
  EXPECT_EQ(part.window(), *crop.crop);
  EXPECT_EQ(part.pixel_count(), 25u * 16u);
  expect_same_pixels(full, part, *crop.crop);
}

TEST_F(IntegratorTest, SeedChangesTheNoiseButNotTheGeometry) {
  Scene s = scene(kSheet);
  const Film a = Renderer(s).render(quiet());
  s.film.seed = 12;
  const Film b = Renderer(s).render(quiet());
  EXPECT_NE(a.rgb, b.rgb);
}

// A pinhole view with the sheet off-centre and the light in view: the
// renderer does not send Embree the camera rays of pixels its triangles'
// film rectangles leave out.
const char* kOffCentre = R"({
  "camera": {"eye": [230, -180, 160], "target": [110, 50, 10], "up": [0, 0, 1], "fov_deg": 34},
  "film": {"width": 48, "height": 36, "spp": 4, "seed": 5, "max_depth": 4},
  "environment": {"constant": [0.3, 0.35, 0.4]},
  "lights": [{"type": "quad", "corner": [40, 150, 90], "u": [40, 0, 0], "v": [0, 30, 0],
              "radiance": [8, 8, 8], "two_sided": true}],
  "materials": {"p": {"type": "diffuse", "albedo": 0.8}},
  "objects": [{"mesh": "sheet.obj", "material": "p"}]})";

TEST_F(IntegratorTest, CameraRaysLeftUntracedWouldHaveFoundNothing) {
  // Every pixel's camera rays, drawn as the renderer draws them, traced here
  // one by one: the pixel's coverage must count exactly the ones that hit.
  const Scene s = scene(kOffCentre);
  const Renderer r(s);
  RenderStats stats;
  const Film film = r.render(quiet(), &stats);
  const Camera camera(s.camera, s.film.width, s.film.height);
  int empty = 0, covered = 0, mismatched = 0;
  for (int y = 0; y < s.film.height; ++y)
    for (int x = 0; x < s.film.width; ++x) {
      int hits = 0;
      for (int k = 0; k < s.film.spp; ++k) {
        PixelSampler rng(s.film.seed, x, y, k);
        const Eigen::Vector2d jitter = rng.next2();
        Eigen::Vector3d o, d;
        camera.ray(x + jitter.x(), y + jitter.y(), Eigen::Vector2d::Zero(), o, d);
        RayHit h;
        hits += r.accel().intersect(o, d, 0, INFINITY, h);
      }
      const float alpha = film.alpha[film.index(x, y)];
      mismatched += alpha != static_cast<float>(hits) / static_cast<float>(s.film.spp);
      empty += hits == 0;
      covered += hits > 0;
    }
  EXPECT_EQ(mismatched, 0);
  // The view must leave pixels out and keep others for the check to mean anything.
  EXPECT_GT(empty, s.film.width * s.film.height / 4);
  EXPECT_GT(covered, s.film.width * s.film.height / 10);
  // The stats count the untraced camera rays: whole pixels' worth, some but
  // at most the empty pixels' (a pixel is left untraced only when none hits).
  EXPECT_EQ(stats.camera_rays_untraced % s.film.spp, 0);
  EXPECT_GT(stats.camera_rays_untraced, 0);
  EXPECT_LE(stats.camera_rays_untraced, static_cast<std::int64_t>(empty) * s.film.spp);
  // Tracing them all, as Mitsuba does, leaves none untraced and every bit as it was.
  RenderOptions all = quiet();
  all.trace_all_camera_rays = true;
  RenderStats all_stats;
  const Film traced = r.render(all, &all_stats);
  EXPECT_EQ(all_stats.camera_rays_untraced, 0);
  EXPECT_EQ(all_stats.rays, stats.rays);
  expect_same_pixels(film, traced, film.window());
  // Under a constant sky such pixels skip their samples' numbers and rays
  // altogether, except when the rays are recorded: the same bits either way.
  std::vector<RawRay> rays;
  RenderOptions recording = quiet();
  recording.record = &rays;
  const Film drawn = r.render(recording);
  // Every camera ray is recorded (then the bounce rays), traced or not.
  EXPECT_GT(rays.size(), static_cast<size_t>(s.film.width * s.film.height * s.film.spp));
  expect_same_pixels(film, drawn, film.window());
}

const char* kBacklit = R"({
  "camera": {"eye": [100, 70, 400], "target": [100, 70, 0], "up": [0, 1, 0], "fov_deg": 20},
  "film": {"width": 24, "height": 24, "spp": 16, "max_depth": 8},
  "lights": [{"type": "quad", "corner": [-100, -100, -60], "u": [400, 0, 0], "v": [0, 400, 0], "radiance": [3, 3, 3]}],
  "materials": {"m": MATERIAL},
  "objects": [{"mesh": "flat.obj", "material": "m"}]})";

TEST_F(IntegratorTest, BackLitPaperGlowsThroughAndThickerPaperLetsLessThrough) {
  // A sheet between the camera and a light facing it from behind: an opaque
  // Lambertian sheet shows black, paper transmits, and a thickness texture
  // that thickens the paper darkens it.
  io::write_obj(dir / "flat.obj", folded_sheet_mesh(8, 6, 1, 0));
  auto render = [&](const std::string& material) {
    std::string json = kBacklit;
    json.replace(json.find("MATERIAL"), 8, material);
    const Scene s = scene(json);
    const Film f = Renderer(s).render(quiet());
    int n = 0;
    const double mean = covered_mean(f, 1, &n);
    EXPECT_GT(n, 24 * 24 / 2);  // the sheet covers the view's centre
    for (float v : f.rgb) EXPECT_TRUE(std::isfinite(v));
    return mean;
  };
  EXPECT_EQ(render(R"({"type": "diffuse", "albedo": 0.8})"), 0.0);
  const double thin = render(R"({"type": "paper"})");
  const double textured =
      render(R"({"type": "paper", "thickness_texture": {"type": "checker", "values": [4, 4]}})");
  const double thick = render(R"({"type": "paper", "thickness": 1.048})");  // 4 × 0.262
  EXPECT_GT(thin, 0.05);
  EXPECT_LT(textured, 0.9 * thin);
  // The texture scales the thickness: the same as asking for it directly.
  EXPECT_NEAR(textured, thick, 0.05 * thick);
}

TEST_F(IntegratorTest, FrontTextureMapsThroughTheFlatPattern) {
  // A checker of black and white cells on the sheet's front: pixels on black
  // cells are the environment's reflection times 0, on white times 0.8.
  io::write_obj(dir / "flat.obj", folded_sheet_mesh(8, 6, 1, 0));
  const Scene s = scene(R"({
    "camera": {"eye": [100, 70, 400], "target": [100, 70, 0], "up": [0, 1, 0], "fov_deg": 20},
    "film": {"width": 32, "height": 32, "spp": 4, "max_depth": 1},
    "environment": {"constant": 1},
    "materials": {"m": {"type": "diffuse", "albedo": 0.8, "front_texture": {"type": "checker", "cells": 2, "values": [0, 1]}}},
    "objects": [{"mesh": "flat.obj", "material": "m"}]})");
  const Film f = Renderer(s).render(quiet());
  int black = 0, white = 0;
  for (size_t i = 0; i < f.pixel_count(); ++i) {
    if (f.alpha[i] != 1.0f) continue;
    if (f.albedo[3 * i] == 0.0f) ++black;
    if (std::abs(f.albedo[3 * i] - 0.8f) < 1e-6f) ++white;
  }
  EXPECT_GT(black, 100);
  EXPECT_GT(white, 100);
}

}  // namespace
}  // namespace cf::render

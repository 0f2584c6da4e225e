// Smooth shading and light choice, measured on images: a coarse mesh with
// vertex normals shades like a fine one (and unlike its own facets), light
// never leaks through the two-sided sheet, and choosing lights by power
// converges faster than choosing them uniformly.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "render/integrator.h"
#include "render/scene.h"
#include "test_dir.h"
#include "test_meshes.h"

namespace cf::render {
namespace {

using testing::curved_sheet_mesh;
using testing::sphere_mesh;

RenderOptions quiet() {
  RenderOptions o;
  o.threads = 2;
  o.progress = false;
  return o;
}

class ShadingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = cf::test::test_subdir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  Film render(const std::string& json) {
    const Scene s = parse_scene(json, dir / "scene.json");
    return Renderer(s).render(quiet());
  }
  std::filesystem::path dir;
};

// Mean over 4×4-pixel blocks of |a − b|, relative to b's mean there, over
// blocks whose whole 12×12 neighbourhood both films cover: blocks average the
// noise away, and the margin leaves out the silhouettes (a 16-gon is not a
// circle, whatever its normals), so what is left is shading.
double block_difference(const Film& a, const Film& b) {
  const int w = a.full_width(), h = a.full_height();
  auto covered = [&](int x0, int y0, int x1, int y1) {
    for (int y = std::max(0, y0); y < std::min(h, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(w, x1); ++x)
        if (a.alpha[a.index(x, y)] != 1.0f || b.alpha[b.index(x, y)] != 1.0f) return false;
    return x0 >= 0 && y0 >= 0 && x1 <= w && y1 <= h;
  };
  double diff = 0, ref = 0;
  for (int by = 0; by + 4 <= h; by += 4)
    for (int bx = 0; bx + 4 <= w; bx += 4) {
      if (!covered(bx - 4, by - 4, bx + 8, by + 8)) continue;
      double sa = 0, sb = 0;
      for (int y = by; y < by + 4; ++y)
        for (int x = bx; x < bx + 4; ++x)
          for (int c = 0; c < 3; ++c) {
            sa += a.rgb[3 * a.index(x, y) + c];
            sb += b.rgb[3 * b.index(x, y) + c];
          }
      diff += std::abs(sa - sb);
      ref += sb;
    }
  return ref > 0 ? diff / ref : NAN;
}

// The same scene with other random numbers.
std::string seeded(std::string json) {
  json.replace(json.find(R"("film": {)"), 9, R"("film": {"seed": 99, )");
  return json;
}

// A sphere lit from the side (the terminator crosses the frame) by a quad,
// with a dim environment.
std::string sphere_scene(const std::string& mesh, bool smooth) {
  return R"({
    "camera": {"eye": [0, -4.2, 0.5], "target": [0, 0, 0], "up": [0, 0, 1], "fov_deg": 34},
    "film": {"width": 64, "height": 64, "spp": 64, "max_depth": 3},
    "environment": {"constant": 0.05},
    "lights": [{"type": "quad", "corner": [3, -1, -1], "u": [0, 0, 2], "v": [0, 2, 0], "radiance": 6}],
    "materials": {"g": {"type": "diffuse", "albedo": 0.7}},
    "objects": [{"mesh": ")" +
         mesh + R"(", "material": "g", "smooth": )" + (smooth ? "true" : "false") + "}]}";
}

TEST_F(ShadingTest, CoarseSphereWithNormalsShadesLikeAFineOne) {
  io::write_obj(dir / "coarse.obj", sphere_mesh(1, 8, 16));
  io::write_obj(dir / "fine.obj", sphere_mesh(1, 64, 128));
  const Film fine = render(sphere_scene("fine.obj", true));
  // The noise floor: the fine sphere against itself with other random numbers.
  const double noise = block_difference(render(seeded(sphere_scene("fine.obj", true))), fine);
  const double smooth = block_difference(render(sphere_scene("coarse.obj", true)), fine);
  const double flat = block_difference(render(sphere_scene("coarse.obj", false)), fine);
  // Tolerance: within 2% of the brightness above the noise, mean over blocks.
  RecordProperty("noise", std::to_string(noise));
  RecordProperty("smooth", std::to_string(smooth));
  RecordProperty("flat", std::to_string(flat));
  EXPECT_LT(smooth, noise + 0.02) << "noise " << noise << ", flat " << flat;
  EXPECT_GT(flat - noise, 2 * (smooth - noise)) << "noise " << noise << ", smooth " << smooth;
}

// A curved sheet (a cylinder's arc) seen from above, lit from above-side.
std::string sheet_scene(const std::string& mesh, bool smooth, const std::string& light) {
  return R"({
    "camera": {"eye": [0.3, -3.5, 3.4], "target": [0, 0, 0.6], "up": [0, 0, 1], "fov_deg": 30},
    "film": {"width": 64, "height": 48, "spp": 64, "max_depth": 3},
    "lights": [)" +
         light + R"(],
    "materials": {"g": {"type": "diffuse", "albedo": 0.7}},
    "objects": [{"mesh": ")" +
         mesh + R"(", "material": "g", "smooth": )" + (smooth ? "true" : "false") + "}]}";
}

TEST_F(ShadingTest, CoarseCurvedFoldWithNormalsShadesLikeAFineOne) {
  io::write_obj(dir / "coarse.obj", curved_sheet_mesh(6, 1, 140, 2));
  io::write_obj(dir / "fine.obj", curved_sheet_mesh(96, 1, 140, 2));
  const std::string light =
      R"({"type": "quad", "corner": [2.5, -1, 0.2], "u": [0.8, 0, 2], "v": [0, 2, 0], "radiance": 6})";
  const Film fine = render(sheet_scene("fine.obj", true, light));
  const double noise = block_difference(render(seeded(sheet_scene("fine.obj", true, light))), fine);
  const double smooth = block_difference(render(sheet_scene("coarse.obj", true, light)), fine);
  const double flat = block_difference(render(sheet_scene("coarse.obj", false, light)), fine);
  RecordProperty("noise", std::to_string(noise));
  RecordProperty("smooth", std::to_string(smooth));
  RecordProperty("flat", std::to_string(flat));
  EXPECT_LT(smooth, noise + 0.02) << "noise " << noise << ", flat " << flat;
  EXPECT_GT(flat - noise, 2 * (smooth - noise)) << "noise " << noise << ", smooth " << smooth;
}

TEST_F(ShadingTest, NoLightLeaksThroughTheSheetWhateverTheNormals) {
  // The only light is under the (opaque, diffuse) arc, facing up: from above
  // the sheet must be black, however far its shading normals tilt.
  // The lamp sits high inside the arc, so no outer point of the sheet sees
  // it round the edges; the camera looks straight down.
  io::write_obj(dir / "coarse.obj", curved_sheet_mesh(5, 1, 160, 4));
  const Film film = render(R"({
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0.5], "up": [0, 1, 0], "fov_deg": 30},
    "film": {"width": 48, "height": 48, "spp": 64, "max_depth": 4},
    "lights": [{"type": "quad", "corner": [-0.3, -0.3, 0.5], "u": [0.6, 0, 0], "v": [0, 0.6, 0], "radiance": 20}],
    "materials": {"g": {"type": "diffuse", "albedo": 0.7}},
    "objects": [{"mesh": "coarse.obj", "material": "g"}]})");
  int covered = 0;
  for (size_t i = 0; i < film.pixel_count(); ++i)
    if (film.alpha[i] == 1.0f) {
      ++covered;
      for (int c = 0; c < 3; ++c) ASSERT_EQ(film.rgb[3 * i + c], 0.0f) << "pixel " << i;
    }
  EXPECT_GT(covered, 300);
}

double mse(const Film& a, const Film& ref) {
  double e = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) e += (a.rgb[i] - ref.rgb[i]) * (a.rgb[i] - ref.rgb[i]);
  return e / static_cast<double>(a.rgb.size());
}

TEST_F(ShadingTest, ChoosingLightsByPowerConvergesFasterThanUniformly) {
  // One bright lamp and four dim ones over a floor, all out of view.
  io::write_obj(dir / "sphere.obj", sphere_mesh(0.5, 12, 24));
  const std::string json = R"({
    "camera": {"eye": [0, 0, 10], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30},
    "film": {"width": 32, "height": 24, "spp": SPP, "max_depth": 2},
    "lights": [
      {"type": "quad", "corner": [-5, -0.5, 3], "u": [0, 1, 0], "v": [1, 0, 0], "radiance": 60},
      {"type": "quad", "corner": [5, -0.5, 2], "u": [0, 1, 0], "v": [1, 0, 0], "radiance": 0.5},
      {"type": "quad", "corner": [-0.5, 5, 2], "u": [0, 1, 0], "v": [1, 0, 0], "radiance": 0.5},
      {"type": "quad", "corner": [-0.5, -5, 2], "u": [0, 1, 0], "v": [1, 0, 0], "radiance": 0.5},
      {"type": "quad", "corner": [4, 4, 2], "u": [0, 1, 0], "v": [1, 0, 0], "radiance": 0.5}],
    "materials": {"g": {"type": "diffuse", "albedo": 0.6}},
    "objects": [{"mesh": "sphere.obj", "material": "g"}],
    "ground": {"material": "g"}})";
  auto at = [&](int spp) {
    std::string j = json;
    j.replace(j.find("SPP"), 3, std::to_string(spp));
    return parse_scene(j, dir / "scene.json");
  };
  const Scene ref_scene = at(2048), scene = at(16);
  const Film ref = Renderer(ref_scene).render(quiet());
  const Film power = Renderer(scene, LightChoice::kPower).render(quiet());
  const Film uniform = Renderer(scene, LightChoice::kUniform).render(quiet());
  // Both choices are unbiased: at the reference's sample count they agree.
  auto mean = [](const Film& f) {
    double m = 0;
    for (float v : f.rgb) m += v;
    return m / static_cast<double>(f.rgb.size());
  };
  const double mean_ref = mean(ref),
               mean_uniform = mean(Renderer(ref_scene, LightChoice::kUniform).render(quiet()));
  ASSERT_GT(mean_ref, 0);
  EXPECT_NEAR(mean_uniform / mean_ref, 1, 0.01);
  // Same samples, same rays per sample: uniform choice needs at least twice
  // the samples (time) to reach power choice's error.
  const double ratio = mse(uniform, ref) / mse(power, ref);
  RecordProperty("mse_ratio", std::to_string(ratio));
  EXPECT_GT(ratio, 2) << "MSE uniform " << mse(uniform, ref) << ", power " << mse(power, ref);
}

}  // namespace
}  // namespace cf::render

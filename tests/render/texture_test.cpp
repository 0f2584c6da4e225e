// Textures: bilinear lookup between texel centres, repetition, v up, the
// procedural patterns, and images read back from files we wrote.

#include "render/texture.h"

#include <gtest/gtest.h>

#include "render/exr_output.h"
#include "render/png_output.h"
#include "test_dir.h"
#include "test_meshes.h"
#include "util/error.h"

namespace cf::render {
namespace {

Image ramp(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        img.rgb[(static_cast<size_t>(y) * w + x) * 3 + c] = static_cast<float>(x + 10 * y + 100 * c);
  return img;
}

TEST(ImageTexture, BilinearBetweenTexelCentresWithVUp) {
  const ImageTexture t(ramp(4, 3));
  // Texel (x, y) centre: u = (x + 0.5) / w, v = 1 - (y + 0.5) / h.
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      const Color c = t.eval({(x + 0.5) / 4, 1 - (y + 0.5) / 3});
      EXPECT_NEAR(c[0], x + 10 * y, 1e-9);
      EXPECT_NEAR(c[2], x + 10 * y + 200, 1e-9);
    }
  // Halfway between texels (1, 1) and (2, 1): the mean; repetition in u and v.
  EXPECT_NEAR(t.eval({2.0 / 4, 1 - 1.5 / 3})[0], 11.5, 1e-9);
  EXPECT_NEAR(t.eval({2.0 / 4 + 3, 1 - 1.5 / 3 - 2})[0], 11.5, 1e-9);
}

TEST(ProceduralTexture, CheckerStripesAndNoise) {
  const CheckerTexture c({4, 2}, Color::Constant(1), Color::Constant(3));
  EXPECT_EQ(c.eval({0.1, 0.1})[0], 1);
  EXPECT_EQ(c.eval({0.3, 0.1})[0], 3);
  EXPECT_EQ(c.eval({0.3, 0.6})[0], 1);
  const StripesTexture s(10, 0, 0.25, Color::Constant(1), Color::Constant(2));
  EXPECT_EQ(s.eval({0.02, 0.7})[0], 1);
  EXPECT_EQ(s.eval({0.05, 0.1})[0], 2);
  const NoiseTexture n(6, 3, 5, Color::Constant(2), Color::Constant(4));
  double lo = 10, hi = -10;
  for (int i = 0; i < 400; ++i) {
    const double v = n.eval({i * 0.013, i * 0.0071})[0];
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    EXPECT_EQ(v, n.eval({i * 0.013, i * 0.0071})[0]);  // deterministic
  }
  EXPECT_GE(lo, 2);
  EXPECT_LE(hi, 4);
  EXPECT_GT(hi - lo, 0.5);  // it varies
}

TEST(ReadImage, PngAndExrWrittenByTheRendererReadBack) {
  const auto dir = cf::test::test_subdir("read_image");
  Film film(5, 3, {0, 0, 5, 3});
  for (size_t i = 0; i < film.rgb.size(); ++i) film.rgb[i] = static_cast<float>(i % 7) / 8;
  write_exr(dir / "a.exr", film);
  write_png(dir / "a.png", film);
  const Image exr = read_image(dir / "a.exr"), png = read_image(dir / "a.png");
  ASSERT_EQ(exr.width, 5);
  ASSERT_EQ(png.height, 3);
  for (size_t i = 0; i < film.rgb.size(); ++i) {
    EXPECT_EQ(exr.rgb[i], film.rgb[i]);
    EXPECT_NEAR(png.rgb[i], film.rgb[i], 0.01);
  }
  EXPECT_THROW(read_image(dir / "missing.png"), Error);
  EXPECT_THROW(read_image(dir / "a.tga"), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cf::render

#include "render/png_output.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "util/atomic_file.h"
#include "util/error.h"

namespace cf::render {
namespace {
double linear_to_srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; }
}  // namespace

void write_png(const std::filesystem::path& path, const Film& film, const PngOptions& options) {
  const int w = film.window().width(), h = film.window().height();
  const double scale = std::exp2(options.exposure);
  std::vector<unsigned char> bytes(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < bytes.size(); ++i) {
    const double v = std::clamp(static_cast<double>(film.rgb[i]) * scale, 0.0, 1.0);
    bytes[i] = static_cast<unsigned char>(std::lround(linear_to_srgb(std::isfinite(v) ? v : 0.0) * 255));
  }
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w);
  img.height = static_cast<png_uint_32>(h);
  img.format = PNG_FORMAT_RGB;
  AtomicPath out(path);
  if (!png_image_write_to_file(&img, out.temp().c_str(), 0, bytes.data(), 0, nullptr))
    throw Error(path.string(), std::string("cannot write PNG: ") + img.message);
  out.commit();
}

}  // namespace cf::render

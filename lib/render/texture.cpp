#include "render/texture.h"

#include <png.h>

#include <cmath>
#include <numbers>

#include "io/exr_image.h"
#include "render/rng.h"
#include "util/error.h"
#include "util/text.h"

namespace cf::render {
namespace {

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

Image read_png(const std::filesystem::path& path, bool linear) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw Error(path.string(), std::string("cannot read PNG: ") + img.message);
  img.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> bytes(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, bytes.data(), 0, nullptr)) {
    const std::string msg = img.message;
    png_image_free(&img);
    throw Error(path.string(), "cannot read PNG: " + msg);
  }
  Image out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  float table[256];
  for (int i = 0; i < 256; ++i) table[i] = static_cast<float>(linear ? i / 255.0 : srgb_to_linear(i / 255.0));
  out.rgb.resize(bytes.size());
  for (size_t i = 0; i < bytes.size(); ++i) out.rgb[i] = table[bytes[i]];
  return out;
}

// R G B, or Y for grey, of an EXR read by io's EXR layer.
Image read_exr(const std::filesystem::path& path) {
  const io::ExrImage exr = io::read_exr(path);
  auto channel = [&](const char* name) -> const std::vector<float>* {
    const io::ExrChannel* c = exr.channel(name);
    return c ? &c->values : nullptr;
  };
  const std::vector<float>* rgb[3] = {channel("R"), channel("G"), channel("B")};
  const std::vector<float>* y = channel("Y");
  const bool grey = !rgb[0] && y;
  if (!grey && !(rgb[0] && rgb[1] && rgb[2])) throw Error(path.string(), "EXR has neither R G B nor Y channels");
  Image out;
  out.width = exr.data_window.width();
  out.height = exr.data_window.height();
  const size_t n = static_cast<size_t>(out.width) * static_cast<size_t>(out.height);
  out.rgb.resize(n * 3);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = (*(grey ? y : rgb[c]))[i];
  return out;
}

Color lerp(const Color& a, const Color& b, double t) { return a + (b - a) * t; }

}  // namespace

Image read_image(const std::filesystem::path& path, bool linear) {
  const std::string ext = lowercase(path.extension().string());
  Image img;
  if (ext == ".png")
    img = read_png(path, linear);
  else if (ext == ".exr")
    img = read_exr(path);
  else
    throw Error(path.string(), "unsupported image format (PNG or EXR expected)");
  if (img.width <= 0 || img.height <= 0) throw Error(path.string(), "image is empty");
  for (float v : img.rgb)
    if (!std::isfinite(v)) throw Error(path.string(), "image has non-finite pixels");
  return img;
}

Color ImageTexture::eval(const Eigen::Vector2d& uv) const {
  const int w = m_image.width, h = m_image.height;
  const double x = (uv.x() - std::floor(uv.x())) * w - 0.5;
  const double y = (1 - (uv.y() - std::floor(uv.y()))) * h - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double tx = x - fx, ty = y - fy;
  auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
  const int x0 = wrap(static_cast<int>(fx), w), x1 = wrap(static_cast<int>(fx) + 1, w);
  const int y0 = wrap(static_cast<int>(fy), h), y1 = wrap(static_cast<int>(fy) + 1, h);
  return lerp(lerp(m_image.at(x0, y0), m_image.at(x1, y0), tx), lerp(m_image.at(x0, y1), m_image.at(x1, y1), tx),
              ty);
}

Color CheckerTexture::eval(const Eigen::Vector2d& uv) const {
  const long i = static_cast<long>(std::floor(uv.x() * m_cells.x()));
  const long j = static_cast<long>(std::floor(uv.y() * m_cells.y()));
  return ((i + j) & 1) == 0 ? m_a : m_b;
}

StripesTexture::StripesTexture(double count, double angle_deg, double duty, Color a, Color b)
    : m_count(count), m_duty(duty), m_a(a), m_b(b) {
  const double t = angle_deg * std::numbers::pi / 180;
  m_dir = {std::cos(t), std::sin(t)};
}

Color StripesTexture::eval(const Eigen::Vector2d& uv) const {
  const double s = uv.dot(m_dir) * m_count;
  return s - std::floor(s) < m_duty ? m_a : m_b;
}

Color NoiseTexture::eval(const Eigen::Vector2d& uv) const {
  auto lattice = [this](long i, long j, int octave) {
    const std::uint64_t h =
        mix64(m_seed ^ mix64(static_cast<std::uint64_t>(i) * 0x9E3779B1ull ^
                             mix64(static_cast<std::uint64_t>(j) + 0x632BE5ABull * (octave + 1))));
    return static_cast<double>(h >> 11) * 0x1.0p-53;
  };
  auto smooth = [](double t) { return t * t * (3 - 2 * t); };
  double sum = 0, amp = 1, norm = 0, freq = m_frequency;
  for (int o = 0; o < m_octaves; ++o) {
    const double x = uv.x() * freq, y = uv.y() * freq;
    const double fx = std::floor(x), fy = std::floor(y);
    const long i = static_cast<long>(fx), j = static_cast<long>(fy);
    const double tx = smooth(x - fx), ty = smooth(y - fy);
    const double a = lattice(i, j, o) + (lattice(i + 1, j, o) - lattice(i, j, o)) * tx;
    const double b = lattice(i, j + 1, o) + (lattice(i + 1, j + 1, o) - lattice(i, j + 1, o)) * tx;
    sum += amp * (a + (b - a) * ty);
    norm += amp;
    amp *= 0.5;
    freq *= 2;
  }
  return lerp(m_a, m_b, norm > 0 ? sum / norm : 0);
}

}  // namespace cf::render

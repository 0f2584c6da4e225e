#include "render/exr_output.h"

#include <vector>

namespace cf::render {

io::ExrImage exr_image(const Film& film, const ExrOptions& options) {
  const PixelRect& w = film.window();
  io::ExrImage image;
  image.display_window = {0, 0, film.full_width(), film.full_height()};
  image.data_window = {w.x0, w.y0, w.x1, w.y1};

  // Each channel is one component of an interleaved film buffer.
  struct Plane {
    const char* name;
    const std::vector<float>* source;
    int stride, offset;
  };
  const Plane planes[] = {
      {"A", &film.alpha, 1, 0},         {"B", &film.rgb, 3, 2},           {"G", &film.rgb, 3, 1},
      {"R", &film.rgb, 3, 0},           {"albedo.B", &film.albedo, 3, 2}, {"albedo.G", &film.albedo, 3, 1},
      {"albedo.R", &film.albedo, 3, 0}, {"depth.Z", &film.depth, 1, 0},   {"normal.X", &film.normal, 3, 0},
      {"normal.Y", &film.normal, 3, 1}, {"normal.Z", &film.normal, 3, 2},
  };
  const size_t n = film.pixel_count();
  for (const Plane& p : planes) {
    io::ExrChannel& c = image.channels.emplace_back(io::ExrChannel{p.name, options.half, std::vector<float>(n)});
    for (size_t i = 0; i < n; ++i) c.values[i] = (*p.source)[i * p.stride + p.offset];
  }
  return image;
}

void write_exr(const std::filesystem::path& path, const Film& film, const ExrOptions& options) {
  io::write_exr(path, exr_image(film, options));
}

}  // namespace cf::render

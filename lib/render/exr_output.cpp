#include "render/exr_output.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <half.h>

#include <string>
#include <vector>

#include "util/atomic_file.h"
#include "util/error.h"

namespace cf::render {

void write_exr(const std::filesystem::path& path, const Film& film, const ExrOptions& options) {
  const PixelRect& w = film.window();
  const Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(film.full_width() - 1, film.full_height() - 1));
  const Imath::Box2i data(Imath::V2i(w.x0, w.y0), Imath::V2i(w.x1 - 1, w.y1 - 1));
  Imf::Header header(display, data);
  header.compression() = Imf::ZIP_COMPRESSION;
  const Imf::PixelType type = options.half ? Imf::HALF : Imf::FLOAT;

  struct Plane {
    const char* name;
    const std::vector<float>* source;
    int stride, offset;
  };
  const Plane planes[] = {
      {"R", &film.rgb, 3, 0},           {"G", &film.rgb, 3, 1},           {"B", &film.rgb, 3, 2},
      {"A", &film.alpha, 1, 0},         {"albedo.R", &film.albedo, 3, 0}, {"albedo.G", &film.albedo, 3, 1},
      {"albedo.B", &film.albedo, 3, 2}, {"normal.X", &film.normal, 3, 0}, {"normal.Y", &film.normal, 3, 1},
      {"normal.Z", &film.normal, 3, 2}, {"depth.Z", &film.depth, 1, 0},
  };
  const size_t n = film.pixel_count();
  std::vector<std::vector<float>> floats;
  std::vector<std::vector<half>> halves;
  Imf::FrameBuffer fb;
  const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(w.x0) + static_cast<std::ptrdiff_t>(w.y0) * w.width();
  for (const Plane& p : planes) {
    header.channels().insert(p.name, Imf::Channel(type));
    if (options.half) {
      auto& buf = halves.emplace_back(n);
      for (size_t i = 0; i < n; ++i) buf[i] = half((*p.source)[i * p.stride + p.offset]);
      char* base = reinterpret_cast<char*>(buf.data()) - origin * static_cast<std::ptrdiff_t>(sizeof(half));
      fb.insert(p.name, Imf::Slice(Imf::HALF, base, sizeof(half), sizeof(half) * static_cast<size_t>(w.width())));
    } else {
      auto& buf = floats.emplace_back(n);
      for (size_t i = 0; i < n; ++i) buf[i] = (*p.source)[i * p.stride + p.offset];
      char* base = reinterpret_cast<char*>(buf.data()) - origin * static_cast<std::ptrdiff_t>(sizeof(float));
      fb.insert(p.name,
                Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<size_t>(w.width())));
    }
  }
  AtomicPath out(path);
  try {
    Imf::OutputFile file(out.temp().c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(w.height());
  } catch (const std::exception& e) {
    throw Error(path.string(), std::string("cannot write EXR: ") + e.what());
  }
  out.commit();
}

}  // namespace cf::render

#include "io/exr_image.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <half.h>

#include <cstddef>

#include "util/atomic_file.h"
#include "util/error.h"

namespace cf::io {
namespace {

ExrWindow window_of(const Imath::Box2i& b) { return {b.min.x, b.min.y, b.max.x + 1, b.max.y + 1}; }

Imath::Box2i box_of(const ExrWindow& w) { return {Imath::V2i(w.x0, w.y0), Imath::V2i(w.x1 - 1, w.y1 - 1)}; }

// OpenEXR slices address absolute pixel (x, y) as base + x*xs + y*ys, so the
// base points before the buffer by the data window's origin.
template <typename T>
Imf::Slice slice(Imf::PixelType type, std::vector<T>& values, const ExrWindow& w) {
  const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(w.x0) + static_cast<std::ptrdiff_t>(w.y0) * w.width();
  char* base = reinterpret_cast<char*>(values.data()) - origin * static_cast<std::ptrdiff_t>(sizeof(T));
  return Imf::Slice(type, base, sizeof(T), sizeof(T) * static_cast<size_t>(w.width()));
}

}  // namespace

const ExrChannel* ExrImage::channel(std::string_view name) const {
  for (const ExrChannel& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

ExrImage read_exr(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path.string(), "no such file");
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    ExrImage image;
    image.display_window = window_of(header.displayWindow());
    image.data_window = window_of(header.dataWindow());
    const ExrWindow& w = image.data_window;
    const size_t n = static_cast<size_t>(w.width()) * static_cast<size_t>(w.height());
    for (auto c = header.channels().begin(); c != header.channels().end(); ++c) {
      if (c.channel().type == Imf::UINT) throw Error(path.string(), "unsigned-integer channel", c.name());
      if (c.channel().xSampling != 1 || c.channel().ySampling != 1)
        throw Error(path.string(), "subsampled channel", c.name());
      image.channels.push_back({c.name(), c.channel().type == Imf::HALF, std::vector<float>(n)});
    }
    Imf::FrameBuffer fb;
    for (ExrChannel& c : image.channels) fb.insert(c.name, slice(Imf::FLOAT, c.values, w));
    file.setFrameBuffer(fb);
    file.readPixels(w.y0, w.y1 - 1);
    return image;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path.string(), std::string("cannot read EXR: ") + e.what());
  }
}

void write_exr(const std::filesystem::path& path, const ExrImage& image) {
  const ExrWindow& w = image.data_window;
  Imf::Header header(box_of(image.display_window), box_of(w));
  header.compression() = Imf::ZIP_COMPRESSION;
  // The writer wants buffers of the file's pixel type (it converts on
  // reading only). Slices only read them; OpenEXR's API takes them non-const.
  std::vector<std::vector<float>> floats;
  std::vector<std::vector<half>> halves;
  floats.reserve(image.channels.size());
  halves.reserve(image.channels.size());
  Imf::FrameBuffer fb;
  for (const ExrChannel& c : image.channels) {
    header.channels().insert(c.name, Imf::Channel(c.half ? Imf::HALF : Imf::FLOAT));
    if (c.half) {
      auto& h = halves.emplace_back(c.values.begin(), c.values.end());  // exact for values read from half
      fb.insert(c.name, slice(Imf::HALF, h, w));
    } else {
      fb.insert(c.name, slice(Imf::FLOAT, floats.emplace_back(c.values), w));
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

}  // namespace cf::io

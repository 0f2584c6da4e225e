#include "render/film.h"

#include <charconv>

#include "util/check.h"
#include "util/error.h"

namespace cf::render {

PixelRect parse_crop(const std::string& text, int width, int height, const std::string& what) {
  int v[4];
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 4; ++i) {
    const auto r = std::from_chars(p, end, v[i]);
    if (r.ec != std::errc()) throw Error(what, "expected X0,Y0,X1,Y1 (pixels), got \"" + text + "\"");
    p = r.ptr;
    if (i < 3) {
      if (p == end || *p != ',') throw Error(what, "expected X0,Y0,X1,Y1 (pixels), got \"" + text + "\"");
      ++p;
    }
  }
  if (p != end) throw Error(what, "expected X0,Y0,X1,Y1 (pixels), got \"" + text + "\"");
  const PixelRect r{v[0], v[1], v[2], v[3]};
  if (r.x0 < 0 || r.y0 < 0 || r.x1 > width || r.y1 > height)
    throw Error(
        what, "crop " + text + " outside the " + std::to_string(width) + "x" + std::to_string(height) + " image");
  if (r.x1 <= r.x0 || r.y1 <= r.y0) throw Error(what, "crop " + text + " has zero area (X1, Y1 are exclusive)");
  return r;
}

Film::Film(int full_width, int full_height, PixelRect window)
    : m_full_width(full_width), m_full_height(full_height), m_window(window) {
  CHECK_GT(window.width(), 0);
  CHECK_GT(window.height(), 0);
  const size_t n = pixel_count();
  rgb.assign(3 * n, 0.f);
  alpha.assign(n, 0.f);
  albedo.assign(3 * n, 0.f);
  normal.assign(3 * n, 0.f);
  depth.assign(n, 0.f);
}

}  // namespace cf::render

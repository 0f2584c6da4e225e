#include "io/exr_tiles.h"

#include <algorithm>
#include <string>

#include "util/error.h"

namespace cf::io {

ExrImage assemble_tiles(const std::vector<ExrImage>& tiles) {
  if (tiles.empty()) throw Error("no tiles to assemble");
  const ExrImage& first = tiles.front();
  ExrImage out;
  out.display_window = first.display_window;
  out.data_window = first.data_window;
  for (const ExrImage& t : tiles) {
    out.data_window.x0 = std::min(out.data_window.x0, t.data_window.x0);
    out.data_window.y0 = std::min(out.data_window.y0, t.data_window.y0);
    out.data_window.x1 = std::max(out.data_window.x1, t.data_window.x1);
    out.data_window.y1 = std::max(out.data_window.y1, t.data_window.y1);
  }
  const ExrWindow& w = out.data_window;
  const size_t n = static_cast<size_t>(w.width()) * static_cast<size_t>(w.height());
  for (const ExrChannel& c : first.channels) out.channels.push_back({c.name, c.half, std::vector<float>(n)});
  std::vector<int> covered(n, 0);
  size_t area = 0;
  for (size_t k = 0; k < tiles.size(); ++k) {
    const ExrImage& t = tiles[k];
    const std::string tile = "tile " + std::to_string(k);
    if (!(t.display_window == first.display_window)) throw Error(tile + ": display window differs from tile 0's");
    if (t.channels.size() != first.channels.size()) throw Error(tile + ": channels differ from tile 0's");
    for (size_t c = 0; c < t.channels.size(); ++c)
      if (t.channels[c].name != first.channels[c].name || t.channels[c].half != first.channels[c].half)
        throw Error(tile + ": channel " + t.channels[c].name + " differs from tile 0's");
    const ExrWindow& tw = t.data_window;
    for (int y = tw.y0; y < tw.y1; ++y) {
      const size_t dst = static_cast<size_t>(y - w.y0) * w.width() + (tw.x0 - w.x0);
      const size_t src = static_cast<size_t>(y - tw.y0) * tw.width();
      for (int x = 0; x < tw.width(); ++x)
        if (covered[dst + x]++)
          throw Error(tile + ": overlaps another tile at pixel " + std::to_string(tw.x0 + x) + "," +
                      std::to_string(y));
      for (size_t c = 0; c < t.channels.size(); ++c)
        std::copy_n(t.channels[c].values.begin() + static_cast<std::ptrdiff_t>(src), tw.width(),
                    out.channels[c].values.begin() + static_cast<std::ptrdiff_t>(dst));
    }
    area += static_cast<size_t>(tw.width()) * static_cast<size_t>(tw.height());
  }
  if (area != n) throw Error("the tiles leave pixels of their bounding window uncovered");
  return out;
}

}  // namespace cf::io

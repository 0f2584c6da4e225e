#pragma once
// OpenEXR frames as plain arrays: what curvefold-render writes, read back for
// comparison (curvefold-diff) and for assembling tiles rendered apart. Windows
// are in pixels, x1 and y1 exclusive; channel values are row-major over the
// data window, as floats (half channels convert exactly both ways).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cf::io {

struct ExrWindow {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< pixels [x0, x1) × [y0, y1)
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool operator==(const ExrWindow&) const = default;
};

struct ExrChannel {
  std::string name;           ///< e.g. "R", "albedo.G", "depth.Z"
  bool half = false;          ///< stored as 16-bit half (else 32-bit float)
  std::vector<float> values;  ///< data_window.width() × height(), row-major
};

struct ExrImage {
  ExrWindow display_window;          ///< the whole image
  ExrWindow data_window;             ///< the pixels stored (a crop for tiles)
  std::vector<ExrChannel> channels;  ///< in the file's (alphabetical) order

  /// The channel called `name`, or null when the image has none.
  const ExrChannel* channel(std::string_view name) const;
};

/// Reads every channel of a scanline or tiled EXR as floats. Throws cf::Error
/// naming the file when it cannot be read or holds non-float (uint) channels.
ExrImage read_exr(const std::filesystem::path& path);

/// Writes the image atomically (temporary name, renamed when complete), ZIP
/// compressed, each channel in its own pixel type. Throws cf::Error on failure.
void write_exr(const std::filesystem::path& path, const ExrImage& image);

}  // namespace cf::io

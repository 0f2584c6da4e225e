#pragma once
// Tiles of one frame, rendered apart (curvefold-render --crop), put back into
// one image. Pixels are copied, never resampled or blended, so the result
// equals an unsplit render bit for bit.

#include <vector>

#include "io/exr_image.h"

namespace cf::io {

/// The image covering the union of the tiles' data windows (which must be a
/// rectangle they tile exactly, with no overlap). All tiles must share the
/// display window and the channels (names and pixel types). Throws cf::Error
/// ("tile N: what") when they do not.
ExrImage assemble_tiles(const std::vector<ExrImage>& tiles);

}  // namespace cf::io

#pragma once
// The OpenEXR frame: R G B A (beauty, linear, alpha = coverage) plus the AOV
// layers albedo.R albedo.G albedo.B, normal.X normal.Y normal.Z (world space)
// and depth.Z (camera-space distance along the view axis; 0 where nothing was hit).
// The display window is always the full image; the data window is the
// film's window, so crops rendered apart assemble with standard EXR tools.
// The file itself is written by io's EXR layer (io/exr_image.h).

#include <filesystem>

#include "io/exr_image.h"
#include "render/film.h"

namespace cf::render {

struct ExrOptions {
  bool half = false;  ///< 16-bit half floats instead of 32-bit floats
};

/// The film as an EXR image: its eleven channels, display window the full image, data window the film's.
io::ExrImage exr_image(const Film& film, const ExrOptions& options = {});

/// Writes exr_image(film) atomically (temporary name, renamed when complete).
/// Throws cf::Error naming the file on failure.
void write_exr(const std::filesystem::path& path, const Film& film, const ExrOptions& options = {});

}  // namespace cf::render

#pragma once
// The comparisons behind diff_outputs for the kinds that are not meshes:
// fold reports and EXR frames. Internal to lib/io.

#include <filesystem>
#include <string>

#include "io/output_diff.h"

namespace cf::io::detail {

/// report.json: same keys, same strings and booleans, same array lengths,
/// numbers within the report tolerances; timings (seconds, run) and input
/// paths are skipped.
void diff_report(const std::filesystem::path& a, const std::filesystem::path& b, const DiffOptions& options,
                 const std::string& name, DiffResult& result);

/// EXR frames: same windows and channels; per channel the largest value
/// difference (and its pixel) and the RMSE within the pixel tolerances.
void diff_exr(const std::filesystem::path& a, const std::filesystem::path& b, const DiffOptions& options,
              const std::string& name, DiffResult& result);

}  // namespace cf::io::detail

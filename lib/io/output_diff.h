#pragma once
// Compares two curvefold outputs within a tolerance: what CI regression jobs
// run against golden files (curvefold-diff). Text bytes may differ (number
// formatting, comments); geometry, labels, a fold report's figures and an EXR
// frame's pixels are what is compared.

#include <filesystem>
#include <string>
#include <vector>

namespace cf::io {

struct DiffOptions {
  /// Largest allowed coordinate difference, in the files' units (mm), after
  /// scaling by `relative` when set.
  double tolerance = 1e-6;
  /// Tolerance is relative to the bounding-box diagonal of the first file.
  bool relative = false;
  /// report.json: a figure may differ by rel_tol × max(|a|, |b|) or by abs_tol,
  /// whichever is larger; status, strings and the step count must match exactly.
  double report_rel_tolerance = 1e-6;
  double report_abs_tolerance = 1e-12;
  /// EXR: largest allowed difference of one channel value (0: identical values).
  double pixel_tolerance = 0;
  /// EXR: largest allowed root-mean-square difference of one channel.
  double pixel_rmse_tolerance = 0;
  /// report.json: keys left out wherever they occur, besides those never
  /// compared (wall-clock seconds, where the input lay); e.g. "iterations",
  /// the solver's effort, which a change of rounding can move by one round.
  std::vector<std::string> ignored_keys;
};

/// The largest difference of one kind and where it is ("step_012.obj vertex 7").
struct LargestDiff {
  double value = 0;
  std::string where;  ///< empty when nothing of this kind was compared
  /// Keeps (value, where) when value is larger (NaN counts as largest).
  void offer(double v, const std::string& at);
};

struct DiffResult {
  bool equal = true;                  ///< within tolerance and same structure
  double max_coordinate_diff = 0;     ///< largest vertex distance found
  std::vector<std::string> findings;  ///< one line per difference ("step_012.obj: vertex 7 moved 0.02")
  LargestDiff coordinate;             ///< largest vertex distance (mm) and where
  LargestDiff figure;                 ///< largest report.json figure difference, relative to the larger value
  LargestDiff pixel;                  ///< largest EXR channel-value difference and where
};

/// One line for the end of a comparison: "equal" or "different", then the
/// largest difference of each kind compared and where it is.
std::string diff_summary(const DiffResult& result);

/// Compares two OBJ files, two FOLD files, two fold reports (report.json), two
/// EXR frames, or two folders holding such files (matched by name; a file
/// present on one side only is a difference).
/// Throws cf::Error for unreadable or malformed input.
DiffResult diff_outputs(const std::filesystem::path& a, const std::filesystem::path& b,
                        const DiffOptions& options = {});

}  // namespace cf::io

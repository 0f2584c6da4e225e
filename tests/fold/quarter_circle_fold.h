#pragma once
// A small curved crease pattern saved as FOLD, for the end-to-end fold
// tests: a 60 mm square whose quarter circle valley (R 40 mm about the
// corner (0, 0), `n` straight edges, 150°) runs from the bottom edge to the
// left edge; and the pattern meshed and folded in a fresh folder.

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "drawn_fold.h"
#include "test_dir.h"
#include "util/atomic_file.h"

namespace cf::test {

inline std::string quarter_circle_fold(int n) {
  std::ostringstream v;
  v << std::setprecision(17) << "[0,0],[40,0],[60,0],[60,60],[0,60],[0,40]";
  for (int k = 1; k < n; ++k) {
    const double t = std::numbers::pi / 2 * k / n;
    v << ",[" << 40 * std::cos(t) << "," << 40 * std::sin(t) << "]";
  }
  std::string e = "[0,1],[1,2],[2,3],[3,4],[4,5],[5,0]", a = "\"B\",\"B\",\"B\",\"B\",\"B\",\"B\"",
              f = "0,0,0,0,0,0";
  for (int k = 0; k < n; ++k) {
    const int p = k == 0 ? 1 : 5 + k, q = k == n - 1 ? 5 : 6 + k;
    e += ",[" + std::to_string(p) + "," + std::to_string(q) + "]";
    a += ",\"V\"";
    f += ",150";
  }
  return "{\"file_spec\":1.1,\"frame_classes\":[\"creasePattern\"],\"frame_unit\":\"mm\",\"vertices_coords\":[" +
         v.str() + "],\"edges_vertices\":[" + e + "],\"edges_assignment\":[" + a + "],\"edges_foldAngle\":[" + f +
         "]}";
}

/// The quarter circle with 20 edges meshed by curvefold-mesh and folded by
/// curvefold-fold with fold_args in a fresh folder: its report.json, or why
/// there is none (skip: a tool is not built; failure: a run failed).
struct QuarterCircleRun {
  nlohmann::json report;
  std::string skip, failure;
};
inline QuarterCircleRun fold_quarter_circle(const std::string& fold_args) {
  namespace fs = std::filesystem;
  QuarterCircleRun out;
  for (const char* tool : {"curvefold-mesh", "curvefold-fold"})
    if (!fs::exists(fs::path(CF_BIN_DIR) / tool)) {
      out.skip = std::string(tool) + " is not built";
      return out;
    }
  const fs::path dir = test_dir();
  write_file_atomic(dir / "quarter.fold", quarter_circle_fold(20));
  const DrawnFold run = mesh_and_fold(dir / "quarter.fold", dir, "", fold_args);
  if (run.mesh.status != 0 || run.fold.status != 0) {
    out.failure = run.mesh.status != 0 ? "curvefold-mesh: " + run.mesh.err : "curvefold-fold: " + run.fold.err;
    return out;
  }
  out.report = nlohmann::json::parse(read_file(dir / "out" / "report.json"));
  return out;
}

}  // namespace cf::test

#pragma once
// report.json of curvefold-deform: the figures of every Newton-type iteration
// (energy, step size, halvings, where the time went), so a user can plot
// convergence, plus what was constrained and, for the robustness demo, how
// well the shape came back.

#include <cstdint>
#include <optional>
#include <string>

#include "deform/deformed_shape.h"

namespace cf::deform {

struct DeformReportInfo {
  std::string mesh;  ///< input file, or "generated bar" etc.
  int vertices = 0, faces = 0;
  std::optional<std::uint64_t> scramble_seed;
  double total_s = 0;  ///< whole run, reading to writing
};

/// The report as JSON text (numbers in shortest round-trip form):
/// { "mesh", "vertices", "faces", "fixed_faces", "handle_faces", "prism_half_height",
///   "bbox_diagonal", "setup_s", "total_s",
///   "solves": [ { "fraction", "energy_start", "energy_end", "converged", "factorizations",
///                 "iterations": [ { "iteration", "energy", "lambda", "halvings", "refactored",
///                                   "assembly_s", "factorization_s", "solve_s", "projection_s" } ] } ],
///   "scramble": { "seed", "max_deviation_aligned", "max_deviation",
///                 "max_deviation_aligned_relative" } }   (scramble only; relative to bbox_diagonal)
std::string deform_report_json(const DeformResult& result, const DeformReportInfo& info);

}  // namespace cf::deform

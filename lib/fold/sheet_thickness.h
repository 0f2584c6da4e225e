#pragma once
// The thickness a fold models its sheet with: the prism half-height, taken
// from the sheet's size rather than its triangles, so that a finer mesh
// changes the discretisation, not the paper (lib/primo/README.md "Why a fold
// step costs more iterations on a finer mesh").

#include <Eigen/Core>

namespace cf::fold {

/// Default prism half-height as a fraction of the flat sheet's bounding-box
/// diagonal: half the mean edge of curvefold-mesh's default mesh (largest edge
/// diagonal / 40) where curvature grading does not refine it (measured: curved-pleat.svg
/// 1/125, curvedPleatSimple 1/116, scripts/bench fold's 2.5k sheet 1/130), so such a
/// fold at the default size models nearly the sheet it did. Where grading refines the
/// default mesh the sheet is thicker than it was (comet 1/336, shell6 1/239 before).
inline constexpr double kHalfHeightPerDiagonal = 1.0 / 128;

/// The flat sheet's bounding-box diagonal, mm: the same for every mesh of one
/// drawing, since the outline's corners are mesh vertices at any size.
/// flat: #V by 2 flat positions, mm (at least one row).
double sheet_diagonal(const Eigen::MatrixX2d& flat);

/// The prism half-height a fold uses, mm: `requested` when > 0 (--prism-half-height),
/// else kHalfHeightPerDiagonal × sheet_diagonal(flat).
double sheet_half_height(const Eigen::MatrixX2d& flat, double requested);

}  // namespace cf::fold

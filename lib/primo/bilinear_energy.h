#pragma once
// Closed forms of the PriMo coupling integrals. The face term integrates the
// squared distance of two bilinear side patches over [0,1]², the edge term the
// squared distance of two straight mid-surface edges over [0,1]; both are
// quadratic forms in the corner differences.

#include <Eigen/Core>
#include <array>

namespace cf::primo {

/// Corner differences of a side patch: d[k][l], k along the edge, l across
/// the prism height, each in {0, 1}.
using PatchCorners = std::array<std::array<Eigen::Vector3d, 2>, 2>;

/// ∫∫ |D(u,v)|² du dv over [0,1]² for the bilinear interpolant D of the corner
/// differences d: (1/9) Σ 2^-(|k−m|+|l−n|) ⟨d_kl, d_mn⟩ (the 16-term sum).
double bilinear_patch_energy(const PatchCorners& d);

/// ∫ |D(u)|² du over [0,1] for the linear interpolant of d0, d1: weights 1/3
/// for the same end, 1/6 for the other.
double linear_segment_energy(const Eigen::Vector3d& d0, const Eigen::Vector3d& d1);

/// Abscissae of the 2-point Gauss–Legendre rule on [0,1] (weights ½ each).
/// It integrates the squared (bi)linear interpolants above exactly, so each
/// coupling becomes a few weighted point pairs: 4 with weight ¼ for a patch,
/// 2 with weight ½ for an edge. The solver assembles from those points.
inline constexpr std::array<double, 2> kGauss2 = {0.21132486540518711775, 0.78867513459481288225};

}  // namespace cf::primo

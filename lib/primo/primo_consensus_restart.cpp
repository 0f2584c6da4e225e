// Rotation consensus restart: the harmonic rotation field over the units.

#include "primo/primo_solver_impl.h"

#include <Eigen/Geometry>
#include <algorithm>
#include "primo/horn_fit.h"
#include "primo/serial_openmp.h"
#include "util/check.h"

namespace cf::primo {

// Rotation mismatch (radians) between the faces of the couplings without a
// hinge angle: how far the state is from any smooth rotation field. mean:
// weighted by the couplings' weights; else the largest.
double PrimoSolver::Impl::rotation_mismatch(bool mean) const {
  double sum = 0, weight = 0, largest = 0;
  for (const Coupling& c : couplings) {
    if (c.hinge_angle != 0) continue;
    double w = 0;
    for (const double al : c.alpha) w += al;
    // Compare the faces' world rotations (unit motion after face pose), so
    // a posed crease pair that matches its neighbours counts as agreeing.
    const InteriorEdge& ie = topo.interior_edges[size_t(c.edge)];
    const Matrix3d Ra = motion[size_t(c.ua)].R * face_pose[size_t(ie.face_a)].R;
    const Matrix3d Rb = motion[size_t(c.ub)].R * face_pose[size_t(ie.face_b)].R;
    const double angle = Eigen::AngleAxisd(Ra * Rb.transpose()).angle();
    sum += w * angle;
    weight += w;
    largest = std::max(largest, angle);
  }
  if (!mean) return largest;
  return weight > 0 ? sum / weight : 0;
}

// Far from rest (a scrambled mesh, a handle turned a long way) the
// linearised step needs many iterations to undo large rotations. This
// restart replaces every free unit's rotation by the projection onto SO(3)
// of the smoothest field of 3×3 matrices (the weighted graph Laplacian's
// harmonic field with fixed units as boundary values, pulled by 1e-8
// toward the current rotations so it is defined with no fixed unit), then
// solves the translations exactly for those rotations (E is quadratic in
// them). The caller keeps the result only if the energy drops.
void PrimoSolver::Impl::consensus_restart(std::vector<RigidMotion>& out) {
  const int nu = num_units();
  if (!L_analysed) {
    std::vector<Eigen::Triplet<double>> trip;
    for (int u = 0; u < nu; ++u) trip.emplace_back(u, u, 1.0);
    for (const PairBlock& b : blocks) trip.emplace_back(b.q, b.p, 0.0);
    L.resize(nu, nu);
    L.setFromTriplets(trip.begin(), trip.end());
    L.makeCompressed();
    const auto offset_of = [&](int row, int col) {
      const int* inner = L.innerIndexPtr();
      const int* it = std::lower_bound(inner + L.outerIndexPtr()[col], inner + L.outerIndexPtr()[col + 1], row);
      CHECK(*it == row);
      return int(it - inner);
    };
    L_diag_offset.resize(size_t(nu));
    for (int u = 0; u < nu; ++u) L_diag_offset[size_t(u)] = offset_of(u, u);
    L_block_offset.resize(blocks.size());
    for (size_t bi = 0; bi < blocks.size(); ++bi) L_block_offset[bi] = offset_of(blocks[bi].q, blocks[bi].p);
    L_chol.analyzePattern(L);
    L_analysed = true;
  }
  constexpr double mu = 1e-8;
  std::vector<double> degree(size_t(nu), 0.0), pair_weight(blocks.size(), 0.0);
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    for (const int ci : blocks[bi].couplings)
      for (const double al : couplings[size_t(ci)].alpha) pair_weight[bi] += al;
    degree[size_t(blocks[bi].p)] += pair_weight[bi];
    degree[size_t(blocks[bi].q)] += pair_weight[bi];
  }
  double* val = L.valuePtr();
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nu, 9);
  for (int u = 0; u < nu; ++u) {
    const bool fixed = units[size_t(u)].fixed || degree[size_t(u)] == 0;
    val[L_diag_offset[size_t(u)]] = fixed ? 1.0 : degree[size_t(u)] * (1 + mu);
    const Matrix3d& R = motion[size_t(u)].R;
    const Eigen::Map<const Eigen::Matrix<double, 1, 9>> r(R.data());
    rhs.row(u) = (fixed ? 1.0 : mu * degree[size_t(u)]) * r;
  }
  const auto is_held = [&](int u) { return units[size_t(u)].fixed || degree[size_t(u)] == 0; };
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    const PairBlock& b = blocks[bi];
    const bool hp = is_held(b.p), hq = is_held(b.q);
    val[L_block_offset[bi]] = (hp || hq) ? 0.0 : -pair_weight[bi];
    // Boundary values move to the right-hand side.
    if (hp && !hq) rhs.row(b.q) += pair_weight[bi] * rhs.row(b.p);
    if (hq && !hp) rhs.row(b.p) += pair_weight[bi] * rhs.row(b.q);
  }
  {
    const SerialOpenMp serial;
    L_chol.factorize(L);
  }
  if (L_chol.info() != Eigen::Success) {
    out = motion;
    return;
  }
  const Eigen::MatrixXd X = L_chol.solve(rhs);
  out = motion;
  for (int u = 0; u < nu; ++u) {
    if (is_held(u)) continue;
    const Eigen::Matrix<double, 1, 9> xu = X.row(u);
    const Matrix3d Xm = Eigen::Map<const Matrix3d>(xu.data());
    out[size_t(u)].R = horn_rotation(Xm.transpose());  // nearest rotation: max tr(Rᵀ X)
    // Keep the unit's centroid while its rotation changes.
    out[size_t(u)].t = world_centroid(u) - out[size_t(u)].R * units[size_t(u)].c_local;
  }
  // Translations: minimise E over them exactly for the new rotations.
  Eigen::MatrixXd trhs = Eigen::MatrixXd::Zero(nu, 3);
  for (int u = 0; u < nu; ++u)
    trhs.row(u) = (is_held(u) ? 1.0 : mu * degree[size_t(u)]) * out[size_t(u)].t.transpose();
  for (const Coupling& c : couplings) {
    Vector3d e = Vector3d::Zero();  // Σ α (R_a p − R_b q)
    for (int q = 0; q < kPoints; ++q)
      e += c.alpha[size_t(q)] * (out[size_t(c.ua)].R * c.pa[size_t(q)] - out[size_t(c.ub)].R * c.pb[size_t(q)]);
    if (!is_held(c.ua)) trhs.row(c.ua) -= e.transpose();
    if (!is_held(c.ub)) trhs.row(c.ub) += e.transpose();
  }
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    const PairBlock& b = blocks[bi];
    const bool hp = is_held(b.p), hq = is_held(b.q);
    if (hp && !hq) trhs.row(b.q) += pair_weight[bi] * out[size_t(b.p)].t.transpose();
    if (hq && !hp) trhs.row(b.p) += pair_weight[bi] * out[size_t(b.q)].t.transpose();
  }
  const Eigen::MatrixXd T = L_chol.solve(trhs);
  for (int u = 0; u < nu; ++u)
    if (!is_held(u)) out[size_t(u)].t = T.row(u).transpose();
}

}  // namespace cf::primo

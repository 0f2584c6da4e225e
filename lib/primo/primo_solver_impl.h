#pragma once
// Private to lib/primo: the state behind PrimoSolver and the pieces of one
// solve, each defined in the file named for it (primo_rest_geometry,
// primo_system, primo_local_steps, primo_consensus_restart, primo_setup,
// primo_solve). Not included outside lib/primo.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <Eigen/CholmodSupport>
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "primo/anderson_history.h"
#include "primo/exact_skip.h"
#include "primo/mesh_topology.h"
#include "primo/primo_solver.h"
#include "primo/rigid_motion.h"
#include "primo/secant_history.h"

namespace cf::primo {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Block6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using SparseLower = Eigen::SparseMatrix<double>;

inline Matrix3d cross_matrix(const Vector3d& a) {
  Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

// Re-expresses per-unit twists (ω, v, 6 per unit) taken at centroids `from`
// at centroids `to`: the same rigid velocity field has v + ω × (to − from)
// there (quasi_newton's secant steps, anderson's columns).
inline void move_twists(Eigen::VectorXd& x, const std::vector<Vector3d>& from, const std::vector<Vector3d>& to) {
  for (size_t k = 0; k < to.size(); ++k) {
    const Vector3d w = x.segment<3>(6 * static_cast<Eigen::Index>(k));
    x.segment<3>(6 * static_cast<Eigen::Index>(k) + 3) += w.cross(to[k] - from[k]);
  }
}

// Points per coupling: 4 Gauss points of the side patch (face term), then 2
// of the mid-surface edge (edge term). With weights ¼ and ½ they integrate
// the closed forms of bilinear_energy.h exactly.
constexpr int kPoints = 6;

// One interior edge between faces of different units.
struct Coupling {
  int ua = -1, ub = -1;  // units of face_a, face_b
  int edge = -1;         // index into MeshTopology::interior_edges
  double w = 0;          // rest |e|² / (A_a + A_b)
  double hinge_angle = 0, hinge_weight = 1;
  std::array<Vector3d, kPoints> pa, pb;  // points in the unit frames (face pose applied)
  std::array<double, kPoints> alpha{};   // weight of each point pair (all factors)
};

// What one coupling contributes to the system at the current state, written
// to its own slot so assembly is the same whatever the thread count.
struct CouplingTerms {
  double S0 = 0;
  Vector3d sa, sb;      // Σ α a, Σ α b (a, b: points relative to the unit centroids)
  Matrix3d Ma, Mb, C;   // Σ α a aᵀ, Σ α b bᵀ, Σ α a bᵀ
  Vector3d ga, gb, gt;  // Σ α a×d, Σ α b×d, Σ α d (d = X − Y)
  Matrix3d Da, Db;      // Σ α d aᵀ, Σ α d bᵀ: the residuals' rotational curvature
};

struct Unit {
  std::vector<int> faces;
  Vector3d c_local = Vector3d::Zero();    // weighted centroid of the prism points, unit frame
  Matrix3d cov_local = Matrix3d::Zero();  // Σ w (x−c)(x−c)ᵀ about it
  bool fixed = false;
};

// Off-diagonal 6×6 block of the lower triangle: rows of unit q, columns of unit p, p < q.
struct PairBlock {
  int p = -1, q = -1;
  std::vector<int> couplings;
  std::array<int, 6> offset{};  // value-array offset of (row 6q, col 6p + j)
};

struct PrimoSolver::Impl {
  PrimoOptions opt;
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  MeshTopology topo;
  double h = 0;
  double energy_floor = 0;
  std::vector<int> face_unit;
  std::vector<Unit> units;
  std::vector<RigidMotion> face_pose, motion;
  std::vector<Coupling> couplings;
  std::vector<int> coupling_of_edge;                             // per interior edge, -1 inside a unit
  std::vector<std::vector<int>> edges_of_face;                   // interior edges around each face
  std::vector<std::vector<std::pair<int, int>>> unit_couplings;  // (coupling, side 0 = a, 1 = b)
  std::vector<PairBlock> blocks;
  std::vector<std::array<int, 6>> diag_offset;  // per unit: offset of (6u+j, 6u+j)
  std::vector<std::vector<int>> colours;        // units by greedy colour of the coupling graph

  SparseLower A;  // lower triangle of the damped system, fixed pattern
  Eigen::CholmodSupernodalLLT<SparseLower, Eigen::Lower> chol;
  bool factor_valid = false;
  bool analysed = false;  // symbolic analysis of A's pattern done (on first factorisation)

  // Scratch, sized once.
  std::vector<CouplingTerms> terms;
  std::vector<Block6> diag;
  std::vector<Block6> negative;  // per unit: the curvature the clamp dropped (PSD), clamped systems only
  Eigen::VectorXd negative_dir;  // last negative-curvature direction, warm start of the next search
  std::vector<Vector3d> centroid;
  Eigen::VectorXd g;
  std::vector<double> e_face, e_edge;

  std::unique_ptr<tbb::task_arena> arena;

  // Step-control state carried across solve() calls (see solve()).
  struct RunState {
    bool need_refactor = false;                                       // the lagged factor proved stale
    double prev_decrement = std::numeric_limits<double>::infinity();  // last Newton decrement −gᵀu
    double fresh_gain = 0;  // relative energy decrease of the last freshly factored step (lag_min_gain)
    int iterations = 0;     // accepted iterations since the change (lag_min_gain)
    // Gauss–Newton until a fresh step overshoots (needs a halving): then the
    // residuals' curvature matters (a stressed equilibrium) and stays on.
    bool curvature = false;
    // The last accepted global step was a full one that turned no unit by
    // more than local_sweep_angle: close enough for the exact Hessian.
    bool near = false;
    bool far = true;  // run local sweeps before the next global step
    // exact_hessian: when to skip the exact Hessian (exact_skip.h).
    ExactSkip exact_skip;
    // quasi_newton: the secant pairs, the last accepted step (twists at the
    // centroids it started from) with the gradient and centroids there, and
    // the iterations taken on the current factor.
    SecantHistory secants;
    bool step_pending = false;
    Eigen::VectorXd step, step_g;
    std::vector<Vector3d> step_centroid;
    int lag_count = 0;
    bool factor_clamped = false;  // the factor at hand is of clamped curvature
    // anderson: the column pairs, and the last iterate's Newton direction and
    // the step taken from it (twists at that iterate's centroids).
    AndersonHistory anderson;
    bool anderson_pending = false;
    Eigen::VectorXd anderson_f, anderson_dx;
    std::vector<Vector3d> anderson_centroid;
  } run;
  // The caller changed the problem (poses, hinges, motions, fixed units):
  // start step control afresh; the factor stays usable as a lagged one.
  void problem_changed() {
    const bool stale = run.need_refactor;
    run = RunState{};
    run.need_refactor = stale;
    run.secants = SecantHistory(opt.quasi_newton);
    run.anderson = AndersonHistory(opt.anderson);
  }
  // quasi_newton: the secant pair of the last accepted step, from the
  // gradient just assembled at its end (primo_quasi_newton.cpp).
  void add_secant_pair();
  void record_step(const Eigen::VectorXd& u, double lambda);
  // quasi_newton: drop the secant pairs and the step not yet paired.
  void forget_secants() {
    run.secants.clear();
    run.step_pending = false;
  }

  // Rotation consensus restart: a scalar weighted graph Laplacian over the
  // units, lower triangle, pattern and symbolic analysis built on first use.
  SparseLower L;
  Eigen::CholmodSupernodalLLT<SparseLower, Eigen::Lower> L_chol;
  std::vector<int> L_diag_offset, L_block_offset;
  bool L_analysed = false;

  template <typename Fn>
  void parallel(int n, const Fn& fn) const {
    if (opt.threads <= 1 || n < 256) {
      for (int i = 0; i < n; ++i) fn(i);
      return;
    }
    arena->execute([&] {
      tbb::parallel_for(tbb::blocked_range<int>(0, n, 64), [&](const tbb::blocked_range<int>& r) {
        for (int i = r.begin(); i < r.end(); ++i) fn(i);
      });
    });
  }

  int num_units() const { return int(units.size()); }
  Vector3d world_centroid(int u) const { return motion[size_t(u)].apply(units[size_t(u)].c_local); }

  // primo_rest_geometry.cpp: points and moments in the unit frames.
  void build_coupling_points(Coupling& c) const;
  void build_unit_moments(Unit& u) const;

  // primo_system.cpp: energy, gradient and the damped system.
  void coupling_energy(int ci, const std::vector<RigidMotion>& mo, double& ef, double& ee) const;
  PrimoEnergy energy_of(const std::vector<RigidMotion>& mo);
  void compute_terms();
  enum class Curvature { none, exact, clamped };
  void unit_block(int u, Block6& H, Vector6& gu, Curvature curvature = Curvature::none,
                  Block6* dropped = nullptr) const;
  Block6 pair_block(const PairBlock& b) const;
  void assemble(bool with_matrix, double damping, Curvature curvature);

  // primo_local_steps.cpp: rigid projection of a global step, local fits.
  void project(const Eigen::VectorXd& u, double lambda, std::vector<RigidMotion>& out) const;
  RigidMotion local_fit(int k, const std::vector<RigidMotion>& mo) const;
  void local_sweep(std::vector<RigidMotion>& mo) const;

  // primo_consensus_restart.cpp.
  double rotation_mismatch(bool mean) const;
  void consensus_restart(std::vector<RigidMotion>& out);

  // primo_setup.cpp.
  void build_pattern();
  void analyse();

  // primo_solve.cpp: the stages of one solve() iteration.
  void try_restart(double& E, SolveStats& st, std::vector<RigidMotion>& trial);
  void local_sweeps(int it, bool first, double& E, IterationStats& is, std::vector<RigidMotion>& trial);
  bool global_step(int it, double E, IterationStats& is, SolveStats& st, std::vector<RigidMotion>& trial,
                   std::vector<RigidMotion>& trial2, double& E1, double& predicted);
  bool negative_curvature_step(const Eigen::VectorXd& u, double lambda, IterationStats& is,
                               std::vector<RigidMotion>& trial, std::vector<RigidMotion>& trial2, double& E1);
  // primo_anderson.cpp: the accelerated step after an accepted one.
  void anderson_step(const Eigen::VectorXd& u, double lambda, bool moved_off, IterationStats& is,
                     std::vector<RigidMotion>& trial, std::vector<RigidMotion>& trial2, double& E1);
  // primo_corrected_step.cpp: one step on the factor at hand from the state
  // `at` with the gradient there (into out; motion, centroids and gradient
  // left as they were), and the accepted step corrected by it; returns
  // whether the correction was kept.
  void relaxed_step(std::vector<RigidMotion>& at, std::vector<RigidMotion>& out);
  bool corrected_step(const Eigen::VectorXd& u, double lambda, IterationStats& is, std::vector<RigidMotion>& trial,
                      std::vector<RigidMotion>& trial2, double& E1);
  // primo_truncated_newton.cpp: the step on the clamped factor at hand, as
  // a truncated Newton step on the exact Hessian.
  Eigen::VectorXd truncated_newton_direction(IterationStats& is);
  bool step_control(double E_before, double E_after, double predicted, const IterationStats& is);
};

}  // namespace cf::primo

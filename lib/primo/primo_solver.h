#pragma once
// PriMo (Botsch et al. 2006): rigid prisms, one per triangle or rigid unit,
// coupled across shared edges; solve() moves them to a minimum of the
// coupling energy. Built once per mesh, then stepped: callers change
// handles, fixed units, face poses and hinges between solve() calls and
// every solve starts from the last state. How a solve works:
// primo_solve.cpp and lib/primo/README.md "Solving a step".

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "primo/rigid_motion.h"

namespace cf::primo {

struct PrimoOptions {
  /// Prism half-height h in mesh units (corners at ±h along vertex normals); <= 0: half the mean
  /// edge length.
  double prism_half_height = 0;
  /// Weight of the face (side patch) term: bending, and all terms in plain PriMo.
  double face_weight = 1;
  /// Weight of the mid-surface edge (stretch) term; 0 in plain PriMo, large for curved folding.
  double edge_weight = 0;
  /// Newton-type iterations per solve() at most; a kept consensus restart counts as the first.
  int max_iterations = 50;
  /// Relative energy decrease below which solve() stops; also sets the floor (tolerance·ℓ/10)²·Σw.
  double tolerance = 1e-9;
  /// Threads for assembly and projection; results are identical for any count.
  int threads = 1;
  /// Relative Levenberg–Marquardt damping of the system's diagonal (dimensionless); raised by the
  /// solver only when a factorisation fails.
  double damping = 1e-12;
  /// Step halvings tried before an iteration gives up.
  int max_halvings = 20;
  /// Doublings of λ tried after a full step lowered the energy.
  int max_expansions = 2;
  /// Try the last numeric factor before refactoring (lagged factorisation); false: refactor every
  /// iteration.
  bool reuse_factorization = true;
  /// > 0: keep a lagged factor while its steps gain this fraction of the last fresh step's
  /// decrease.
  double lag_min_gain = 0;
  /// Gauss–Seidel local shape-matching sweeps at most before a global step while far from rest.
  int local_sweeps = 4;
  /// Radians: mean rotation mismatch (or last step's largest rotation) that counts as far from
  /// rest.
  double local_sweep_angle = 0.1;
  /// Exact Newton near a minimum (the residuals' curvature along rigid motions added to each unit's
  /// block); Gauss–Newton, then clamped curvature, farther away. false: Gauss–Newton.
  bool second_order = true;
  /// Exact Newton from the first iteration on: the exact Hessian at every fresh factorisation, each
  /// unit's curvature clamped for an iteration whose exact factorisation meets a non-positive pivot.
  /// false: Gauss–Newton until a step overshoots, the exact Hessian only near a minimum.
  bool exact_hessian = false;
  /// Radians: largest rotation mismatch of coupled units that triggers the consensus restart; <= 0:
  /// never. A kept restart is reported and counted as the solve's first iteration.
  double restart_angle = 1.0;
  /// After a step on clamped curvature, also move along the exact Hessian's most negative
  /// curvature direction (found by power iteration on the clamped factor), as far as the energy
  /// keeps dropping: a saddle is left in one iteration instead of at a geometric rate.
  bool negative_curvature = true;
  /// > 0: quasi-Newton steps on a kept factor. The last fresh factor is the initial inverse Hessian
  /// of an L-BFGS update from the last quasi_newton steps' secant pairs (secant_history.h), kept for
  /// up to quasi_newton_lag iterations while its steps need at most one halving. 0: off.
  int quasi_newton = 0;
  /// Iterations at most on one factor under quasi_newton (then a fresh factorisation).
  int quasi_newton_lag = 8;
  /// > 0: Anderson acceleration (type II) of the Newton iteration with this many past steps
  /// (anderson_history.h): after each accepted step the mixed step of the last steps and their
  /// Newton directions is tried too and kept if it lowers the energy further; else the history
  /// restarts. 0: off.
  int anderson = 0;
  /// > 0: a step on clamped curvature is a truncated Newton step on the exact Hessian instead
  /// (truncated_newton.h): conjugate gradients preconditioned by the clamped factor, at most this
  /// many iterations (one solve with the factor each, no factorisation), stopped on negative
  /// curvature or at a residual of truncated_newton_forcing of the start's. 0: the clamped step.
  int truncated_newton = 0;
  /// Relative residual (in the clamped factor's inverse norm) that ends the truncated Newton step.
  double truncated_newton_forcing = 0.1;
  /// > 0: after an accepted step λu, also try it corrected by one step on the same factor with the
  /// gradient at its end (a second-order correction: an assembly and a solve, no factorisation),
  /// at λ, 2λ, … (this many tries at most) while the corrected energy keeps dropping; the lowest
  /// corrected state is kept if it ends below the plain step. 0: off.
  int corrected_steps = 0;
};

/// Figures of one Newton-type iteration.
struct IterationStats {
  int iteration = 0;
  bool restart = false;          ///< the rotation consensus restart, not a Newton step (see restart_angle)
  double energy = 0;             ///< after the iteration
  double lambda = 0;             ///< accepted step size (0 when no step was accepted)
  int halvings = 0;              ///< times λ was halved before the energy dropped
  bool refactored = false;       ///< a numeric factorisation was done this iteration
  int indefinite = 0;            ///< exact-Hessian factorisations that met a non-positive pivot
  int curvature = 0;             ///< system of the accepted step: 0 Gauss–Newton, 1 exact, 2 clamped curvature
  double decrement = 0;          ///< Newton decrement −gᵀu of the step's model
  double negative_step = 0;      ///< length τ of the accepted move along negative curvature (0: none)
  double negative_ratio = 0;     ///< vᵀNv / vᵀMv of that direction (> 1: negative curvature)
  bool lagged_rejected = false;  ///< a step with the lagged factor was tried first and rejected
  int secant_pairs = 0;          ///< quasi_newton: secant pairs that corrected the step (0: a plain factor step)
  int anderson_columns = 0;      ///< anderson: past steps mixed into the kept accelerated step (0: none kept)
  int cg_iterations = 0;         ///< truncated_newton: conjugate-gradient iterations of the step (0: none run)
  int cg_stop = -1;              ///< truncated_newton: why they stopped, 0 residual, 1 negative curvature, 2 cap
  double cg_gain = 0;            ///< truncated_newton: exact model's decrease at the step over the first iterate's
  double corrected_lambda = 0;   ///< corrected_steps: λ of the kept corrected step (0: none kept)
  int local_sweeps = 0;          ///< local shape-matching sweeps kept before the global step
  double max_rotation = 0;       ///< radians: largest unit rotation of the accepted global step
  double local_s = 0;            ///< seconds in local sweeps
  double assembly_s = 0, factorization_s = 0, solve_s = 0, projection_s = 0;
};

struct SolveStats {
  std::vector<IterationStats> iterations;
  double energy_start = 0, energy_end = 0;
  int factorizations = 0;  ///< numeric factorisations in this solve()
  bool converged = false;  ///< stopped on the tolerance, the floor or a stalled step (not on the cap)
  bool restarted = false;  ///< the rotation consensus restart was kept (see restart_angle)
  double restart_s = 0;    ///< seconds in the restart
};

/// Energy split by term, each already multiplied by its weight.
struct PrimoEnergy {
  double face = 0, edge = 0;
  double total() const { return face + edge; }
};

class PrimoSolver {
 public:
  /// V: #V by 3 rest positions; F: #F by 3 CCW triangles of an edge-manifold
  /// mesh (boundaries allowed). face_unit: #F ids in [0, U) grouping faces
  /// into rigid units that move as one body (each unit edge-connected), or
  /// empty for one unit per face. Throws cf::Error for degenerate faces,
  /// non-manifold edges or bad unit ids.
  PrimoSolver(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const PrimoOptions& options = {},
              const Eigen::VectorXi& face_unit = {});
  ~PrimoSolver();
  PrimoSolver(PrimoSolver&&) noexcept;
  PrimoSolver& operator=(PrimoSolver&&) noexcept;

  int num_faces() const;
  int num_units() const;
  int unit_of_face(int face) const;
  const PrimoOptions& options() const;

  /// A fixed unit keeps its motion through solve() (a constant on the right-hand side).
  void set_fixed(int unit, bool fixed);
  bool is_fixed(int unit) const;
  /// Sets a unit's motion relative to the rest state (place a handle, scramble).
  void set_motion(int unit, const RigidMotion& motion);
  const RigidMotion& motion(int unit) const;
  /// Pose of a face inside its unit: the face's rest prism is moved by `pose`,
  /// then by its unit's motion. Identity by default. Curved folding folds a
  /// face pair about its crease this way.
  void set_face_pose(int face, const RigidMotion& pose);
  /// Rest dihedral of the face term across the interior edge shared by faces
  /// a and b when they lie in different units (a soft hinge): the prism
  /// corners on that edge are offset along normals turned by ∓angle/2, so the
  /// term vanishes when b is folded by angle_rad about the edge (positive:
  /// toward a's normal, FOLD's valley). weight multiplies the term on that edge.
  void set_hinge(int face_a, int face_b, double angle_rad, double weight = 1);

  /// Forgets the numeric factor, so the next solve() starts with a fresh
  /// one: its result then depends only on the current motions, poses and
  /// hinges (what a caller can store to continue exactly later).
  void drop_factorization();

  /// Newton-type iterations from the current state. Throws cf::Error when an
  /// energy or step becomes non-finite (the state is left as before that step).
  SolveStats solve();

  PrimoEnergy energy() const;
  /// #V by 3: per vertex, the average of the transformed mid-surface corners
  /// of the prisms around it.
  Eigen::MatrixX3d vertices() const;
  /// #F by 3 by 3 flattened: world positions of each face's mid-surface
  /// corners, row f*3+k is corner k of face f (the face's own copy).
  Eigen::MatrixX3d face_corners() const;
  /// Prism half-height in use.
  double prism_half_height() const;

  /// The quadratic model of the energy at the current state in the
  /// velocities u (6 per unit, (ω, v), unit k at rows 6k..6k+5; ω about the
  /// unit's centroid). rigid = false: exact for linear corner motion,
  /// E(x + J u) = E + 2 gᵀu + uᵀ H u (Gauss–Newton). rigid = true: H also
  /// holds the second-order terms of rigid motions (the screw motion
  /// RigidMotion::twist(centroid, ω, v), the path a step takes), the
  /// second-order Taylor model of E along them. H: full symmetric 6U by 6U, no damping, fixed units not
  /// eliminated. For tests and diagnostics.
  void quadratic_model(Eigen::SparseMatrix<double>& H, Eigen::VectorXd& g, bool rigid = false) const;
  /// Energy after moving every prism corner linearly, x + J(x) u (no
  /// projection to rigid motions); u as in quadratic_model(). For tests.
  double linearized_energy(const Eigen::VectorXd& u) const;
  /// Centroid about which a unit's motion is linearised (world, current state).
  Eigen::Vector3d unit_centroid(int unit) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m;
};

}  // namespace cf::primo

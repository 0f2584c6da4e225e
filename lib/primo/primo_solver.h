#pragma once
// PriMo (Botsch et al. 2006): every triangle carries a prism that moves only
// rigidly; neighbouring prisms are coupled by the integrated squared distance
// of their shared side faces (the face term) and, for curved folding, of their
// mid-surface copies of the shared edge (the edge, or stretch, term). A
// global Newton-type step solves one sparse SPD system for all prism
// velocities, then projects each prism back to a rigid motion (Horn).
//
// Built once per mesh (the sparsity pattern and its symbolic analysis are
// fixed), then stepped: callers change handles, fixed units and face poses
// between solve() calls and every solve starts from the last state.
//
// One iteration of solve(): (while far from rest) Gauss–Seidel local shape
// matching sweeps; assemble the 6×6-block system straight into its fixed CSC
// value slots (fixed units become identity rows, so the pattern never
// changes); factor it with CHOLMOD (or reuse the last factor, see
// reuse_factorization); solve; project every unit to a rigid motion with
// Horn's quaternion fit; accept λ = 1 if the energy drops, else halve λ (or
// double it while a full step keeps lowering it). A solve whose units
// disagree wildly (a scrambled mesh) starts with a rotation consensus
// restart (restart_angle). Everything is deterministic for any thread count.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "primo/rigid_motion.h"

namespace cf::primo {

struct PrimoOptions {
  /// Prism half-height h in mesh units (corners at ±h along vertex normals);
  /// <= 0 picks half the mean edge length.
  double prism_half_height = 0;
  /// Weight of the face (side patch) term: bending, and all terms in plain PriMo.
  double face_weight = 1;
  /// Weight of the mid-surface edge (stretch) term; 0 in plain PriMo, much
  /// larger than face_weight for curved folding.
  double edge_weight = 0;
  /// Newton-type iterations per solve() at most.
  int max_iterations = 50;
  /// solve() stops when the relative energy decrease of an accepted step is
  /// below this, or the energy is below the floor (tolerance·ℓ/10)² · Σ w_ij
  /// (term weights included; ℓ the mean rest edge length): the energy of a
  /// corner mismatch of tolerance·ℓ/10 on every coupling, i.e. at rest.
  double tolerance = 1e-9;
  /// Threads for assembly and projection; results are identical for any count.
  int threads = 1;
  /// Levenberg–Marquardt-style damping, relative: every diagonal entry H_kk of
  /// the system becomes H_kk + damping·(H_kk + mean H_kk of its kind, rotation
  /// or translation). Keeps the system SPD when no unit is fixed (the six
  /// global rigid motions are a null space) or a unit is held by too few
  /// terms; steps are still accepted only if the energy drops.
  double damping = 1e-8;
  /// Step halvings tried before an iteration gives up (then solve() stops:
  /// converged to rounding, or stuck).
  int max_halvings = 20;
  /// After a full step (λ = 1) lowered the energy, λ doubles up to this many
  /// times while the energy keeps dropping (cheap: no new factorisation).
  int max_expansions = 2;
  /// Lagged factorisation: after an accepted step the next iteration (and the
  /// first of the next solve()) first tries the last numeric factor with a
  /// freshly assembled gradient. It refactors when the lagged step's Newton
  /// decrement (−gᵀu) is more than half the previous iteration's (convergence
  /// slowed), when the step fails to lower the energy within two halvings,
  /// or after a step that needed a halving or achieved less than half the
  /// decrease its model predicted. false: refactor every iteration.
  bool reuse_factorization = true;
  /// > 0 replaces the Newton-decrement rule above for a problem that
  /// converges linearly (a soft sheet held by a stiff stretch term, where a
  /// fresh factor gains little more per iteration than a lagged one): the
  /// lagged factor is kept while each lagged step lowers the energy by at
  /// least this fraction of the relative decrease the last freshly factored
  /// step achieved (not counting the first iteration after a change, which
  /// removes the change itself); a step that falls short makes the next one
  /// refactor. Where iterations converge quadratically (plain PriMo) it costs
  /// more factorisations than refactoring every iteration; leave it 0 there.
  double lag_min_gain = 0;
  /// Local shape matching: up to this many Gauss–Seidel sweeps, each unit
  /// rigidly fitted (Horn) to its neighbours' matching points, before a
  /// global step while the state is far from rest (at the first iteration
  /// after a change, the faces of neighbouring units disagree in rotation by
  /// more than local_sweep_angle on average; later, the last global step
  /// turned some unit by more than that). They take large rotations the
  /// linearised global step can only take in small pieces. A sweep is kept
  /// only if the energy drops.
  int local_sweeps = 4;
  /// Radians; see local_sweeps.
  double local_sweep_angle = 0.1;
  /// Newton rather than Gauss–Newton once a fresh Gauss–Newton step of this
  /// solve() overshot (needed a halving): from then on each unit's rotation
  /// block also gets the curvature its residuals give along rigid motions
  /// (second-order terms of the rotation, quadratic_model(rigid = true)), its
  /// negative eigenvalues dropped so the system stays SPD. Near a stressed
  /// equilibrium (a bent bar) that is what makes full steps succeed; where
  /// the residuals vanish at the solution (a rigid fold) Gauss–Newton is
  /// already quadratic and stays in use.
  bool second_order = true;
  /// Rotation consensus restart at the start of solve() when the mean
  /// rotation mismatch across couplings (without hinge angles) exceeds this
  /// (radians): every free unit takes the nearest rotation of the harmonic
  /// field of rotation matrices (fixed units as boundary values; with none,
  /// their common mean), translations are solved exactly, and the result is
  /// kept if the energy drops. Recovers scrambled meshes; <= 0 disables.
  double restart_angle = 1.0;
};

/// Figures of one Newton-type iteration.
struct IterationStats {
  int iteration = 0;
  double energy = 0;   ///< after the iteration
  double lambda = 0;   ///< accepted step size (0 when no step was accepted)
  int halvings = 0;    ///< times λ was halved before the energy dropped
  bool refactored = false;  ///< a numeric factorisation was done this iteration
  bool lagged_rejected = false;  ///< a step with the lagged factor was tried first and rejected
  int local_sweeps = 0;          ///< local shape-matching sweeps kept before the global step
  double max_rotation = 0;       ///< radians: largest unit rotation of the accepted global step
  double local_s = 0;            ///< seconds in local sweeps
  double assembly_s = 0, factorization_s = 0, solve_s = 0, projection_s = 0;
};

struct SolveStats {
  std::vector<IterationStats> iterations;
  double energy_start = 0, energy_end = 0;
  int factorizations = 0;   ///< numeric factorisations in this solve()
  bool converged = false;   ///< stopped on the tolerance, the floor or a stalled step (not on the cap)
  bool restarted = false;   ///< the rotation consensus restart was kept (see restart_angle)
  double restart_s = 0;     ///< seconds in the restart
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
  /// holds the second-order terms of rigid motions (rotation by |ω| about ω
  /// through the centroid, then v), the second-order Taylor model of E along
  /// them. H: full symmetric 6U by 6U, no damping, fixed units not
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

// PrimoSolver's public interface: the state a caller sets between solves
// and what it reads back. The solve itself is in primo_solve.cpp.

#include "primo/primo_solver.h"

#include <cmath>
#include <string>
#include <vector>

#include "primo/primo_solver_impl.h"
#include "util/check.h"
#include "util/error.h"

namespace cf::primo {

PrimoSolver::~PrimoSolver() = default;
PrimoSolver::PrimoSolver(PrimoSolver&&) noexcept = default;
PrimoSolver& PrimoSolver::operator=(PrimoSolver&&) noexcept = default;

int PrimoSolver::num_faces() const { return int(m->F.rows()); }
int PrimoSolver::num_units() const { return m->num_units(); }
int PrimoSolver::unit_of_face(int face) const {
  CHECK(face >= 0 && face < num_faces());
  return m->face_unit[size_t(face)];
}
const PrimoOptions& PrimoSolver::options() const { return m->opt; }
double PrimoSolver::prism_half_height() const { return m->h; }

void PrimoSolver::drop_factorization() {
  m->factor_valid = false;
  m->run.need_refactor = false;
  m->forget_secants();
}

void PrimoSolver::set_fixed(int unit, bool fixed) {
  CHECK(unit >= 0 && unit < num_units());
  if (m->units[size_t(unit)].fixed == fixed) return;
  m->units[size_t(unit)].fixed = fixed;
  m->factor_valid = false;  // the factor's identity rows are the old fixed set
  m->problem_changed();
}
bool PrimoSolver::is_fixed(int unit) const {
  CHECK(unit >= 0 && unit < num_units());
  return m->units[size_t(unit)].fixed;
}
void PrimoSolver::set_motion(int unit, const RigidMotion& motion) {
  CHECK(unit >= 0 && unit < num_units());
  m->motion[size_t(unit)] = motion;
  m->problem_changed();
}
const RigidMotion& PrimoSolver::motion(int unit) const {
  CHECK(unit >= 0 && unit < num_units());
  return m->motion[size_t(unit)];
}

void PrimoSolver::set_face_pose(int face, const RigidMotion& pose) {
  CHECK(face >= 0 && face < num_faces());
  Impl& s = *m;
  s.face_pose[size_t(face)] = pose;
  for (const int ei : s.edges_of_face[size_t(face)]) {
    const int ci = s.coupling_of_edge[size_t(ei)];
    if (ci >= 0) s.build_coupling_points(s.couplings[size_t(ci)]);
  }
  s.build_unit_moments(s.units[size_t(s.face_unit[size_t(face)])]);
  s.problem_changed();
}

void PrimoSolver::set_hinge(int face_a, int face_b, double angle_rad, double weight) {
  CHECK(face_a >= 0 && face_a < num_faces());
  CHECK(face_b >= 0 && face_b < num_faces());
  Impl& s = *m;
  if (!std::isfinite(angle_rad) || !(weight >= 0))
    throw Error("", "hinge needs a finite angle and a non-negative weight",
                "faces " + std::to_string(face_a) + ", " + std::to_string(face_b));
  for (const int ei : s.edges_of_face[size_t(face_a)]) {
    const InteriorEdge& e = s.topo.interior_edges[size_t(ei)];
    if (!((e.face_a == face_a && e.face_b == face_b) || (e.face_a == face_b && e.face_b == face_a))) continue;
    const int ci = s.coupling_of_edge[size_t(ei)];
    if (ci < 0)
      throw Error("", "hinge between faces of the same rigid unit",
                  "faces " + std::to_string(face_a) + ", " + std::to_string(face_b));
    Coupling& c = s.couplings[size_t(ci)];
    // The angle is stored in the edge's own orientation (face_a of the edge
    // turns by −θ/2); the fold sign does not depend on which face is called a.
    c.hinge_angle = angle_rad;
    c.hinge_weight = weight;
    s.build_coupling_points(c);
    s.problem_changed();
    return;
  }
  throw Error("", "hinge faces share no interior edge",
              "faces " + std::to_string(face_a) + ", " + std::to_string(face_b));
}

PrimoEnergy PrimoSolver::energy() const {
  PrimoEnergy e;
  for (int ci = 0; ci < int(m->couplings.size()); ++ci) {
    double ef, ee;
    m->coupling_energy(ci, m->motion, ef, ee);
    e.face += ef;
    e.edge += ee;
  }
  return e;
}

Eigen::MatrixX3d PrimoSolver::vertices() const {
  const Impl& s = *m;
  Eigen::MatrixX3d out = Eigen::MatrixX3d::Zero(s.V.rows(), 3);
  Eigen::VectorXi count = Eigen::VectorXi::Zero(s.V.rows());
  for (int f = 0; f < s.F.rows(); ++f) {
    const RigidMotion& mo = s.motion[size_t(s.face_unit[size_t(f)])];
    const RigidMotion& pose = s.face_pose[size_t(f)];
    for (int k = 0; k < 3; ++k) {
      const int v = s.F(f, k);
      out.row(v) += mo.apply(pose.apply(s.V.row(v).transpose())).transpose();
      ++count(v);
    }
  }
  for (int v = 0; v < s.V.rows(); ++v) {
    if (count(v) > 0)
      out.row(v) /= double(count(v));
    else
      out.row(v) = s.V.row(v);  // isolated vertex: carries no prism
  }
  return out;
}

Eigen::MatrixX3d PrimoSolver::face_corners() const {
  const Impl& s = *m;
  Eigen::MatrixX3d out(3 * s.F.rows(), 3);
  for (int f = 0; f < s.F.rows(); ++f) {
    const RigidMotion& mo = s.motion[size_t(s.face_unit[size_t(f)])];
    const RigidMotion& pose = s.face_pose[size_t(f)];
    for (int k = 0; k < 3; ++k)
      out.row(3 * f + k) = mo.apply(pose.apply(s.V.row(s.F(f, k)).transpose())).transpose();
  }
  return out;
}

void PrimoSolver::quadratic_model(Eigen::SparseMatrix<double>& H, Eigen::VectorXd& g, bool rigid) const {
  Impl& s = *m;
  s.compute_terms();
  const int nu = s.num_units();
  g.resize(6 * nu);
  std::vector<Eigen::Triplet<double>> trip;
  for (int u = 0; u < nu; ++u) {
    Block6 D;
    Vector6 gu;
    s.unit_block(u, D, gu, rigid ? Impl::Curvature::exact : Impl::Curvature::none);
    g.segment<6>(6 * u) = gu;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) trip.emplace_back(6 * u + i, 6 * u + j, D(i, j));
  }
  for (const PairBlock& b : s.blocks) {
    const Block6 B = s.pair_block(b);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        trip.emplace_back(6 * b.q + i, 6 * b.p + j, B(i, j));
        trip.emplace_back(6 * b.p + j, 6 * b.q + i, B(i, j));
      }
  }
  H.resize(6 * nu, 6 * nu);
  H.setFromTriplets(trip.begin(), trip.end());
}

double PrimoSolver::linearized_energy(const Eigen::VectorXd& u) const {
  const Impl& s = *m;
  CHECK_EQ(u.size(), 6 * s.num_units());
  const auto moved = [&](int unit, const Vector3d& local) {
    const Vector3d x = s.motion[size_t(unit)].apply(local);
    const Vector3d c = s.world_centroid(unit);
    return Vector3d(x + Vector3d(u.segment<3>(6 * unit)).cross(x - c) + u.segment<3>(6 * unit + 3));
  };
  double e = 0;
  for (const Coupling& c : s.couplings)
    for (int q = 0; q < kPoints; ++q)
      e += c.alpha[size_t(q)] * (moved(c.ua, c.pa[size_t(q)]) - moved(c.ub, c.pb[size_t(q)])).squaredNorm();
  return e;
}

Eigen::Vector3d PrimoSolver::unit_centroid(int unit) const {
  CHECK(unit >= 0 && unit < num_units());
  return m->world_centroid(unit);
}

}  // namespace cf::primo

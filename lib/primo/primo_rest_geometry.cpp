// The prism points each coupling and each unit carries in its unit frame,
// from the rest mesh, the face poses and the hinges.

#include "primo/primo_solver_impl.h"

#include <Eigen/Geometry>
#include "primo/bilinear_energy.h"

namespace cf::primo {

// ---- rest geometry -------------------------------------------------------

void PrimoSolver::Impl::build_coupling_points(Coupling& c) const {
  const InteriorEdge& ie = topo.interior_edges[size_t(c.edge)];
  const Vector3d p0 = V.row(ie.v0), p1 = V.row(ie.v1);
  const Vector3d axis = (p1 - p0).normalized();
  for (int side = 0; side < 2; ++side) {
    const int f = side == 0 ? ie.face_a : ie.face_b;
    // Soft hinge: a's offsets turn by −θ/2, b's by +θ/2 about a's edge
    // direction, so they meet on the bisector once b is folded by θ toward
    // a's normal (a rotation by −θ about that axis).
    const Matrix3d turn = Eigen::AngleAxisd((side == 0 ? -0.5 : 0.5) * c.hinge_angle, axis).toRotationMatrix();
    const RigidMotion& pose = face_pose[size_t(f)];
    std::array<std::array<Vector3d, 2>, 2> P;  // [k along edge][l: 0 bottom, 1 top]
    std::array<Vector3d, 2> M;
    for (int k = 0; k < 2; ++k) {
      const int v = k == 0 ? ie.v0 : ie.v1;
      const Vector3d x = V.row(v);
      const Vector3d n = turn * Vector3d(topo.vertex_normals.row(v));
      P[size_t(k)][0] = pose.apply(x - h * n);
      P[size_t(k)][1] = pose.apply(x + h * n);
      M[size_t(k)] = pose.apply(x);
    }
    std::array<Vector3d, kPoints>& out = side == 0 ? c.pa : c.pb;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const double s = kGauss2[size_t(i)], t = kGauss2[size_t(j)];
        out[size_t(2 * i + j)] =
            (1 - s) * (1 - t) * P[0][0] + s * (1 - t) * P[1][0] + (1 - s) * t * P[0][1] + s * t * P[1][1];
      }
    for (int i = 0; i < 2; ++i) {
      const double s = kGauss2[size_t(i)];
      out[size_t(4 + i)] = (1 - s) * M[0] + s * M[1];
    }
  }
  const double face = c.w * opt.face_weight * c.hinge_weight * 0.25;
  const double edge = c.w * opt.edge_weight * 0.5;
  for (int q = 0; q < 4; ++q) c.alpha[size_t(q)] = face;
  for (int q = 4; q < 6; ++q) c.alpha[size_t(q)] = edge;
}

// Weighted centroid and covariance of a unit's prism side patches (4 Gauss
// points of weight ¼ per side patch: the bilinear patch weights), the point
// set the rigid projection fits.
void PrimoSolver::Impl::build_unit_moments(Unit& u) const {
  std::vector<Vector3d> pts;
  pts.reserve(u.faces.size() * 12);
  for (const int f : u.faces) {
    const RigidMotion& pose = face_pose[size_t(f)];
    std::array<Vector3d, 3> bot, top;
    for (int k = 0; k < 3; ++k) {
      const Vector3d x = V.row(F(f, k)), n = topo.vertex_normals.row(F(f, k));
      bot[size_t(k)] = pose.apply(x - h * n);
      top[size_t(k)] = pose.apply(x + h * n);
    }
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3;
      for (const double s : kGauss2)
        for (const double t : kGauss2)
          pts.push_back((1 - s) * (1 - t) * bot[size_t(k)] + s * (1 - t) * bot[size_t(k1)] +
                        (1 - s) * t * top[size_t(k)] + s * t * top[size_t(k1)]);
    }
  }
  Vector3d c = Vector3d::Zero();
  for (const Vector3d& p : pts) c += p;
  c /= double(pts.size());
  Matrix3d cov = Matrix3d::Zero();
  for (const Vector3d& p : pts) cov += 0.25 * (p - c) * (p - c).transpose();
  u.c_local = c;
  u.cov_local = cov;
}

}  // namespace cf::primo

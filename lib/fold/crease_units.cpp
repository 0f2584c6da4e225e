#include "fold/crease_units.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "util/check.h"
#include "util/disjoint_sets.h"

namespace cf::fold {

CreaseUnits crease_units(const FoldMesh& mesh, const std::vector<bool>& driving,
                         const std::vector<int>& line_of_edge, bool pair_driving) {
  CHECK(driving.empty() || static_cast<Eigen::Index>(driving.size()) == mesh.E.rows());
  CHECK(line_of_edge.empty() || static_cast<Eigen::Index>(line_of_edge.size()) == mesh.E.rows());
  const Eigen::Index nf = mesh.F.rows();
  CreaseUnits u;
  std::vector<int> pair_of(static_cast<size_t>(nf), -1);  // face -> index into u.creases

  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    const EdgeRole role = mesh.role[static_cast<size_t>(e)];
    if (role == EdgeRole::kFreeHinge) u.free_hinges.push_back({mesh.edge_faces(e, 0), mesh.edge_faces(e, 1)});
    if (role != EdgeRole::kDriven) continue;
    DrivenCrease c;
    c.edge = static_cast<int>(e);
    c.p = mesh.E(e, 0);
    c.q = mesh.E(e, 1);
    c.face_a = mesh.edge_faces(e, 0);
    c.face_b = mesh.edge_faces(e, 1);
    c.target_deg = mesh.target_deg(e);
    CHECK(c.face_a >= 0 && c.face_b >= 0);
    c.driving = driving.empty() || driving[static_cast<size_t>(e)];
    if (!line_of_edge.empty()) c.line = line_of_edge[static_cast<size_t>(e)];
    if (!c.driving) {
      c.rigid = false;
      ++u.springs;
      u.creases.push_back(c);
      continue;
    }
    c.rigid =
        pair_driving && pair_of[static_cast<size_t>(c.face_a)] < 0 && pair_of[static_cast<size_t>(c.face_b)] < 0;
    if (c.rigid) {
      pair_of[static_cast<size_t>(c.face_a)] = pair_of[static_cast<size_t>(c.face_b)] =
          static_cast<int>(u.creases.size());
      ++u.rigid_pairs;
    } else {
      ++u.soft_hinges;
    }
    u.creases.push_back(c);
  }

  // Unit ids in order of each unit's first face, so they do not depend on
  // the order creases were listed in.
  u.face_unit = Eigen::VectorXi::Constant(nf, -1);
  for (Eigen::Index f = 0; f < nf; ++f) {
    if (u.face_unit(f) >= 0) continue;
    const int id = u.num_units++;
    u.face_unit(f) = id;
    const int pair = pair_of[static_cast<size_t>(f)];
    if (pair >= 0) {
      const DrivenCrease& c = u.creases[static_cast<size_t>(pair)];
      u.face_unit(c.face_a) = u.face_unit(c.face_b) = id;
    }
  }

  // Pieces: faces joined by any edge with two faces (creases and hinges too;
  // only cuts and the outline separate).
  DisjointSets parent(static_cast<size_t>(nf));
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    const int a = mesh.edge_faces(e, 0), b = mesh.edge_faces(e, 1);
    if (a >= 0 && b >= 0) parent.unite(a, b);
  }
  std::vector<int> piece(static_cast<size_t>(nf));
  std::vector<int> piece_of_root(static_cast<size_t>(nf), -1);
  int num_pieces = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int r = parent.find(static_cast<int>(f));
    if (piece_of_root[static_cast<size_t>(r)] < 0) piece_of_root[static_cast<size_t>(r)] = num_pieces++;
    piece[static_cast<size_t>(f)] = piece_of_root[static_cast<size_t>(r)];
  }

  Eigen::MatrixX2d centroid(nf, 2);
  Eigen::VectorXd area(nf);
  std::vector<Eigen::Vector2d> piece_sum(static_cast<size_t>(num_pieces), Eigen::Vector2d::Zero());
  std::vector<double> piece_area(static_cast<size_t>(num_pieces), 0.0);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector2d a = mesh.flat.row(mesh.F(f, 0)), b = mesh.flat.row(mesh.F(f, 1)),
                          c = mesh.flat.row(mesh.F(f, 2));
    centroid.row(f) = (a + b + c) / 3.0;
    area(f) = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    piece_sum[static_cast<size_t>(piece[static_cast<size_t>(f)])] += area(f) * centroid.row(f).transpose();
    piece_area[static_cast<size_t>(piece[static_cast<size_t>(f)])] += area(f);
  }
  // Per piece, best (free first, then distance, then index).
  std::vector<int> best(static_cast<size_t>(num_pieces), -1);
  std::vector<double> best_d(static_cast<size_t>(num_pieces), std::numeric_limits<double>::infinity());
  std::vector<bool> best_free(static_cast<size_t>(num_pieces), false);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const size_t p = static_cast<size_t>(piece[static_cast<size_t>(f)]);
    const Eigen::Vector2d c = piece_sum[p] / piece_area[p];
    const double d = (centroid.row(f).transpose() - c).squaredNorm();
    const bool is_free = pair_of[static_cast<size_t>(f)] < 0;
    if (best[p] < 0 || (is_free && !best_free[p]) || (is_free == best_free[p] && d < best_d[p])) {
      best[p] = static_cast<int>(f);
      best_d[p] = d;
      best_free[p] = is_free;
    }
  }
  for (int f : best) {
    u.anchor_faces.push_back(f);
    u.anchor_units.push_back(u.face_unit(f));
  }
  return u;
}

std::array<primo::RigidMotion, 2> crease_face_poses(const FoldMesh& mesh, const DrivenCrease& crease,
                                                    double angle_deg) {
  const Eigen::Vector3d p = mesh.V.row(crease.p), q = mesh.V.row(crease.q);
  const double half = 0.5 * angle_deg * std::numbers::pi / 180.0;
  // Face a lies left of p→q: rotating it by +φ about p→q turns its inward
  // direction ẑ×d toward +z (d×(ẑ×d) = ẑ); face b, on the right, by −φ.
  return {primo::RigidMotion::about_axis(p, q - p, half), primo::RigidMotion::about_axis(p, q - p, -half)};
}

}  // namespace cf::fold

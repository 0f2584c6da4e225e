#include "fold/crease_units.h"

#include <gtest/gtest.h>

#include <set>

#include "fold/fold_metrics.h"
#include "fold_test_meshes.h"

namespace cf::fold {
namespace {

using testing::arc_crease_sheet;
using testing::straight_crease_sheet;

// Positions with every face of each rigid pair posed at angle_deg and the
// vertices of crease edges taken from face_a's pose (they lie on the axis).
Eigen::MatrixX3d posed_far_vertices(const FoldMesh& m, const DrivenCrease& c, double angle_deg) {
  Eigen::MatrixX3d X = m.V;
  const auto poses = crease_face_poses(m, c, angle_deg);
  const int ra = third_vertex(m.F, c.face_a, c.p, c.q), rb = third_vertex(m.F, c.face_b, c.p, c.q);
  X.row(ra) = poses[0].apply(m.V.row(ra).transpose()).transpose();
  X.row(rb) = poses[1].apply(m.V.row(rb).transpose()).transpose();
  X.row(c.p) = poses[0].apply(m.V.row(c.p).transpose()).transpose();
  X.row(c.q) = poses[1].apply(m.V.row(c.q).transpose()).transpose();
  return X;
}

TEST(CreaseUnits, EachCreaseEdgePairsItsTwoFacesAndNothingElse) {
  const FoldMesh m = fold_mesh_from_document(straight_crease_sheet(6, 5, 60, 50, 'V', 90), "m.fold");
  const CreaseUnits u = crease_units(m);
  EXPECT_EQ(u.rigid_pairs, 5);
  EXPECT_EQ(u.soft_hinges, 0);
  EXPECT_EQ(u.num_units, m.F.rows() - 5);
  std::vector<int> size(static_cast<size_t>(u.num_units), 0);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) ++size[static_cast<size_t>(u.face_unit(f))];
  for (const DrivenCrease& c : u.creases) {
    EXPECT_TRUE(c.rigid);
    EXPECT_EQ(u.face_unit(c.face_a), u.face_unit(c.face_b));
    EXPECT_EQ(size[static_cast<size_t>(u.face_unit(c.face_a))], 2);
  }
  int pairs = 0;
  for (int s : size) {
    EXPECT_GE(s, 1);
    EXPECT_LE(s, 2);
    pairs += s == 2;
  }
  EXPECT_EQ(pairs, 5);
  // One piece: one anchor, a free face.
  ASSERT_EQ(u.anchor_units.size(), 1u);
  EXPECT_EQ(size[static_cast<size_t>(u.anchor_units[0])], 1);
}

TEST(CreaseUnits, NarrowStripBetweenTwoCreasesKeepsItsOwnFreeFaces) {
  // Concentric arcs on rings 2 and 3: the strip between them is one quad wide.
  const FoldMesh m =
      fold_mesh_from_document(arc_crease_sheet(5, 12, 40, 80, 60, {{2, 'V'}, {3, 'M'}}, 60), "m.fold");
  const CreaseUnits u = crease_units(m);
  EXPECT_EQ(u.rigid_pairs, 24);
  EXPECT_EQ(u.soft_hinges, 0);
  // Units are pairs or single faces, never bigger: the strip is not frozen.
  std::vector<int> size(static_cast<size_t>(u.num_units), 0);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) ++size[static_cast<size_t>(u.face_unit(f))];
  for (int s : size) EXPECT_LE(s, 2);
}

TEST(CreaseUnits, AFaceOnTwoCreasesFallsBackToASoftHinge) {
  io::FoldDocument doc = straight_crease_sheet(4, 4, 40, 40, 'V', 90);
  // Add a horizontal mountain crease on y = 20: the triangles at the crossing
  // touch both creases.
  for (Eigen::Index e = 0; e < doc.edges_vertices.rows(); ++e) {
    const int a = doc.edges_vertices(e, 0), b = doc.edges_vertices(e, 1);
    if (doc.vertices_coords(a, 1) == 20 && doc.vertices_coords(b, 1) == 20 &&
        doc.edges_assignment[static_cast<size_t>(e)] == 'F') {
      doc.edges_assignment[static_cast<size_t>(e)] = 'M';
      doc.edges_foldAngle(e) = -90;
    }
  }
  const FoldMesh m = fold_mesh_from_document(doc, "m.fold");
  const CreaseUnits u = crease_units(m);
  EXPECT_EQ(u.rigid_pairs + u.soft_hinges, 8);
  EXPECT_GT(u.soft_hinges, 0);
  std::set<int> paired;
  for (const DrivenCrease& c : u.creases) {
    if (!c.rigid) {
      EXPECT_TRUE(paired.count(c.face_a) || paired.count(c.face_b)) << "edge " << c.edge;
      EXPECT_NE(u.face_unit(c.face_a), u.face_unit(c.face_b));
      continue;
    }
    EXPECT_FALSE(paired.count(c.face_a) || paired.count(c.face_b));
    paired.insert(c.face_a);
    paired.insert(c.face_b);
  }
}

TEST(CreaseUnits, ValleyLiftsBothFacesTowardTheFrontMountainLowersThem) {
  for (const char letter : {'V', 'M'}) {
    const double target = letter == 'V' ? 90 : -90;
    const FoldMesh m = fold_mesh_from_document(straight_crease_sheet(4, 3, 40, 30, letter, target), "m.fold");
    const CreaseUnits u = crease_units(m);
    for (const DrivenCrease& c : u.creases) {
      for (const double angle : {1.0, 30.0, 90.0, 150.0}) {
        const double signed_angle = letter == 'V' ? angle : -angle;
        const Eigen::MatrixX3d X = posed_far_vertices(m, c, signed_angle);
        const int ra = third_vertex(m.F, c.face_a, c.p, c.q), rb = third_vertex(m.F, c.face_b, c.p, c.q);
        // Both far vertices leave the plane on the front (+z) side for a valley.
        EXPECT_GT(X(ra, 2) * (letter == 'V' ? 1 : -1), 0) << letter << " " << angle;
        EXPECT_GT(X(rb, 2) * (letter == 'V' ? 1 : -1), 0) << letter << " " << angle;
        // Symmetric: each face turned by half the angle, so a far vertex at
        // distance s from the crease line rises to s·sin(|θ|/2).
        const Eigen::Vector3d d = (m.V.row(c.q) - m.V.row(c.p)).normalized();
        for (const int r : {ra, rb}) {
          const Eigen::Vector3d w = m.V.row(r) - m.V.row(c.p);
          const double s = (w - w.dot(d) * d).norm();
          EXPECT_NEAR(std::abs(X(r, 2)), s * std::sin(angle * std::numbers::pi / 360), 1e-12);
        }
        // The crease line stays put, and the measured fold angle is the pose.
        EXPECT_NEAR((X.row(c.p) - m.V.row(c.p)).norm(), 0, 1e-12);
        EXPECT_NEAR((X.row(c.q) - m.V.row(c.q)).norm(), 0, 1e-12);
        EXPECT_NEAR(fold_angle_deg(X, c.p, c.q, ra, rb), signed_angle, 1e-9);
      }
    }
  }
}

TEST(CreaseUnits, AnchorsOnePerPieceNearItsCentroid) {
  // Two sheets side by side in one document (disconnected pieces).
  io::FoldDocument a = straight_crease_sheet(4, 4, 40, 40, 'V', 90);
  const io::FoldDocument b = a;
  const Eigen::Index nv = a.vertices_coords.rows();
  a.vertices_coords.conservativeResize(2 * nv, Eigen::NoChange);
  a.vertices_coords.bottomRows(nv) = b.vertices_coords;
  a.vertices_coords.bottomRows(nv).col(0).array() += 100;
  for (auto f : b.faces_vertices) {
    for (int& v : f) v += static_cast<int>(nv);
    a.faces_vertices.push_back(f);
  }
  testing::add_edges(a, [&](int p, int q) {
    const bool on =
        std::abs(a.vertices_coords(p, 0) - 20) < 1e-9 || std::abs(a.vertices_coords(p, 0) - 120) < 1e-9;
    const bool on_q = a.vertices_coords(q, 0) == a.vertices_coords(p, 0);
    return on && on_q ? std::make_pair('V', 90.0) : std::make_pair('F', 0.0);
  });
  const FoldMesh m = fold_mesh_from_document(a, "m.fold");
  const CreaseUnits u = crease_units(m);
  ASSERT_EQ(u.anchor_faces.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const int f = u.anchor_faces[i];
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) c += m.flat.row(m.F(f, k)).transpose() / 3;
    const double cx = i == 0 ? 20 : 120;
    EXPECT_LT((c - Eigen::Vector2d(cx, 20)).norm(), 10) << "anchor " << f;
    for (const DrivenCrease& cr : u.creases) EXPECT_TRUE(cr.face_a != f && cr.face_b != f);
  }
}

}  // namespace
}  // namespace cf::fold

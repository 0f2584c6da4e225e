#include "fold/fold_mesh.h"

#include <gtest/gtest.h>

#include "error_of.h"
#include "fold_test_meshes.h"
#include "test_dir.h"
#include "util/error.h"

namespace cf::fold {
namespace {

using testing::straight_crease_sheet;

// The message of the cf::Error that converting `doc` throws ("" when none).
std::string error_of(const io::FoldDocument& doc) {
  return test::error_message([&] { fold_mesh_from_document(doc, "m.fold"); });
}

TEST(FoldMesh, RolesAndTargetsOfAStraightCrease) {
  const FoldMesh m = fold_mesh_from_document(straight_crease_sheet(4, 3, 40, 30, 'V', 90), "m.fold");
  EXPECT_EQ(m.F.rows(), 24);
  EXPECT_EQ(m.V.rows(), 20);
  EXPECT_TRUE((m.V.col(2).array() == 0).all());
  int driven = 0, boundary = 0;
  for (Eigen::Index e = 0; e < m.E.rows(); ++e) {
    const EdgeRole r = m.role[static_cast<size_t>(e)];
    const bool on_crease = m.flat(m.E(e, 0), 0) == 20 && m.flat(m.E(e, 1), 0) == 20;
    EXPECT_EQ(r == EdgeRole::kDriven, on_crease) << "edge " << e;
    if (r == EdgeRole::kDriven) {
      ++driven;
      EXPECT_EQ(m.target_deg(e), 90);
    } else {
      EXPECT_EQ(m.target_deg(e), 0);
    }
    boundary += r == EdgeRole::kBoundary;
    // Faces on the correct sides: p→q runs CCW in the left face.
    for (int side = 0; side < 2; ++side) {
      const int f = m.edge_faces(e, side);
      if (f < 0) continue;
      bool found = false;
      for (int k = 0; k < 3; ++k) {
        const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
        found |= side == 0 ? (a == m.E(e, 0) && b == m.E(e, 1)) : (a == m.E(e, 1) && b == m.E(e, 0));
      }
      EXPECT_TRUE(found) << "edge " << e << " side " << side;
    }
  }
  EXPECT_EQ(driven, 3);
  EXPECT_EQ(boundary, 2 * (4 + 3));
  EXPECT_EQ(m.num_driven(), 3);
}

TEST(FoldMesh, MissingAngleMeansFoldedFlatWithTheAssignmentsSign) {
  io::FoldDocument doc = straight_crease_sheet(2, 2, 20, 20, 'M', -45);
  for (Eigen::Index e = 0; e < doc.edges_foldAngle.size(); ++e)
    if (doc.edges_assignment[static_cast<size_t>(e)] == 'M') doc.edges_foldAngle(e) = std::nan("");
  const FoldMesh m = fold_mesh_from_document(doc, "m.fold");
  for (Eigen::Index e = 0; e < m.E.rows(); ++e)
    if (m.role[static_cast<size_t>(e)] == EdgeRole::kDriven) {
      EXPECT_EQ(m.target_deg(e), -180);
    }
  doc.edges_foldAngle.resize(0);
  const FoldMesh m2 = fold_mesh_from_document(doc, "m.fold");
  EXPECT_EQ(m2.num_driven(), 2);
}

TEST(FoldMesh, UndrivenCreasesAreFreeHinges) {
  const FoldMesh m = fold_mesh_from_document(straight_crease_sheet(2, 2, 20, 20, 'V', 30), "m.fold");
  io::FoldDocument doc = straight_crease_sheet(4, 2, 20, 20, 'V', 30);
  // Turn one flat interior edge into U: still folds (the V crease drives it).
  for (Eigen::Index e = 0; e < doc.edges_vertices.rows(); ++e)
    if (doc.edges_assignment[static_cast<size_t>(e)] == 'F') {
      doc.edges_assignment[static_cast<size_t>(e)] = 'U';
      break;
    }
  const FoldMesh u = fold_mesh_from_document(doc, "m.fold");
  int hinges = 0;
  for (EdgeRole r : u.role) hinges += r == EdgeRole::kFreeHinge;
  EXPECT_EQ(hinges, 1);
  EXPECT_EQ(m.num_driven(), 2);
}

TEST(FoldMesh, BadInputsNameTheFileAndTheElement) {
  const io::FoldDocument good = straight_crease_sheet(2, 2, 20, 20, 'V', 90);
  ASSERT_EQ(error_of(good), "");

  io::FoldDocument quad = good;
  quad.faces_vertices[1].push_back(quad.faces_vertices[0][0] == 0 ? 8 : 0);
  EXPECT_NE(error_of(quad).find("m.fold: face has 4 vertices"), std::string::npos) << error_of(quad);
  EXPECT_NE(error_of(quad).find("faces_vertices[1]"), std::string::npos);

  io::FoldDocument cw = good;
  std::swap(cw.faces_vertices[2][0], cw.faces_vertices[2][1]);
  EXPECT_NE(error_of(cw).find("clockwise"), std::string::npos) << error_of(cw);

  io::FoldDocument flat = good;
  flat.vertices_coords(4, 0) = flat.vertices_coords(3, 0);
  flat.vertices_coords(4, 1) = flat.vertices_coords(3, 1);
  EXPECT_NE(error_of(flat), "");

  io::FoldDocument nofaces = good;
  nofaces.faces_vertices.clear();
  EXPECT_NE(error_of(nofaces).find("no faces_vertices"), std::string::npos);

  io::FoldDocument folded = good;
  folded.vertices_coords.conservativeResize(Eigen::NoChange, 3);
  folded.vertices_coords.col(2).setZero();
  EXPECT_EQ(error_of(folded), "");  // flat 3-D is fine
  folded.vertices_coords(5, 2) = 1;
  EXPECT_NE(error_of(folded).find("vertices_coords[5][2]"), std::string::npos) << error_of(folded);

  io::FoldDocument wrong_sign = good;
  for (Eigen::Index e = 0; e < wrong_sign.edges_foldAngle.size(); ++e)
    if (wrong_sign.edges_assignment[static_cast<size_t>(e)] == 'V') wrong_sign.edges_foldAngle(e) = -90;
  EXPECT_NE(error_of(wrong_sign).find("wrong sign"), std::string::npos) << error_of(wrong_sign);

  io::FoldDocument no_creases = good;
  for (char& a : no_creases.edges_assignment)
    if (a == 'V') a = 'F';
  EXPECT_NE(error_of(no_creases).find("nothing to fold"), std::string::npos) << error_of(no_creases);

  // Every crease at 0° (all strokes at opacity 0): refused as nothing to fold,
  // not a NaN schedule the solver refuses without naming the file.
  io::FoldDocument zero_targets = good;
  for (Eigen::Index e = 0; e < zero_targets.edges_foldAngle.size(); ++e)
    if (zero_targets.edges_assignment[static_cast<size_t>(e)] == 'V') zero_targets.edges_foldAngle(e) = 0;
  EXPECT_NE(error_of(zero_targets).find("0° target"), std::string::npos) << error_of(zero_targets);
  EXPECT_NE(error_of(zero_targets).find("nothing to fold (edges_foldAngle)"), std::string::npos)
      << error_of(zero_targets);

  io::FoldDocument missing_edge = good;
  missing_edge.edges_vertices.conservativeResize(missing_edge.edges_vertices.rows() - 1, Eigen::NoChange);
  missing_edge.edges_assignment.pop_back();
  missing_edge.edges_foldAngle.conservativeResize(missing_edge.edges_foldAngle.size() - 1);
  EXPECT_NE(error_of(missing_edge).find("is not in edges_vertices"), std::string::npos) << error_of(missing_edge);

  io::FoldDocument cut = good;
  for (char& a : cut.edges_assignment)
    if (a == 'F') {
      a = 'C';
      break;
    }
  EXPECT_NE(error_of(cut).find("cut has faces on both sides"), std::string::npos) << error_of(cut);

  io::FoldDocument overlap = good;
  overlap.faces_vertices.push_back(overlap.faces_vertices[0]);
  EXPECT_NE(error_of(overlap).find("more than one face on the same side"), std::string::npos) << error_of(overlap);
}

TEST(FoldMesh, ReadsAFileAndRefusesAMissingOne) {
  const auto path = cf::test::test_path("mesh.fold");
  io::write_fold(path, straight_crease_sheet(2, 2, 20, 20, 'V', 90));
  EXPECT_EQ(read_fold_mesh(path).F.rows(), 8);
  std::filesystem::remove(path);
  EXPECT_THROW(read_fold_mesh(path), Error);
}

}  // namespace
}  // namespace cf::fold

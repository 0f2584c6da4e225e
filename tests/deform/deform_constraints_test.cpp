#include "deform/deform_constraints.h"

#include <gtest/gtest.h>

#include "deform/demo_meshes.h"
#include "util/error.h"

using cf::deform::DeformConstraints;
using cf::deform::FaceRoles;

namespace {
std::string parse_error(const std::string& text) {
  try {
    cf::deform::parse_deform_constraints(text, "c.json");
  } catch (const cf::Error& e) {
    return e.what();
  }
  return "";
}

cf::deform::TriangleMesh small_bar() {
  return cf::deform::demo_mesh({cf::deform::DemoShape::kBar, {4, 1, 1}, 2, Eigen::Vector3i::Zero()});
}

std::string roles_error(const std::string& text) {
  try {
    cf::deform::face_roles(cf::deform::parse_deform_constraints(text, "c.json"), small_bar());
  } catch (const cf::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(DeformConstraints, ParsesRegionsTransformsAndSubsteps) {
  const DeformConstraints c = cf::deform::parse_deform_constraints(R"({
    "fixed": [{"box": {"min": [-1, -1, -1], "max": [0.5, 1, 1]}}, {"vertices": [0, 1, 2], "faces": [7]}],
    "handles": [{"faces": [3, 4], "transform": {"rotate": {"axis": [0, 0, 2], "angle_deg": 90,
                 "center": [1, 0, 0]}, "translate": [0, 0, 1]}}],
    "substeps": 4})",
                                                                   "c.json");
  ASSERT_EQ(c.fixed.size(), 2u);
  ASSERT_EQ(c.fixed[0].boxes.size(), 1u);
  EXPECT_EQ(c.fixed[0].boxes[0].max, Eigen::Vector3d(0.5, 1, 1));
  EXPECT_EQ(c.fixed[1].vertices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(c.fixed[1].faces, (std::vector<int>{7}));
  EXPECT_EQ(c.fixed[1].where, "fixed[1]");
  ASSERT_EQ(c.handles.size(), 1u);
  EXPECT_EQ(c.substeps, 4);
  const auto m = c.handles[0].transform.motion(1);
  // (2,0,0): rotated 90° about z through (1,0,0) to (1,1,0), then up by 1.
  EXPECT_LT((m.apply({2, 0, 0}) - Eigen::Vector3d(1, 1, 1)).norm(), 1e-15);
  const auto half = c.handles[0].transform.motion(0.5);
  EXPECT_LT((half.apply({2, 0, 0}) - Eigen::Vector3d(1 + std::sqrt(0.5), std::sqrt(0.5), 0.5)).norm(), 1e-15);
  const auto none = c.handles[0].transform.motion(0);
  EXPECT_EQ(none.apply({2, 3, 4}), Eigen::Vector3d(2, 3, 4));
}

TEST(DeformConstraints, EmptyObjectMeansNoConstraints) {
  const DeformConstraints c = cf::deform::parse_deform_constraints("{}", "c.json");
  EXPECT_TRUE(c.fixed.empty());
  EXPECT_TRUE(c.handles.empty());
  EXPECT_EQ(c.substeps, 1);
}

TEST(DeformConstraints, ErrorsNameTheJsonPath) {
  EXPECT_EQ(parse_error(R"({"fixed": [], "handle": []})"), "c.json: unknown key 'handle' (handle)");
  EXPECT_EQ(parse_error(R"({"fixed": [{"box": {"min": [0,0,0], "max": [1,1,1], "mid": 1}}]})"),
            "c.json: unknown key 'mid' (fixed[0].box.mid)");
  EXPECT_EQ(
      parse_error(R"({"handles": [{"faces": [1], "transform": {"rotate": {"axis": [0,0,1], "angle": 9}}}]})"),
      "c.json: unknown key 'angle' (handles[0].transform.rotate.angle)");
  EXPECT_EQ(
      parse_error(R"({"handles": [{"faces": [1], "transform": {"rotate": {"axis": [0,0,0], "angle_deg": 9}}}]})"),
      "c.json: rotation axis is zero (handles[0].transform.rotate.axis)");
  EXPECT_EQ(parse_error(R"({"handles": [{"faces": [1]}]})"), "c.json: missing key 'transform' (handles[0])");
  EXPECT_EQ(parse_error(R"({"handles": [{"transform": {}}]})"),
            "c.json: region needs 'vertices', 'faces' or 'box' (handles[0])");
  EXPECT_EQ(parse_error(R"({"fixed": [{"vertices": [1, -2]}]})"),
            "c.json: index -2 out of range (fixed[0].vertices[1])");
  EXPECT_EQ(parse_error(R"({"fixed": [{"vertices": [1, 2.5]}]})"),
            "c.json: expected an index, found 2.5 (fixed[0].vertices[1])");
  EXPECT_EQ(parse_error(R"({"fixed": [{"box": {"min": [0,0], "max": [1,1,1]}}]})"),
            "c.json: expected an array of 3 numbers (fixed[0].box.min)");
  EXPECT_EQ(parse_error(R"({"fixed": [{"box": {"min": [2,0,0], "max": [1,1,1]}}]})"),
            "c.json: box min exceeds max (fixed[0].box)");
  EXPECT_EQ(parse_error(R"({"handles": [{"faces": [0], "transform": {"translate": [0, "a", 0]}}]})"),
            "c.json: expected a number, found string (handles[0].transform.translate[1])");
  EXPECT_EQ(parse_error(R"({"substeps": 0})"), "c.json: expected an integer from 1 to 10000, found 0 (substeps)");
  EXPECT_EQ(parse_error(R"([1, 2])"), "c.json: expected an object, found array (top level)");
  EXPECT_EQ(parse_error(R"({"fixed": {"faces": [1]}})"),
            "c.json: expected an array of regions, found object (fixed)");
  const std::string malformed = parse_error("{\"fixed\": [\n");
  EXPECT_EQ(malformed.rfind("c.json: malformed JSON: syntax error", 0), 0u) << malformed;
  EXPECT_NE(malformed.find(" (line 2)"), std::string::npos) << malformed;
}

TEST(DeformConstraints, FaceMembershipRules) {
  const auto bar = small_bar();  // 4 x 1 x 1, 8 x 2 x 2 segments
  // Vertices: a face belongs only when all three of its vertices are listed.
  const std::vector<int> first_face{bar.F(0, 0), bar.F(0, 1), bar.F(0, 2)};
  DeformConstraints c;
  c.file = "c.json";
  c.fixed.push_back({first_face, {}, {}, "fixed[0]"});
  FaceRoles roles = cf::deform::face_roles(c, bar);
  EXPECT_EQ(roles.role[0], FaceRoles::kFixed);
  for (Eigen::Index f = 0; f < bar.F.rows(); ++f) {
    int listed = 0;
    for (int k = 0; k < 3; ++k) listed += std::count(first_face.begin(), first_face.end(), bar.F(f, k)) > 0;
    EXPECT_EQ(roles.role[f] == FaceRoles::kFixed, listed == 3) << "face " << f;
  }
  // Box: by centroid, inclusive.
  c.fixed = {{{}, {}, {{Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(0.5, 1, 1)}}, "fixed[0]"}};
  roles = cf::deform::face_roles(c, bar);
  int expected = 0;
  for (Eigen::Index f = 0; f < bar.F.rows(); ++f) {
    const double cx = (bar.V(bar.F(f, 0), 0) + bar.V(bar.F(f, 1), 0) + bar.V(bar.F(f, 2), 0)) / 3;
    expected += cx <= 0.5;
    EXPECT_EQ(roles.role[f] == FaceRoles::kFixed, cx <= 0.5) << "face " << f;
  }
  EXPECT_EQ(roles.fixed_faces, expected);
  EXPECT_GT(expected, 8);  // the end cap and the first ring
}

TEST(DeformConstraints, RolesErrorsNameItem) {
  const auto bar = small_bar();
  const std::string nf = std::to_string(bar.F.rows()), nv = std::to_string(bar.V.rows());
  EXPECT_EQ(roles_error(R"({"fixed": [{"faces": [0, 100000]}]})"),
            "c.json: face index 100000 out of range (" + nf + " faces) (fixed[0].faces[1])");
  EXPECT_EQ(roles_error(R"({"handles": [{"vertices": [100000], "transform": {}}]})"),
            "c.json: vertex index 100000 out of range (" + nv + " vertices) (handles[0].vertices[0])");
  EXPECT_EQ(roles_error(R"({"fixed": [{"faces": [5]}], "handles": [{"faces": [4, 5], "transform": {}}]})"),
            "c.json: handle overlaps a fixed region (handles[0] and fixed[0], face 5)");
  EXPECT_EQ(roles_error(R"({"handles": [{"faces": [4, 5], "transform": {}}, {"faces": [5], "transform": {}}]})"),
            "c.json: handles overlap (handles[0] and handles[1], face 5)");
  EXPECT_EQ(roles_error(R"({"fixed": [{"box": {"min": [10, 10, 10], "max": [11, 11, 11]}}]})"),
            "c.json: region selects no faces (fixed[0])");
}

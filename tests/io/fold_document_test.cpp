#include "io/fold_document.h"

#include <gtest/gtest.h>

#include <cmath>

#include "error_of.h"
#include "util/error.h"

using cf::io::parse_fold;

namespace {
// The error message of parsing `text`, or "" when it parses.
std::string error_of(const std::string& text) {
  return cf::test::error_message([&] { parse_fold(text, "t.fold"); });
}
}  // namespace

TEST(FoldDocument, RoundTripIsExactAndStable) {
  cf::io::FoldDocument d;
  d.file_creator = "test";
  d.frame_classes = {"creasePattern"};
  d.frame_unit = "mm";
  d.vertices_coords.resize(3, 2);
  d.vertices_coords << 0, 0, 0.1, 0, 1.0 / 3.0, 2;
  d.edges_vertices.resize(3, 2);
  d.edges_vertices << 0, 1, 1, 2, 2, 0;
  d.edges_assignment = "BVB";
  d.edges_foldAngle.resize(3);
  d.edges_foldAngle << 0, 90, 0;
  d.faces_vertices = {{0, 1, 2}};
  d.extra["curvefold:edges_source"] = "[0,1,-1]";
  cf::io::FoldFrame f;
  f.frame_classes = {"foldedForm"};
  f.parent = 0;
  f.inherit = true;
  f.vertices_coords = Eigen::MatrixXd::Ones(3, 3);
  d.frames.push_back(f);

  const std::string text = cf::io::fold_text(d);
  const auto back = parse_fold(text, "mem");
  EXPECT_EQ(back.vertices_coords, d.vertices_coords);
  EXPECT_EQ(back.edges_vertices, d.edges_vertices);
  EXPECT_EQ(back.edges_assignment, d.edges_assignment);
  EXPECT_EQ(back.edges_foldAngle, d.edges_foldAngle);
  EXPECT_EQ(back.faces_vertices, d.faces_vertices);
  EXPECT_EQ(back.extra.at("curvefold:edges_source"), "[0,1,-1]");
  ASSERT_EQ(back.frames.size(), 1u);
  EXPECT_EQ(back.frames[0].vertices_coords, f.vertices_coords);
  EXPECT_TRUE(back.frames[0].inherit);
  EXPECT_EQ(cf::io::fold_text(back), text);  // same document, same bytes
}

TEST(FoldDocument, MissingFoldAngleIsEmptyAndNullIsNaN) {
  const auto d = parse_fold(R"({"vertices_coords":[[0,0],[1,0]],"edges_vertices":[[0,1]],
                                "edges_assignment":["V"]})",
                            "t");
  EXPECT_EQ(d.edges_foldAngle.size(), 0);
  const auto n = parse_fold(R"({"vertices_coords":[[0,0],[1,0]],"edges_vertices":[[0,1]],
                                "edges_foldAngle":[null]})",
                            "t");
  EXPECT_TRUE(std::isnan(n.edges_foldAngle(0)));
}

TEST(FoldDocument, ErrorsNameFileAndJsonPath) {
  EXPECT_EQ(error_of(""), "t.fold: empty file");
  const std::string malformed = error_of("{\n\"a\": [1,\n}");
  EXPECT_EQ(malformed.rfind("t.fold: malformed JSON: syntax error", 0), 0u) << malformed;
  EXPECT_NE(malformed.find(" (line 3)"), std::string::npos) << malformed;
  EXPECT_EQ(error_of("[1,2]"), "t.fold: expected an object, found array (top level)");
  EXPECT_EQ(error_of(R"({"vertices_coords":[[0,0],[1,"x"]]})"),
            "t.fold: expected a number, found string (vertices_coords[1][1])");
  EXPECT_EQ(error_of(R"({"vertices_coords":[[0,0],[1e300,0]]})"),
            "t.fold: coordinate 1e+300 is absurdly large (vertices_coords[1][0])");
  EXPECT_EQ(error_of(R"({"vertices_coords":[[0,0],[1,0]],"edges_vertices":[[0,2]]})"),
            "t.fold: index 2 out of range (2 vertices) (edges_vertices[0][1])");
  EXPECT_EQ(error_of(R"({"vertices_coords":[[0,0],[1,0]],"edges_vertices":[[0,1]],"edges_assignment":["V","M"]})"),
            "t.fold: has 2 entries for 1 edges (edges_assignment)");
  EXPECT_EQ(error_of(R"({"vertices_coords":[[0,0],[1,0]],"edges_vertices":[[0,1]],"edges_assignment":["Q"]})"),
            "t.fold: unknown assignment \"Q\" (expected one of B M V F U C J) (edges_assignment[0])");
  EXPECT_EQ(error_of(R"({"vertices_coords":[[0,0],[1,0],[0,1]],"faces_vertices":[[0,1]]})"),
            "t.fold: a face needs at least 3 vertices, found 2 (faces_vertices[0])");
  EXPECT_EQ(error_of(R"({"vertices_coords":{"a":1}})"),
            "t.fold: expected an array, found object (vertices_coords)");
}

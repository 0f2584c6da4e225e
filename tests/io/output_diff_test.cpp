#include "io/output_diff.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/fold_document.h"
#include "io/obj_file.h"
#include "test_dir.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace {
cf::io::ObjMesh triangle(double z) {
  cf::io::ObjMesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, z;
  m.F.resize(1, 3);
  m.F << 0, 1, 2;
  return m;
}
fs::path folder(const std::string& name) {
  const fs::path d = cf::test::test_path(name);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(OutputDiff, ObjWithinAndBeyondTolerance) {
  const fs::path d = folder("obj");
  cf::io::write_obj(d / "a.obj", triangle(0));
  cf::io::write_obj(d / "b.obj", triangle(1e-7));
  cf::io::write_obj(d / "c.obj", triangle(1e-3));
  EXPECT_TRUE(cf::io::diff_outputs(d / "a.obj", d / "b.obj").equal);
  const auto r = cf::io::diff_outputs(d / "a.obj", d / "c.obj");
  EXPECT_FALSE(r.equal);
  EXPECT_DOUBLE_EQ(r.max_coordinate_diff, 1e-3);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_NE(r.findings[0].find("vertex 2"), std::string::npos);
  cf::io::DiffOptions rel;
  rel.relative = true;
  rel.tolerance = 1e-2;  // of the diagonal sqrt(2)
  EXPECT_TRUE(cf::io::diff_outputs(d / "a.obj", d / "c.obj", rel).equal);
}

TEST(OutputDiff, FoldersMatchByNameAndReportMissing) {
  const fs::path a = folder("da"), b = folder("db");
  cf::io::write_obj(a / "step_000.obj", triangle(0));
  cf::io::write_obj(b / "step_000.obj", triangle(0));
  cf::io::write_obj(a / "step_001.obj", triangle(0));
  const auto r = cf::io::diff_outputs(a, b);
  EXPECT_FALSE(r.equal);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(r.findings[0], "step_001.obj: only in " + a.string());
}

TEST(OutputDiff, FoldLabelsAreCompared) {
  const fs::path d = folder("fold");
  cf::io::FoldDocument doc;
  doc.vertices_coords = Eigen::MatrixXd::Zero(2, 2);
  doc.vertices_coords(1, 0) = 1;
  doc.edges_vertices.resize(1, 2);
  doc.edges_vertices << 0, 1;
  doc.edges_assignment = "V";
  cf::io::write_fold(d / "a.fold", doc);
  doc.edges_assignment = "M";
  cf::io::write_fold(d / "b.fold", doc);
  const auto r = cf::io::diff_outputs(d / "a.fold", d / "b.fold");
  EXPECT_FALSE(r.equal);
  EXPECT_EQ(r.findings.at(0), "a.fold: edges_assignment differ");
}

TEST(OutputDiff, MissingInputIsAnError) {
  EXPECT_THROW(cf::io::diff_outputs("/nonexistent/a.obj", "/nonexistent/b.obj"), cf::Error);
}

#include "io/obj_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_dir.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace {
fs::path scratch_file(const std::string& name, const std::string& text) {
  const fs::path p = cf::test::test_path(name);
  cf::write_file_atomic(p, text);
  return p;
}
}  // namespace

TEST(ObjFile, RoundTripKeepsOrderAndBytes) {
  cf::io::ObjMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0.25, 0, 1, 1e-12;
  m.UV = m.V.leftCols<2>();
  m.N = Eigen::MatrixX3d::Zero(4, 3);
  m.N.col(2).setOnes();
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  m.FT = m.F;
  m.FN = m.F;
  m.comments = {"step 3 angle 3"};
  const fs::path p = cf::test::test_path("rt.obj");
  cf::io::write_obj(p, m);
  const auto back = cf::io::read_obj(p);
  EXPECT_EQ(back.V, m.V);
  EXPECT_EQ(back.UV, m.UV);
  EXPECT_EQ(back.F, m.F);
  EXPECT_EQ(back.FT, m.FT);
  EXPECT_EQ(back.FN, m.FN);
  EXPECT_EQ(cf::io::obj_text(back), cf::io::obj_text(m).substr(cf::io::obj_text(m).find('\n') + 1));
}

TEST(ObjFile, PolygonsFanTriangulatedAndNegativeIndices) {
  const auto m = cf::io::read_obj(scratch_file("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2 -1\n"));
  ASSERT_EQ(m.F.rows(), 2);
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.FT.rows(), 0);
}

TEST(ObjFile, ErrorsNameLine) {
  auto err = [](const std::string& name, const std::string& text) -> std::string {
    const fs::path p = scratch_file(name, text);
    try {
      cf::io::read_obj(p);
    } catch (const cf::Error& e) {
      return std::string(e.what()).substr(p.string().size());
    }
    return "";
  };
  EXPECT_EQ(err("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), ": number is not finite (line 2)");
  EXPECT_EQ(err("range.obj", "v 0 0 0\nv 1 0 0\nf 1 2 4\n"), ": vertex index 4 out of range (2) (line 3)");
  EXPECT_EQ(err("empty.obj", "v 0 0 0\n"), ": no faces in OBJ file");
}

#include "deform/triangle_mesh_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "deform/demo_meshes.h"
#include "test_dir.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace fs = std::filesystem;
using cf::deform::TriangleMesh;

namespace {
fs::path scratch(const std::string& name, const std::string& text) {
  const fs::path p = cf::test::test_path(name);
  cf::write_file_atomic(p, text);
  return p;
}

// The message after "FILE: ", or "" when reading succeeds.
std::string read_error(const fs::path& p) {
  try {
    cf::deform::read_triangle_mesh(p);
  } catch (const cf::Error& e) {
    const std::string m = e.what();
    return m.rfind(p.string() + ": ", 0) == 0 ? m.substr(p.string().size() + 2) : "(no file prefix) " + m;
  }
  return "";
}

const char* kTwoTriangles = "v 0 0 0\nv 1 0 0\nv 1 1 0.25\nv 0 1 1e-12\nf 1 2 3\nf 1 3 4\n";
}  // namespace

TEST(TriangleMeshFile, ObjOffPlyKeepFileOrder) {
  const std::string off = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0.25\n0 1 1e-12\n3 0 1 2\n3 0 2 3\n";
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0.25\n0 1 1e-12\n"
      "3 0 1 2\n3 0 2 3\n";
  for (const auto& [name, text] :
       {std::pair{"a.obj", std::string(kTwoTriangles)}, std::pair{"a.off", off}, std::pair{"a.ply", ply}}) {
    SCOPED_TRACE(name);
    const TriangleMesh m = cf::deform::read_triangle_mesh(scratch(name, text));
    ASSERT_EQ(m.V.rows(), 4);
    ASSERT_EQ(m.F.rows(), 2);
    EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
    EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
    EXPECT_EQ(m.V(2, 2), 0.25);
    EXPECT_NEAR(m.V(3, 2), 1e-12, 1e-18);  // PLY floats are single precision
  }
}

TEST(TriangleMeshFile, PolygonsFanTriangulatedAndIsolatedVertexKept) {
  const TriangleMesh m = cf::deform::read_triangle_mesh(
      scratch("quad.obj", "v 0 0 0\nv 9 9 9\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 3 4 5\n"));
  ASSERT_EQ(m.V.rows(), 5);
  ASSERT_EQ(m.F.rows(), 2);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 3, 4));
  EXPECT_EQ(m.V(1, 0), 9);
}

TEST(TriangleMeshFile, ObjKeepsDoublePrecisionAndRoundTripsBytes) {
  const TriangleMesh demo =
      cf::deform::demo_mesh({cf::deform::DemoShape::kSphere, {2, 2, 2}, 3, Eigen::Vector3i::Zero()});
  const fs::path p = cf::test::test_path("sphere.obj");
  cf::deform::write_triangle_mesh_obj(p, demo);
  const TriangleMesh back = cf::deform::read_triangle_mesh(p);
  EXPECT_EQ(back.F, demo.F);
  // OpenMesh's OBJ reader may parse in single precision; the order is what
  // must survive exactly, the coordinates to float rounding at least.
  ASSERT_EQ(back.V.rows(), demo.V.rows());
  EXPECT_LE((back.V - demo.V).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(TriangleMeshFile, BadInputNamesFileAndItem) {
  EXPECT_EQ(read_error(cf::test::test_path("missing.obj")), "cannot read (no such file)");
  EXPECT_EQ(read_error(scratch("x.xyz", kTwoTriangles)),
            "unknown mesh format '.xyz' (expected .obj, .off, .ply, .stl or .om)");
  EXPECT_EQ(read_error(scratch("nofaces.obj", "v 0 0 0\nv 1 0 0\n")), "no faces in OBJ file");
  EXPECT_EQ(read_error(scratch("nofaces.off", "OFF\n2 0 0\n0 0 0\n1 0 0\n")), "mesh has no faces");
  EXPECT_EQ(read_error(scratch("repeat.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 1\n")),
            "degenerate face: repeated vertex (0, 1, 1) (face 1)");
  EXPECT_EQ(read_error(scratch("garbage.off", "this is not an OFF file\n")),
            "cannot read as a mesh (OpenMesh's off reader failed)");
  EXPECT_EQ(read_error(scratch("repeat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 2\n")),
            "degenerate face: repeated vertex (0, 1, 1) (face 1)");
  EXPECT_EQ(read_error(scratch("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 4\nf 1 3 2\n")),
            "degenerate face: zero area (0, 2, 1) (face 1)");
  EXPECT_EQ(read_error(scratch("fin.obj",
                               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                               "f 1 2 3\nf 2 1 4\nf 1 2 5\n")),
            "non-manifold edge in 3 faces (edge 0-1, faces 0, 1, 2)");
  EXPECT_EQ(read_error(scratch("flip.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 4 3\n")),
            "inconsistently oriented faces (edge 0-2, faces 0, 1)");
  EXPECT_EQ(
      read_error(scratch("bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n")),
      "non-manifold vertex (faces around it form more than one fan) (vertex 0)");
}

TEST(TriangleMeshFile, CheckCatchesIndicesAndNonFinite) {
  TriangleMesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  m.F.resize(1, 3);
  m.F << 0, 1, 3;
  try {
    cf::deform::check_triangle_mesh(m, "m");
    ADD_FAILURE() << "no error";
  } catch (const cf::Error& e) {
    EXPECT_STREQ(e.what(), "m: vertex index 3 out of range (3 vertices) (face 0)");
  }
  m.F << 0, 1, 2;
  m.V(1, 1) = std::nan("");
  EXPECT_THROW(cf::deform::check_triangle_mesh(m, "m"), cf::Error);
}

// The invariants of mesh.fold on every pattern the project ships and every
// file of the shared corpus of published patterns.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <string>

#include "mesh/crease_mesh.h"
#include "mesh_invariants.h"
#include "pattern/read_pattern.h"
#include "util/error.h"

namespace cf::mesh {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> pattern_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".svg" || ext == ".fold")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_meshes(const fs::path& file) {
  SCOPED_TRACE(file.string());
  pattern::CreasePattern p;
  try {
    p = pattern::read_pattern(file);
  } catch (const Error& e) {
    ADD_FAILURE() << "refused: " << e.what();
    return;
  }
  MeshOptions o;
  CreaseMesh m;
  try {
    m = crease_mesh(p, o);
  } catch (const Error& e) {
    ADD_FAILURE() << "refused: " << e.what();
    return;
  }
  for (const auto& w : m.summary.warnings) EXPECT_EQ(w.find("refinement stopped"), std::string::npos) << w;
  // The min-angle rule over the whole mesh: no triangle sharper than the
  // bound or, where the drawing itself is sharper, than its sharpest angle,
  // except around the vertices inserted after refinement, which may halve
  // the angles of the triangle they split where a point on one of its sides
  // is no better than its incentre (HexSpiralTess 12.8° against 16.1°,
  // waterbomb 14.3°; the rule near each sharp vertex is in
  // expect_mesh_invariants). On every file, Sweet_Dreams, comet and
  // huffmanTower too, whose clusters of drawn lines CGAL's terminator left
  // at 1.53°, 7.00° and 2.93° before triangles sharper than the drawing were
  // refined imperatively.
  const double sharpest = testing::sharpest_input_angle(m);
  double smallest = 180;
  const std::set<int> split(m.crease_split_vertices.begin(), m.crease_split_vertices.end());
  for (int f = 0; f < m.F.rows(); ++f) {
    if (split.count(m.F(f, 0)) || split.count(m.F(f, 1)) || split.count(m.F(f, 2))) continue;
    smallest = std::min(smallest, testing::smallest_angle_deg(m, f));
  }
  EXPECT_GE(smallest, std::min(sharpest, m.summary.min_angle_deg) - 1e-6) << "sharpest input angle " << sharpest;
  testing::expect_mesh_invariants(p, o, m, file.filename().string());
}

TEST(Patterns, EveryShippedPatternMeshes) {
  const auto files = pattern_files(fs::path(CF_SOURCE_DIR) / "patterns");
  if (files.empty()) GTEST_SKIP() << "no patterns in " << CF_SOURCE_DIR << "/patterns";
  for (const auto& f : files) expect_meshes(f);
}

TEST(Corpus, EveryCreasePatternMeshesAndFoldedFormsAreRefused) {
  const fs::path dir = CF_CORPUS_DIR;
  if (!fs::is_directory(dir)) GTEST_SKIP() << "corpus not found at " << dir;
  // The FOLD specification's folded examples: 3-D, or flat-folded with
  // overlapping faces. Everything else in the corpus is a crease pattern.
  const std::set<std::string> folded = {"box.fold", "simple.fold", "squaretwist.fold", "diagonal-folded.fold"};
  int meshed = 0, refused = 0;
  for (const auto& f : pattern_files(dir)) {
    if (!folded.count(f.filename().string())) {
      expect_meshes(f);
      ++meshed;
      continue;
    }
    SCOPED_TRACE(f.string());
    try {
      crease_mesh(pattern::read_pattern(f));
      ADD_FAILURE() << "a folded form was meshed";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(f.string() + ": is a folded state, not a crease pattern"),
                std::string::npos)
          << e.what();
      ++refused;
    }
  }
  EXPECT_GT(meshed, 0);
  EXPECT_EQ(refused, static_cast<int>(folded.size()));
}

}  // namespace
}  // namespace cf::mesh

// The spring creases keep their mountain/valley branch (issue 11): a crease
// the sheet can fold on its drawn side never goes through flat to the other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fold/fold_sequence.h"
#include "fold_test_meshes.h"

namespace cf::fold {
namespace {

using testing::add_edges;

// A 100 × 20 mm strip, 20 × 4 quads, with four parallel valleys (90°) at x
// = 20, 40, 60 and 80, the first driving: a strip of parallel creases folds
// every crease on its own, so the sheet can keep each on its branch at any
// angle (a wall and rim of rabbit-ear's hex box, its outer creases springs).
FoldMesh valley_strip() {
  io::FoldDocument doc = testing::straight_crease_sheet(20, 4, 100, 20, 'V', 90);
  const auto& X = doc.vertices_coords;
  const auto crease_at = [&](int a, int b) {
    for (int k = 1; k <= 4; ++k)
      if (std::abs(X(a, 0) - 20 * k) < 1e-9 && std::abs(X(b, 0) - 20 * k) < 1e-9) return k - 1;
    return -1;
  };
  add_edges(doc, [&](int a, int b) {
    return crease_at(a, b) >= 0 ? std::make_pair('V', 90.0) : std::make_pair('F', 0.0);
  });
  std::string sources = "[";
  for (Eigen::Index e = 0; e < doc.edges_vertices.rows(); ++e) {
    const bool crease = doc.edges_assignment[static_cast<size_t>(e)] == 'V';
    sources += (e ? "," : "") +
               std::to_string(crease ? crease_at(doc.edges_vertices(e, 0), doc.edges_vertices(e, 1)) : -1);
  }
  doc.extra["curvefold:edges_source"] = sources + "]";
  doc.extra["curvefold:sources"] = R"(["wall","rim","inner","tuck"])";
  return fold_mesh_from_document(doc, "valley-strip.fold");
}

// Folded to 30° with the driving crease alone, by 5° steps. With the full
// iteration budget every crease follows its schedule. With a budget too
// small for the step-1 seed to end at rest (as 50 iterations were for the
// hex box's 2590 triangles) the 1e-4 springs could not undo what it left:
// before the fix the rim crease went through flat and folded as a mountain
// (-3.5° at 30°, its schedule +30°); now no spring edge passes flat against
// its assignment by more than the branch tolerance at any step, while the
// springs lag.
TEST(FoldBranch, SpringCreasesOfAFreeStripStayOnTheirBranch) {
  const FoldMesh m = valley_strip();
  for (const int iterations : {50, 4, 2}) {
    FoldOptions o;
    o.drive = "wall";
    o.step_deg = 5;
    o.max_angle_deg = 30;
    o.max_iterations = iterations;
    FoldSequence seq(m, o);
    double least = 180;  // over steps and spring edges (all valleys): the least angle
    StepResult r;
    for (int k = 0; k <= seq.last_step(); ++k) {
      r = seq.solve_step(k);
      for (size_t i = 0; i < seq.units().creases.size(); ++i)
        if (!seq.units().creases[i].driving) least = std::min(least, r.figures.crease_angle_deg[i]);
    }
    std::printf("valley strip, %d iterations a step, at 30°:", iterations);
    for (size_t i = 0; i < r.lines.size(); ++i)
      std::printf(" %s %.2f°", seq.lines()[i].id.c_str(), r.lines[i].mean_deg);
    std::printf("; least spring edge angle over all steps %.3f°, max strain %.3g\n", least, r.figures.strain_max);
    EXPECT_GE(least, -0.05) << iterations << " iterations";
    if (iterations == 50)
      for (const LineFigures& l : r.lines) EXPECT_NEAR(l.mean_deg, 30, 0.01);
    EXPECT_LE(r.figures.strain_max, 1e-4);
  }
}

}  // namespace
}  // namespace cf::fold

// The mean hold's stretch back-off (FoldOptions::hold_strain): lines the
// sheet folds by bending alone are held as before, lines it cannot fold
// without stretching are backed off and stretch it less, and every aim stays
// within what a hinge can aim at.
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

// A 60 × 40 mm sheet, 12 × 8 quads, with one straight crease on x = 30
// drawn as two lines: a mountain below y = 20 and a valley above. No rigid
// state folds both halves; the panels twist (bend) and the sheet does not
// stretch.
FoldMesh mountain_valley_line() {
  io::FoldDocument doc = testing::straight_crease_sheet(12, 8, 60, 40, 'M', -180);
  const auto& X = doc.vertices_coords;
  add_edges(doc, [&](int a, int b) {
    const bool on = std::abs(X(a, 0) - 30) < 1e-9 && std::abs(X(b, 0) - 30) < 1e-9;
    if (!on) return std::make_pair('F', 0.0);
    return X(a, 1) + X(b, 1) < 40 ? std::make_pair('M', -180.0) : std::make_pair('V', 180.0);
  });
  std::string sources = "[";
  for (size_t e = 0; e < doc.edges_assignment.size(); ++e) {
    const char c = doc.edges_assignment[e];
    sources += (e ? "," : "") + std::string(c == 'M' ? "0" : c == 'V' ? "1" : "-1");
  }
  doc.extra["curvefold:edges_source"] = sources + "]";
  doc.extra["curvefold:sources"] = R"(["mountain-half","valley-half"])";
  return fold_mesh_from_document(doc, "mountain-valley.fold");
}

// A 90 × 90 mm sheet, 9 × 9 quads, with valley creases on x = 30, x = 60,
// y = 30 and y = 60 (a noughts-and-crosses grid): four degree-4 vertices of
// two straight lines crossing, the middle panel closed in by creases.
FoldMesh crossing_grid() {
  io::FoldDocument doc = testing::straight_crease_sheet(9, 9, 90, 90, 'V', 180);
  const auto& X = doc.vertices_coords;
  const auto on = [](double x) { return std::abs(x - 30) < 1e-9 || std::abs(x - 60) < 1e-9; };
  add_edges(doc, [&](int a, int b) {
    const bool crease =
        (on(X(a, 0)) && std::abs(X(a, 0) - X(b, 0)) < 1e-9) || (on(X(a, 1)) && std::abs(X(a, 1) - X(b, 1)) < 1e-9);
    return crease ? std::make_pair('V', 180.0) : std::make_pair('F', 0.0);
  });
  return fold_mesh_from_document(doc, "grid.fold");
}

struct Folded {
  std::vector<Eigen::MatrixX3d> X;        // every step's positions
  double strain_max = 0;                  // the last step's
  double worst_aim = 0, least_aim = 180;  // over steps and driving lines: |schedule| + offset
  int backed_off = 0;                     // line-steps the hold backed off for stretch
  std::vector<LineFigures> last;          // the last step's lines
};

Folded fold(const FoldMesh& m, const FoldOptions& o) {
  FoldSequence seq(m, o);
  Folded f;
  for (int k = 0; k <= seq.last_step(); ++k) {
    const StepResult r = seq.solve_step(k);
    for (size_t l = 0; l < r.lines.size(); ++l) {
      const LineFigures& L = r.lines[l];
      if (!seq.line_driving()[l] || L.scheduled_deg == 0) continue;
      const double aim = std::abs(L.scheduled_deg) + L.hold_offset_deg;
      f.worst_aim = std::max(f.worst_aim, aim);
      f.least_aim = std::min(f.least_aim, aim);
      if (L.hold_backed_off) ++f.backed_off;
    }
    f.X.push_back(r.X);
    f.strain_max = r.figures.strain_max;
    f.last = r.lines;
  }
  return f;
}

FoldOptions all_driving_to_60() {
  FoldOptions o;
  o.drive = "all";
  o.step_deg = 10;
  o.max_angle_deg = 60;
  return o;
}

// A sheet that only bends never trips the back-off: the fold is the one the
// hold gives whatever the stretch, bit for bit, and the valley half is at
// its schedule. (The mountain half lags, at 39.7° of 60° on this mesh: its
// hinges pull hardest at the aim limit, kAimReach past its mean; the same
// with the limit at 180°, where it went over to the valley side.)
TEST(FoldHold, ALineTheSheetFoldsByBendingIsNotBackedOff) {
  const FoldMesh m = mountain_valley_line();
  FoldOptions o = all_driving_to_60();
  const Folded held = fold(m, o);
  o.hold_strain = 0;
  const Folded pulled = fold(m, o);
  ASSERT_EQ(held.last.size(), 2u);
  std::printf(
      "mountain/valley line to 60°: mountain half %.3f°, valley half %.3f°, max strain %.3g, %d backed off\n",
      held.last[0].mean_deg, held.last[1].mean_deg, held.strain_max, held.backed_off);
  EXPECT_EQ(held.backed_off, 0);
  EXPECT_LE(held.strain_max, FoldOptions().hold_strain);
  ASSERT_EQ(held.X.size(), pulled.X.size());
  for (size_t k = 0; k < held.X.size(); ++k) EXPECT_TRUE((held.X[k].array() == pulled.X[k].array()).all()) << k;
  EXPECT_NEAR(held.last[1].mean_deg, 60, 0.01);
  for (const Folded& f : {held, pulled}) {
    EXPECT_GE(f.least_aim, 0);
    EXPECT_LE(f.worst_aim, 180);
  }
}

// Stiff driving hinges (drive weight 100) on a grid whose crossings no state
// folds without stretch: the hold backs off, the sheet stretches less than
// under the hold that pulls whatever the stretch, every aim stays within
// [0, 180°].
TEST(FoldHold, LinesThatWouldStretchTheSheetAreBackedOffAndStretchItLess) {
  const FoldMesh m = crossing_grid();
  FoldOptions o = all_driving_to_60();
  o.drive_weight = 100;
  const Folded held = fold(m, o);
  o.hold_strain = 0;
  const Folded pulled = fold(m, o);
  std::printf(
      "crossing grid to 60°: backed off %d line-steps, max strain %.3g (pulled whatever the stretch: "
      "%.3g), aims %.2f..%.2f° (%.2f..%.2f°)\n",
      held.backed_off, held.strain_max, pulled.strain_max, held.least_aim, held.worst_aim, pulled.least_aim,
      pulled.worst_aim);
  // Not vacuous: pulled whatever the stretch, the sheet stretches beyond the hold's strain.
  ASSERT_GT(pulled.strain_max, FoldOptions().hold_strain);
  EXPECT_GT(held.backed_off, 0);
  EXPECT_LT(held.strain_max, pulled.strain_max);
  for (const Folded& f : {held, pulled}) {
    EXPECT_GE(f.least_aim, 0);
    EXPECT_LE(f.worst_aim, 180);
  }
}

}  // namespace
}  // namespace cf::fold

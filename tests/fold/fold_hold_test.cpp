// The mean hold's stretch back-off (FoldOptions::hold_strain): lines the
// sheet folds by bending alone are held as before, lines it cannot fold
// without stretching are backed off and stretch it less (less again where
// they lag, FoldOptions::hold_lag), and every aim stays within what a hinge
// can aim at. With FoldOptions::strain_bar the back-off weighs the stretch
// against the bar: lines whose sheet stays far under it keep their
// schedule, lines whose hold would pass it lag, and a resumed sequence
// decides the same.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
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

// A hexagon of radius 30 mm cut into 6 · 6² equilateral triangles (5 mm
// sides), with six valley creases along the spokes from its centre, each
// its own line: a degree-6 hub where six driving lines meet, all folding
// the same way, so no rigid state folds them and the hub's triangles
// stretch unless the lines lag (the hubs of HexSpiralTess in small).
FoldMesh valley_hub() {
  constexpr int n = 6;
  constexpr double a = 5;
  io::FoldDocument doc = testing::base_document();
  std::map<std::pair<int, int>, int> id;
  std::vector<std::array<double, 2>> xy;
  const auto inside = [](int i, int j) { return std::abs(i) <= n && std::abs(j) <= n && std::abs(i + j) <= n; };
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i)
      if (inside(i, j)) {
        id[{i, j}] = static_cast<int>(xy.size());
        xy.push_back({a * (i + 0.5 * j), a * std::sqrt(3.0) / 2 * j});
      }
  doc.vertices_coords.resize(static_cast<Eigen::Index>(xy.size()), 2);
  for (size_t v = 0; v < xy.size(); ++v)
    for (int k = 0; k < 2; ++k)
      doc.vertices_coords(static_cast<Eigen::Index>(v), k) = xy[v][static_cast<size_t>(k)];
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      if (inside(i, j) && inside(i + 1, j) && inside(i, j + 1))
        testing::push_ccw(doc, id[{i, j}], id[{i + 1, j}], id[{i, j + 1}]);
      if (inside(i + 1, j) && inside(i, j + 1) && inside(i + 1, j + 1))
        testing::push_ccw(doc, id[{i + 1, j}], id[{i + 1, j + 1}], id[{i, j + 1}]);
    }
  // Axial (i, j) of each vertex, and the spoke (0..5) an edge lies on, or -1.
  std::vector<std::array<int, 2>> ij(xy.size());
  for (const auto& [key, v] : id) ij[static_cast<size_t>(v)] = {key.first, key.second};
  constexpr int spoke_dir[6][2] = {{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}};
  const auto spoke_of = [&](int v) {
    const auto [i, j] = ij[static_cast<size_t>(v)];
    for (int d = 0; d < 6; ++d) {
      const int k = std::max(std::abs(i), std::abs(j));
      if (k > 0 && i == k * spoke_dir[d][0] && j == k * spoke_dir[d][1]) return d;
    }
    return i == 0 && j == 0 ? 6 : -1;
  };
  const auto edge_spoke = [&](int u, int v) {
    const int su = spoke_of(u), sv = spoke_of(v);
    if (su < 0 || sv < 0) return -1;
    if (su == 6) return sv == 6 ? -1 : sv;
    return sv == 6 || sv == su ? su : -1;
  };
  add_edges(doc, [&](int u, int v) {
    return edge_spoke(u, v) >= 0 ? std::make_pair('V', 180.0) : std::make_pair('F', 0.0);
  });
  std::string sources = "[";
  for (Eigen::Index e = 0; e < doc.edges_vertices.rows(); ++e) {
    const bool crease = doc.edges_assignment[static_cast<size_t>(e)] == 'V';
    const int s = crease ? edge_spoke(doc.edges_vertices(e, 0), doc.edges_vertices(e, 1)) : -1;
    sources += (e ? "," : "") + std::to_string(s);
  }
  doc.extra["curvefold:edges_source"] = sources + "]";
  doc.extra["curvefold:sources"] = R"(["spoke-0","spoke-1","spoke-2","spoke-3","spoke-4","spoke-5"])";
  return fold_mesh_from_document(doc, "valley-hub.fold");
}

struct Folded {
  std::vector<Eigen::MatrixX3d> X;              // every step's positions
  double strain_max = 0;                        // the last step's
  double worst_aim = 0, least_aim = 180;        // over steps and driving lines: |schedule| + offset
  int backed_off = 0;                           // line-steps the hold backed off for stretch
  std::vector<LineFigures> last;                // the last step's lines
  std::vector<double> step_strain;              // every step's max strain
  std::vector<int> step_rounds;                 // every step's hold rounds
  std::vector<std::vector<double>> step_means;  // every step's line means, degrees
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
    f.step_strain.push_back(r.figures.strain_max);
    f.step_rounds.push_back(r.hold_rounds);
    f.step_means.emplace_back();
    for (const LineFigures& L : r.lines) f.step_means.back().push_back(L.mean_deg);
    f.last = r.lines;
  }
  return f;
}

// The mean of the last step's line means, degrees.
double mean_of_means(const Folded& f) {
  double sum = 0;
  for (const LineFigures& L : f.last) sum += L.mean_deg;
  return sum / static_cast<double>(f.last.size());
}

FoldOptions all_driving_to_60() {
  FoldOptions o;
  o.drive = "all";
  o.step_deg = 10;
  o.max_angle_deg = 60;
  return o;
}

// A sheet that only bends never trips the back-off: the fold is the one the
// hold gives whatever the stretch (and without hold_lag), bit for bit, and one half is at
// its schedule. (The other lags, at 39.7° of 60° on this mesh: its
// hinges pull hardest at the aim limit, kAimReach past its mean; the same
// with the limit at 180°, where it went over to the other side.) Which half
// lags is the branch step 1 takes from the flat sheet, and the halves are
// mirror images: solved plainly the mountain half lagged (-39.729°, the
// valley 59.995°), through the continuation twin the valley half lags
// (39.729°, the mountain -59.996°).
TEST(FoldHold, ALineTheSheetFoldsByBendingIsNotBackedOff) {
  const FoldMesh m = mountain_valley_line();
  FoldOptions o = all_driving_to_60();
  const Folded held = fold(m, o);
  o.strain_bar = o.strain_bar > 0 ? 0 : 0.01;  // the other rule
  const Folded other = fold(m, o);
  o.strain_bar = 0;
  o.hold_lag = false;
  const Folded no_lag = fold(m, o);
  o.hold_strain = 0;
  const Folded pulled = fold(m, o);
  ASSERT_EQ(held.last.size(), 2u);
  std::printf(
      "mountain/valley line to 60°: mountain half %.3f°, valley half %.3f°, max strain %.3g, %d backed off\n",
      held.last[0].mean_deg, held.last[1].mean_deg, held.strain_max, held.backed_off);
  EXPECT_EQ(held.backed_off, 0);
  EXPECT_LE(held.strain_max, FoldOptions().hold_strain);
  ASSERT_EQ(held.X.size(), pulled.X.size());
  ASSERT_EQ(held.X.size(), no_lag.X.size());
  ASSERT_EQ(held.X.size(), other.X.size());
  for (size_t k = 0; k < held.X.size(); ++k) {
    EXPECT_TRUE((held.X[k].array() == pulled.X[k].array()).all()) << k;
    EXPECT_TRUE((held.X[k].array() == no_lag.X[k].array()).all()) << k;
    EXPECT_TRUE((held.X[k].array() == other.X[k].array()).all()) << k;
  }
  const double reached = std::max(std::abs(held.last[0].mean_deg), std::abs(held.last[1].mean_deg));
  const double lagging = std::min(std::abs(held.last[0].mean_deg), std::abs(held.last[1].mean_deg));
  EXPECT_NEAR(reached, 60, 0.01);
  EXPECT_LT(lagging, 50);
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
  o.strain_bar = 0;  // the absolute rule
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

// Stiff driving hinges (drive weight 100) on two sheets no state folds
// without stretch (the valley hub, six lines meeting; the crossing grid):
// where a backed-off line lags (hold_lag) the sheet stretches less than
// where it keeps its last offset, because its lines lag further behind
// their schedule instead; every aim stays within [0, 180°].
TEST(FoldHold, LinesBackedOffForStretchLagAndTheSheetStretchesLess) {
  for (const bool hub : {true, false}) {
    const FoldMesh m = hub ? valley_hub() : crossing_grid();
    FoldOptions o = all_driving_to_60();
    o.drive_weight = 100;
    o.strain_bar = 0;  // the absolute rule
    const Folded lagged = fold(m, o);
    o.hold_lag = false;
    const Folded kept = fold(m, o);
    o.hold_strain = 0;
    const Folded pulled = fold(m, o);
    std::printf(
        "%s to 60°: max strain %.3g lagging, %.3g keeping the last offset, %.3g pulled; mean line angle "
        "%.2f°, %.2f°, %.2f°; %d and %d line-steps backed off; aims %.2f..%.2f°\n",
        hub ? "valley hub" : "crossing grid", lagged.strain_max, kept.strain_max, pulled.strain_max,
        mean_of_means(lagged), mean_of_means(kept), mean_of_means(pulled), lagged.backed_off, kept.backed_off,
        lagged.least_aim, lagged.worst_aim);
    for (size_t k = 1; k < lagged.step_strain.size(); ++k)
      std::printf("  step %zu: max strain %.3g lagging, %.3g keeping\n", k, lagged.step_strain[k],
                  kept.step_strain[k]);
    // Not vacuous: pulled whatever the stretch, the sheet stretches beyond the hold's strain.
    ASSERT_GT(pulled.strain_max, FoldOptions().hold_strain);
    EXPECT_GT(lagged.backed_off, 0);
    EXPECT_LT(lagged.strain_max, kept.strain_max);
    EXPECT_LT(mean_of_means(lagged), mean_of_means(kept));
    for (const Folded& f : {lagged, kept}) {
      EXPECT_GE(f.least_aim, 0);
      EXPECT_LE(f.worst_aim, 180);
    }
  }
}

// FoldOptions::strain_bar alone (hold_strain 0): the back-off and the lag
// weigh a line's stretch against the bar. On the valley hub with stiff
// hinges (drive weight 100) the sheet, held on schedule, ends far below the
// corpus bar of 1%: the absolute rule (hold_strain 1e-3, strain_bar 0)
// still lags its lines well behind, the bar rule keeps them on their
// schedule and the strain under the bar.
TEST(FoldHold, UnderTheStrainBarLinesKeepTheirSchedule) {
  const FoldMesh m = valley_hub();
  FoldOptions o = all_driving_to_60();
  o.drive_weight = 100;
  o.strain_bar = 0.01;
  o.hold_strain = 0;  // the bar alone
  const Folded barred = fold(m, o);
  o.strain_bar = 0;
  o.hold_strain = 1e-3;
  const Folded absolute = fold(m, o);
  std::printf("valley hub to 60°, bar 1%%: max strain %.3g, mean line angle %.2f°; absolute rule: %.3g, %.2f°\n",
              barred.strain_max, mean_of_means(barred), absolute.strain_max, mean_of_means(absolute));
  // Not vacuous: the absolute rule lags here.
  ASSERT_LT(mean_of_means(absolute), 50);
  EXPECT_NEAR(mean_of_means(barred), 60, 1.5);
  for (const LineFigures& L : barred.last) EXPECT_NEAR(L.mean_deg, 60, 2);
  EXPECT_LT(barred.strain_max, 0.75 * 0.01);
  EXPECT_GE(barred.least_aim, 0);
  EXPECT_LE(barred.worst_aim, 180);
}

// Where holding the schedule would pass the bar (alone, hold_strain 0), the lines lag and the
// sheet stays under it: the hub and the crossing grid with stiff hinges
// against a bar of 0.4%, which the hold that pulls whatever the stretch
// passes on both.
TEST(FoldHold, WhereHoldingWouldPassTheStrainBarLinesLag) {
  for (const bool hub : {true, false}) {
    const FoldMesh m = hub ? valley_hub() : crossing_grid();
    FoldOptions o = all_driving_to_60();
    o.drive_weight = 100;
    o.strain_bar = 0.004;
    o.hold_strain = 0;  // the bar alone
    const Folded barred = fold(m, o);
    o.strain_bar = 0;
    o.hold_strain = 0;
    const Folded pulled = fold(m, o);
    std::printf(
        "%s to 60°, bar 0.4%%: max strain %.3g, mean line angle %.2f°, %d line-steps backed off; "
        "pulled: %.3g, %.2f°\n",
        hub ? "valley hub" : "crossing grid", barred.strain_max, mean_of_means(barred), barred.backed_off,
        pulled.strain_max, mean_of_means(pulled));
    // Not vacuous: pulled whatever the stretch, the sheet passes the bar.
    ASSERT_GT(pulled.strain_max, 0.004);
    EXPECT_GT(barred.backed_off, 0);
    for (double e : barred.step_strain) EXPECT_LT(e, 0.004);
    EXPECT_LT(mean_of_means(barred), mean_of_means(pulled) - 5);
    EXPECT_GE(barred.least_aim, 0);
    EXPECT_LE(barred.worst_aim, 180);
  }
}

// A sequence restored after step `after` of one folded with `o` folds the
// rest bit for bit as `whole`, which never stopped.
void expect_resumes_exactly(const FoldMesh& m, const FoldOptions& o, const Folded& whole, int after) {
  FoldSequence first(m, o);
  for (int k = 0; k <= after; ++k) first.solve_step(k);
  FoldSequence resumed(m, o);
  resumed.restore(after, first.unit_motions(), first.previous_unit_motions(), first.drive_offsets(),
                  first.previous_drive_offsets());
  for (int k = after + 1; k <= resumed.last_step(); ++k) {
    const StepResult r = resumed.solve_step(k);
    EXPECT_TRUE((r.X.array() == whole.X[static_cast<size_t>(k)].array()).all()) << k;
  }
}

// The fold of `o` pulled whatever the stretch (no back-off, no bar).
Folded fold_pulled(const FoldMesh& m, FoldOptions o) {
  o.strain_bar = 0;
  o.hold_strain = 0;
  return fold(m, o);
}

// The largest step-to-step advance of any line's mean, degrees.
double largest_advance(const Folded& f) {
  double most = 0;
  for (size_t k = 1; k < f.step_means.size(); ++k)
    for (size_t l = 0; l < f.step_means[k].size(); ++l)
      most = std::max(most, std::abs(f.step_means[k][l]) - std::abs(f.step_means[k - 1][l]));
  return most;
}

// With both FoldOptions::strain_bar and hold_strain a line lags as early as
// under the absolute rule, but once more than a step behind it is judged by
// the bar alone, and released: on the valley hub with stiff hinges (drive
// weight 100, 10° steps) the absolute rule lags its lines from the first
// step and never lets one gain on its schedule (no line's mean advances by
// more than a step); under both, a line that fell behind catches up (a step
// in which its mean advances more than the schedule), the lines end
// further than under the absolute rule, and the sheet stays under the bar,
// and under what it stretches to when the lines are pulled on schedule.
TEST(FoldHold, LinesThatFellBehindAreReleasedUnderTheBar) {
  const FoldMesh m = valley_hub();
  FoldOptions o = all_driving_to_60();
  o.drive_weight = 100;
  ASSERT_EQ(o.strain_bar, 0.01);  // the default: both, hold_strain 1e-3
  const Folded both = fold(m, o);
  o.strain_bar = 0;  // the absolute rule
  const Folded absolute = fold(m, o);
  o.strain_bar = 0.01;
  const Folded pulled = fold_pulled(m, o);
  std::printf(
      "valley hub to 60°: absolute rule %.2f° (largest advance %.2f°), max strain %.3g; with the bar 1%%: "
      "%.2f° (%.2f°), %.3g; pulled %.2f°, %.3g\n",
      mean_of_means(absolute), largest_advance(absolute), absolute.strain_max, mean_of_means(both),
      largest_advance(both), both.strain_max, mean_of_means(pulled), pulled.strain_max);
  // Not vacuous: the absolute rule lags and never releases a line.
  ASSERT_GT(absolute.backed_off, 0);
  ASSERT_LT(mean_of_means(absolute), 50);
  ASSERT_LE(largest_advance(absolute), o.step_deg);
  EXPECT_GT(both.backed_off, 0);
  EXPECT_GT(largest_advance(both), o.step_deg);
  EXPECT_GT(mean_of_means(both), mean_of_means(absolute));
  for (size_t k = 0; k < both.step_strain.size(); ++k) {
    EXPECT_LT(both.step_strain[k], 0.01) << k;
    EXPECT_LE(both.step_strain[k], pulled.strain_max) << k;
  }
  EXPECT_GE(both.least_aim, 0);
  EXPECT_LE(both.worst_aim, 180);
  // Decided from the state a step starts in and the one before: restored
  // after step 3 (the release comes at step 5), the rest folds bit for bit.
  expect_resumes_exactly(m, o, both, 3);
}

// The bar rule decides from the state a step starts in and the one before
// (the units' motions and the lines' offsets, what state.json carries): a
// sequence restored after step 3 folds the rest bit for bit as one that
// never stopped, on the hub where the rule lags.
TEST(FoldHold, TheStrainBarRuleResumesExactly) {
  const FoldMesh m = valley_hub();
  FoldOptions o = all_driving_to_60();
  o.drive_weight = 100;
  o.strain_bar = 0.004;
  o.hold_strain = 0;  // the bar alone
  const Folded whole = fold(m, o);
  ASSERT_GT(whole.backed_off, 0);
  expect_resumes_exactly(m, o, whole, 3);
}

}  // namespace
}  // namespace cf::fold

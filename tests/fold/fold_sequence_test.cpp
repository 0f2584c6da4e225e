#include "fold/fold_sequence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "fold/crease_lines.h"
#include "fold_test_meshes.h"
#include "util/error.h"

namespace cf::fold {
namespace {

using testing::arc_crease_sheet;
using testing::arc_grid_for;
using testing::straight_crease_sheet;

FoldMesh straight(char letter, double target) {
  return fold_mesh_from_document(straight_crease_sheet(6, 4, 60, 40, letter, target), "straight.fold");
}

// Today's exact model (every crease a rigid pair at its angle) or the default.
FoldOptions model_options(CreaseModel model) {
  FoldOptions o;
  o.creases = model;
  if (model == CreaseModel::kRigid) {
    o.drive = "all";
    o.schedule = Schedule::kSame;
    o.stretch_weight = kRigidStretchWeight;
  }
  return o;
}

const char* model_name(CreaseModel m) { return m == CreaseModel::kRigid ? "rigid" : "hinged"; }

// --drive auto: every curved line drives (a spring far weaker than bending
// does not fold a curved crease), and of straight lines only the longest.
TEST(FoldSequence, AutoDriveTakesEveryCurvedLineAndTheLongestStraightOne) {
  const FoldMesh arcs = fold_mesh_from_document(
      arc_crease_sheet(8, 24, 60, 140, 90, {{2, 'V'}, {4, 'M'}, {6, 'V'}}, 90), "arcs.fold");
  const FoldSequence curved(arcs, FoldOptions{});
  ASSERT_EQ(curved.lines().size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(curved.lines()[i].curved) << curved.lines()[i].id;
    EXPECT_TRUE(curved.line_driving()[i]) << curved.lines()[i].id;
  }
  FoldOptions longest;
  longest.drive = "longest";
  const FoldSequence one(arcs, longest);
  int driving = 0;
  for (size_t i = 0; i < 3; ++i) driving += one.line_driving()[i] ? 1 : 0;
  EXPECT_EQ(driving, 1);  // the outer arc; the others are shorter
  const FoldSequence line(straight('V', 90), FoldOptions{});
  ASSERT_EQ(line.lines().size(), 1u);
  EXPECT_FALSE(line.lines()[0].curved);
  EXPECT_TRUE(line.line_driving()[0]);
}

// A line drawn with a 0° target (stroke opacity 0, edges_foldAngle 0) cannot
// lead a fold: its schedule is 0 at every step. Before, when such a line was
// the longest straight one it was --drive auto's driver, the proportional
// schedule divided by its 0° target and step 0 failed in the solver ("hinge
// needs a finite angle", no file named). Now the longest line with a target
// drives, and a --drive list naming only 0° lines is refused, naming them.
TEST(FoldSequence, ALineWithAZeroTargetNeverLeadsTheFold) {
  io::FoldDocument doc = straight_crease_sheet(6, 4, 60, 40, 'V', 90);  // valley x = 30, 40 mm
  for (Eigen::Index e = 0; e < doc.edges_vertices.rows(); ++e) {
    const int a = doc.edges_vertices(e, 0), b = doc.edges_vertices(e, 1);
    if (a / 7 == 2 && b / 7 == 2)  // row y = 20: a mountain across the sheet, 60 mm, at 0°
      doc.edges_assignment[static_cast<size_t>(e)] = 'M', doc.edges_foldAngle(e) = 0;
  }
  const FoldMesh m = fold_mesh_from_document(doc, "zero.fold");
  // No sources: one line per chain, split at the crossing (valley 2 x 20 mm, mountain 2 x 30 mm).
  const std::vector<CreaseLine> lines = crease_lines(m);
  ASSERT_EQ(lines.size(), 4u);
  double zero_longest = 0, valley_longest = 0;
  size_t zero = lines.size();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].target_deg == 0) zero = i, zero_longest = std::max(zero_longest, lines[i].length_mm);
    if (lines[i].target_deg == 90) valley_longest = std::max(valley_longest, lines[i].length_mm);
  }
  ASSERT_LT(zero, lines.size());
  ASSERT_GT(zero_longest, valley_longest * 1.1);  // the 0° lines are the longest
  for (const char* drive : {"auto", "longest"}) {
    FoldOptions o;
    o.drive = drive;
    const FoldSequence seq(m, o);
    for (size_t i = 0; i < lines.size(); ++i)
      EXPECT_EQ(seq.line_driving()[i], lines[i].target_deg == 90) << drive << " " << lines[i].id;
    EXPECT_EQ(seq.last_step(), 90) << drive;
    for (double a : seq.crease_angles_deg(30)) EXPECT_TRUE(a == 0 || a == 30) << drive << ": " << a;
  }
  FoldOptions named;
  named.drive = lines[zero].id;
  std::string error;
  try {
    FoldSequence seq(m, named);
  } catch (const Error& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("zero.fold"), std::string::npos) << error;
  EXPECT_NE(error.find("0° target"), std::string::npos) << error;
  EXPECT_NE(error.find(lines[zero].id), std::string::npos) << error;
}

// Sub-steps are the multiples of the sub-step between two steps' angles,
// then the step's own angle: 7° steps to 45° by 1° are 7 sub-steps each and
// the last, 42° to 45°, 3; 2.5° steps are 1°, 2°, 2.5° then 3°, 4°, 5°.
TEST(FoldSequence, StepsSplitIntoSubStepsOfAtMostTheSubStep) {
  const FoldMesh m = straight('V', 60);
  FoldOptions o;
  o.max_angle_deg = 45;
  o.step_deg = 7;
  o.sub_step_deg = 1;
  const FoldSequence coarse(m, o);
  ASSERT_EQ(coarse.last_step(), 7);
  EXPECT_EQ(coarse.sub_steps(0), 1);
  for (int k = 1; k < 7; ++k) EXPECT_EQ(coarse.sub_steps(k), 7) << "step " << k;
  EXPECT_EQ(coarse.sub_steps(7), 3);
  EXPECT_EQ(coarse.angle_deg(7), 45);
  o.step_deg = 2.5;
  const FoldSequence halves(m, o);
  ASSERT_EQ(halves.last_step(), 18);
  for (int k = 1; k <= 18; ++k) EXPECT_EQ(halves.sub_steps(k), 3) << "step " << k;
  // A sub-step of the step or more: each step whole.
  o.sub_step_deg = 2.5;
  EXPECT_EQ(FoldSequence(m, o).sub_steps(5), 1);
  o.sub_step_deg = 0;
  EXPECT_EQ(FoldSequence(m, o).sub_steps(5), 1);
}

TEST(FoldSequence, StepsRunToTheCappedTargetOneDegreeAtATime) {
  const FoldMesh m = straight('V', 60);
  FoldOptions o;
  FoldSequence seq(m, o);
  EXPECT_EQ(seq.last_step(), 60);
  EXPECT_EQ(seq.angle_deg(0), 0);
  EXPECT_EQ(seq.angle_deg(17), 17);
  EXPECT_EQ(seq.angle_deg(60), 60);
  for (double a : seq.crease_angles_deg(25)) EXPECT_EQ(a, 25);
  o.max_angle_deg = 45;
  EXPECT_EQ(FoldSequence(m, o).last_step(), 45);
  o.step_deg = 0.5;
  EXPECT_EQ(FoldSequence(m, o).last_step(), 90);
  o.step_deg = 7;
  FoldSequence coarse(m, o);
  EXPECT_EQ(coarse.last_step(), 7);  // 49° > 45°: the last step stops at the cap
  EXPECT_EQ(coarse.angle_deg(7), 45);
  for (double a : coarse.crease_angles_deg(7)) EXPECT_EQ(a, 45);

  const FoldMesh mountain = straight('M', -120);
  FoldSequence seq_m(mountain, FoldOptions{});
  EXPECT_EQ(seq_m.last_step(), 90);
  for (double a : seq_m.crease_angles_deg(30)) EXPECT_EQ(a, -30);
}

// The first test of the folding model (DESIGN): a single straight crease
// folds rigidly, the dihedral exact and every edge keeping its length, with
// the default options (their tolerance included) and about one numeric
// factorisation per step.
TEST(FoldSequence, AStraightCreaseFoldsRigidlyAtEveryStep) {
  for (const CreaseModel model : {CreaseModel::kRigid, CreaseModel::kHinged})
    for (const char letter : {'V', 'M'}) {
      SCOPED_TRACE(model_name(model));
      const double sign = letter == 'V' ? 1 : -1;
      const FoldMesh m = straight(letter, sign * 90);
      FoldSequence seq(m, model_options(model));
      int factorizations = 0;
      for (int k = 0; k <= seq.last_step(); ++k) {
        const StepResult r = seq.solve_step(k);
        factorizations += r.factorizations;
        ASSERT_LE(r.figures.crease_error_max_deg, 0.01) << letter << " step " << k;
        ASSERT_LE(r.figures.strain_max, 1e-9) << letter << " step " << k;
        ASSERT_LE(r.figures.gap_max, 1e-9) << letter << " step " << k;
        EXPECT_TRUE(r.converged) << letter << " step " << k;
        // Direction: the anchored half stays at z = 0 (to the solver's energy
        // floor, well under a micrometre), the other turns to the front (+z)
        // for a valley and to the back for a mountain.
        EXPECT_GE(r.X.col(2).minCoeff() * sign, -1e-5) << letter << " step " << k;
        if (k > 0) {
          EXPECT_GT(r.X.col(2).maxCoeff() * sign + r.X.col(2).minCoeff() * sign, 0) << letter << " step " << k;
        }
        // And the signed measured angle agrees with every target.
        for (const DrivenCrease& c : seq.units().creases) {
          const double a = fold_angle_deg(r.X, c.p, c.q, third_vertex(m.F, c.face_a, c.p, c.q),
                                          third_vertex(m.F, c.face_b, c.p, c.q));
          ASSERT_NEAR(a, sign * k, 0.01) << letter << " step " << k;
        }
      }
      EXPECT_LE(factorizations, 1.5 * seq.last_step()) << letter;
      // At 90° the far edge x = 60 (or x = 0) stands 30 mm off the sheet.
      const StepResult last = seq.solve_step(seq.last_step());
      EXPECT_NEAR(last.X.col(2).cwiseAbs().maxCoeff(), 30, 1e-6);
    }
}

// A rigid fold about a fixed line moves every unit by the same rotation per
// step, so the predictor (each unit repeats its last step's motion) lands on
// the next step's solution: with two steps behind it, a step starts far below
// the energy posing alone leaves and needs one fresh factorisation at most.
TEST(FoldSequence, ThePredictorLandsAStraightFoldOnItsNextStep) {
  const FoldMesh m = straight('V', 90);
  FoldOptions o = model_options(CreaseModel::kRigid);
  o.tolerance = 1e-14;
  FoldSequence seq(m, o);
  for (int k = 0; k <= 3; ++k) seq.solve_step(k);
  for (int k = 4; k <= 12; ++k) {
    const StepResult r = seq.solve_step(k);
    EXPECT_LE(r.factorizations, 1) << "step " << k;
    EXPECT_LE(r.figures.strain_max, 1e-9) << "step " << k;
  }
  // Without history (a fresh sequence restored to a step with no previous
  // motions) the same step needs the full solve.
  FoldSequence cold(m, o);
  cold.restore(12, seq.unit_motions(), {});
  const StepResult r = cold.solve_step(13);
  FoldSequence warm(m, o);
  warm.restore(12, seq.unit_motions(), seq.previous_unit_motions());
  const StepResult w = warm.solve_step(13);
  EXPECT_LT(w.iterations, r.iterations);
}

TEST(FoldSequence, ACurvedCreaseFoldsTo90DegreesWithSmallStrain) {
  // One arc (ring 4 of 8) across a 90° annular sector, 384 triangles.
  const FoldMesh m = fold_mesh_from_document(arc_crease_sheet(8, 24, 60, 140, 90, {{4, 'V'}}, 90), "arc.fold");
  for (const CreaseModel model : {CreaseModel::kRigid, CreaseModel::kHinged}) {
    SCOPED_TRACE(model_name(model));
    FoldSequence seq(m, model_options(model));
    ASSERT_EQ(seq.last_step(), 90);
    StepResult r;
    for (int k = 0; k <= 90; ++k) {
      r = seq.solve_step(k);
      ASSERT_LE(r.figures.strain_max, model == CreaseModel::kRigid ? 0.01 : 0.001) << "step " << k;
    }
    EXPECT_LE(r.figures.crease_error_mean_deg, 0.5);
    EXPECT_LE(r.figures.strain_max, 0.01);
    // It really folded: the two sides stand at about 90° (far from flat).
    EXPECT_GT(r.X.col(2).array().abs().maxCoeff(), 20);
  }
}

// A curved pleat (valley and mountain arcs, the benchmark's sheet at about
// 1k triangles) with default options: every step's solve stops on its
// tolerance inside the iteration cap, at the energy a solve run far past the
// defaults (tolerance 1e-12, 400 iterations) reaches: the stop rule does not
// stop early on a slow solve.
TEST(FoldSequence, ACurvedPleatStepReachesItsMinimumWithinTheCap) {
  const auto [nr, na] = arc_grid_for(1000, 60, 180, 120);
  const FoldMesh m = fold_mesh_from_document(
      arc_crease_sheet(nr, na, 60, 180, 120, {{nr / 3, 'V'}, {2 * nr / 3, 'M'}}, 90), "pleat");
  const FoldOptions o;
  FoldOptions tight;
  tight.tolerance = 1e-12;
  tight.max_iterations = 400;
  FoldSequence seq(m, o), ref(m, tight);
  seq.solve_step(0);
  ref.solve_step(0);
  for (int k = 1; k <= 4; ++k) {
    const StepResult r = seq.solve_step(k), best = ref.solve_step(k);
    EXPECT_TRUE(r.converged) << "step " << k << ": " << r.iterations << " iterations";
    EXPECT_LT(r.iterations, o.max_iterations) << "step " << k;
    EXPECT_NEAR(r.energy.total(), best.energy.total(), 1e-4 * best.energy.total()) << "step " << k;
  }
}

// Concentric circular pleats (three arcs, valley, mountain, valley) with the
// default hinged model: the longest arc drives, the others settle; the sheet
// stays within 0.1% strain at every step and the pleats really fold.
TEST(FoldSequence, ConcentricPleatsFoldWithinATenthOfAPercentStrain) {
  const FoldMesh m = fold_mesh_from_document(
      arc_crease_sheet(8, 24, 60, 140, 90, {{2, 'V'}, {4, 'M'}, {6, 'V'}}, 90), "arcs.fold");
  FoldSequence seq(m, FoldOptions{});
  ASSERT_EQ(seq.lines().size(), 3u);
  StepResult r;
  double strain = 0;
  for (int k = 0; k <= seq.last_step(); ++k) {
    r = seq.solve_step(k);
    strain = std::max(strain, r.figures.strain_max);
  }
  std::printf("concentric pleats: max strain over the run %.3g; line means", strain);
  for (const LineFigures& l : r.lines) std::printf(" %.1f", l.mean_deg);
  std::printf("\n");
  EXPECT_LE(strain, 0.001);
  EXPECT_GT(r.X.col(2).array().abs().maxCoeff(), 20);
  // Every pleat stays on its drawn branch (valley +, mountain −).
  for (size_t i = 0; i < r.lines.size(); ++i)
    EXPECT_GT(r.lines[i].mean_deg * seq.lines()[i].target_deg, 0) << seq.lines()[i].id;
}

TEST(FoldSequence, RestoringAStepContinuesBitForBit) {
  const FoldMesh m =
      fold_mesh_from_document(arc_crease_sheet(6, 16, 60, 140, 90, {{2, 'V'}, {4, 'M'}}, 90), "arc.fold");
  FoldOptions o;
  o.max_angle_deg = 12;
  FoldSequence a(m, o);
  std::vector<primo::RigidMotion> at5, at4;
  std::vector<double> offsets5, previous_offsets5;
  std::vector<Eigen::MatrixX3d> xa;
  for (int k = 0; k <= a.last_step(); ++k) {
    xa.push_back(a.solve_step(k).X);
    if (k == 5) {
      at5 = a.unit_motions();
      at4 = a.previous_unit_motions();
      offsets5 = a.drive_offsets();
      previous_offsets5 = a.previous_drive_offsets();
    }
  }
  ASSERT_FALSE(at4.empty());
  // The driving lines' hinges aim beyond the schedule by then.
  ASSERT_EQ(offsets5.size(), a.lines().size());
  FoldSequence b(m, o);
  b.restore(5, at5, at4, offsets5, previous_offsets5);
  for (int k = 6; k <= b.last_step(); ++k) {
    const Eigen::MatrixX3d xb = b.solve_step(k).X;
    ASSERT_TRUE((xb.array() == xa[static_cast<size_t>(k)].array()).all()) << "step " << k;
  }
}

// The mean hold is exact within each step (re-posed and re-solved until
// every driving line's length-weighted mean is within 0.01° of its
// schedule), not one step late; and no crease edge passes max angle,
// although the angle varies along each line and the hold turns the hinges
// beyond the schedule: edges that would pass it are held there.
TEST(FoldSequence, DrivingMeansMeetTheScheduleAtEveryStepAndNoEdgePassesTheEdgeLimit) {
  const FoldMesh m =
      fold_mesh_from_document(arc_crease_sheet(6, 16, 60, 140, 90, {{2, 'V'}, {4, 'M'}}, 90), "pleat.fold");
  FoldOptions o;
  o.max_angle_deg = 20;
  o.edge_limit_deg = 20;  // where the schedule ends, so that the limit is reached cheaply
  FoldSequence seq(m, o);
  double worst_mean = 0, worst_edge = 0, spread = 0;
  int at_cap = 0;
  for (int k = 0; k <= seq.last_step(); ++k) {
    const StepResult r = seq.solve_step(k);
    for (size_t l = 0; l < r.lines.size(); ++l) {
      if (!seq.line_driving()[l]) continue;
      worst_mean = std::max(worst_mean, std::abs(r.lines[l].mean_deg - r.lines[l].scheduled_deg));
      ASSERT_LE(std::abs(r.lines[l].mean_deg - r.lines[l].scheduled_deg), 0.01)
          << seq.lines()[l].id << " step " << k;
      spread = std::max(spread, r.lines[l].max_deg - r.lines[l].min_deg);
    }
    for (size_t i = 0; i < seq.units().creases.size(); ++i) {
      const double a = std::abs(r.figures.crease_angle_deg[i]);
      worst_edge = std::max(worst_edge, a);
      ASSERT_LE(a, o.edge_limit_deg + 0.01) << "crease " << i << " step " << k;
      if (k == seq.last_step() && a >= o.edge_limit_deg - 0.01) ++at_cap;
    }
    if (k >= 2) EXPECT_LE(r.figures.strain_max, 1e-3) << "step " << k;
  }
  std::printf(
      "pleat to %g°: worst mean off schedule %.4f°, largest edge angle %.4f°, spread along a line %.3f°, "
      "%d edges at the cap\n",
      o.max_angle_deg, worst_mean, worst_edge, spread, at_cap);
  // Not vacuous: the angle varies along the lines, so with the mean at the
  // schedule at the limit some edges would pass it; they sit at the cap.
  EXPECT_GT(spread, 0.05);
  EXPECT_GT(at_cap, 0);
}

// --trace: one line per solver call of every step and one per prediction,
// and the fold is the same bit for bit with it as without.
TEST(FoldSequence, TracingNamesEverySolverCallAndDoesNotChangeABit) {
  const FoldMesh m = fold_mesh_from_document(arc_crease_sheet(6, 16, 60, 140, 90, {{3, 'M'}}, 90), "arc.fold");
  FoldOptions o;
  o.max_angle_deg = 4;
  FoldSequence plain(m, o);
  std::vector<std::string> lines;
  o.trace = [&](const std::string& line) { lines.push_back(line); };
  FoldSequence traced(m, o);
  for (int k = 0; k <= plain.last_step(); ++k) {
    const size_t before = lines.size();
    const StepResult r1 = plain.solve_step(k), r2 = traced.solve_step(k);
    ASSERT_TRUE((r1.X.array() == r2.X.array()).all()) << "step " << k;
    EXPECT_EQ(r1.iterations, r2.iterations);
    // This step's lines: each names the step; the solver calls' iterations add up to the step's.
    int iterations = 0, predictions = 0;
    const std::string name = "step " + std::to_string(k) + " ";
    for (size_t i = before; i < lines.size(); ++i) {
      ASSERT_EQ(lines[i].rfind(name, 0), 0u) << lines[i];
      if (lines[i].find(" prediction: ") != std::string::npos) ++predictions;
      for (size_t at = lines[i].find(" ["); at != std::string::npos; at = lines[i].find(" [", at + 1))
        ++iterations;
    }
    EXPECT_EQ(iterations, r2.iterations) << "step " << k;
    // From step 2 on (no springs to seed: one driving line) every step is
    // predicted; step 1 has no motion to repeat (step 0 is the flat sheet).
    EXPECT_EQ(predictions, k >= 2 ? 1 : 0) << "step " << k;
    EXPECT_NE(lines.back().find(name + "done: "), std::string::npos) << lines.back();
  }
}

TEST(FoldSequence, ThreadCountDoesNotChangeABit) {
  const FoldMesh m = fold_mesh_from_document(arc_crease_sheet(6, 16, 60, 140, 90, {{3, 'M'}}, 90), "arc.fold");
  FoldOptions o;
  o.max_angle_deg = 8;
  FoldSequence one(m, o);
  o.threads = 2;
  FoldSequence two(m, o);
  for (int k = 0; k <= one.last_step(); ++k) {
    const StepResult r1 = one.solve_step(k), r2 = two.solve_step(k);
    ASSERT_TRUE((r1.X.array() == r2.X.array()).all()) << "step " << k;
    EXPECT_EQ(r1.iterations, r2.iterations);
  }
}

TEST(FoldSequence, ExplodingStrainStopsWithTheStepAndTheEdge) {
  const FoldMesh m = fold_mesh_from_document(arc_crease_sheet(6, 16, 60, 140, 90, {{3, 'V'}}, 90), "arc.fold");
  FoldOptions o;
  o.max_strain = 1e-7;  // a curved fold strains the sheet more than this at once
  FoldSequence seq(m, o);
  EXPECT_NO_THROW(seq.solve_step(0));
  try {
    for (int k = 1; k <= seq.last_step(); ++k) seq.solve_step(k);
    FAIL() << "no step diverged";
  } catch (const StepDiverged& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("step " + std::to_string(e.step()) + " (", 0), 0u) << what;
    EXPECT_NE(what.find("strain exploded"), std::string::npos) << what;
    EXPECT_NE(what.find("edge "), std::string::npos) << what;
  }
}

TEST(FoldSequence, NonFiniteEnergyStopsCleanly) {
  const FoldMesh m = straight('V', 90);
  FoldOptions o;
  o.stretch_weight = std::numeric_limits<double>::infinity();
  try {
    FoldSequence seq(m, o);
    for (int k = 0; k <= seq.last_step(); ++k) seq.solve_step(k);
    FAIL() << "an infinite weight folded";
  } catch (const StepDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();
  } catch (const Error& e) {
    // The solver may refuse the weight up front: also a clean stop.
    EXPECT_NE(std::string(e.what()), "");
  }
}

}  // namespace
}  // namespace cf::fold

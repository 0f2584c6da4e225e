// What cleaning a hub's curls does to the folded sheet (issue 12): six
// creases leave one hub, each with a 0.4 mm hook drawn inside the snap
// distance (hooked_hub.h), all driving (every curved line does). Folded one
// 5° step at 3× the default edge (as the corpus table folds), with the
// hooks as drawn and with each replaced by its chord.

#include <gtest/gtest.h>

#include <cstdio>

#include "fold/fold_mesh.h"
#include "fold/fold_sequence.h"
#include "hooked_hub.h"
#include "mesh/crease_mesh.h"

namespace cf::mesh {
namespace {

double folded_strain(double clean_curls_deg) {
  MeshOptions o;
  o.merge_tolerance_mm = testing::kHookedHubTolerance;
  o.max_edge_scale = 3;
  o.clean_curls_deg = clean_curls_deg;
  const CreaseMesh mesh = crease_mesh(testing::hooked_hub(6, 0.4), o);
  const auto fm = fold::fold_mesh_from_document(mesh_fold_document(mesh, "hub"), "hub");
  fold::FoldOptions fo;
  fo.step_deg = 5;
  fo.max_angle_deg = 5;
  fold::FoldSequence seq(fm, fo);
  EXPECT_EQ(seq.last_step(), 1);
  return seq.solve_step(1).figures.strain_max;
}

// The hooks' 0.04–0.07 mm edges carry the fold's worst strain as drawn; with
// the chords it about halves (measured: 0.190% -> 0.097%; where the rest
// sits is not traced).
TEST(CurlFold, ReplacingAHubsCurlsByChordsLowersTheFoldsWorstStrain) {
  const double drawn = folded_strain(0), cleaned = folded_strain(MeshOptions{}.clean_curls_deg);
  std::printf("hooked hub at 5 degrees: max strain %.4f%% as drawn, %.4f%% with chords\n", drawn * 100,
              cleaned * 100);
  EXPECT_GT(drawn, 0);
  EXPECT_LT(cleaned, 0.7 * drawn);
}

}  // namespace
}  // namespace cf::mesh

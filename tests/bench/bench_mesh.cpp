// curvefold-bench-mesh [--max-edge MM] [--rings N] [--fold-levels K]: meshes a
// large generated curved-crease pattern and reports time and size, against the
// constrained Delaunay triangulation of the same lines without refinement,
// measured in the same run. Then the discretisation figures of a single
// circular valley (radius 100 mm, 90 degrees) meshed at the default size and
// at 1/2 and 1/4 of it (max edge, chord sagitta and curvature grading scaled
// together). Its exact fold is an isometry at a constant fold angle along
// the crease: both sides become cones with their apex over the circle's
// centre, the crease a circle of radius R cos(rho/2), so every strain is
// discretisation (and solver) error. First, without a solver, the strain of
// each mesh mapped onto that exact fold (every vertex where the isometry
// takes it): the mesh's own error, an upper bound for its best state. Then
// each mesh folded to 90 degrees in 30-degree steps by the fold stage,
// solved far past its default (tolerance 1e-12, up to 1000 iterations per
// step; --fold-* change it), with its max strain, the iterations spent and
// whether every step converged. Ends with one JSON line. Options are checked
// before any work (--help lists them); a bad one is a line on stderr and exit 2.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "arc_pattern.h"
#include "common/app_main.h"
#include "common/option_checks.h"
#include "fold/fold_mesh.h"
#include "fold/fold_sequence.h"
#include "mesh/crease_mesh.h"
#include "util/error.h"
#include "util/timer.h"

namespace {

using cf::pattern::Line;
using cf::pattern::LineKind;

// A 300 mm square sheet: `rings` concentric circles alternating mountain and
// valley (flattened to 0.5° steps), crossed by 24 straight radial creases, so
// the arrangement has many exact crossings and the mesh many curved creases.
cf::pattern::CreasePattern big_pattern(int rings) {
  cf::pattern::CreasePattern p;
  p.file = "generated";
  Line sheet;
  sheet.points = {{-150, -150}, {150, -150}, {150, 150}, {-150, 150}};
  sheet.closed = true;
  sheet.source = "sheet";
  p.lines.push_back(sheet);
  for (int r = 1; r <= rings; ++r) {
    Line c;
    const double radius = 140.0 * r / rings;
    for (int i = 0; i < 720; ++i) {
      const double t = 2 * std::numbers::pi * i / 720;
      c.points.emplace_back(radius * std::cos(t), radius * std::sin(t));
    }
    c.closed = true;
    c.kind = r % 2 ? LineKind::Mountain : LineKind::Valley;
    c.fold_angle_deg = r % 2 ? -60 : 60;
    c.source = "ring" + std::to_string(r);
    p.lines.push_back(c);
  }
  for (int k = 0; k < 24; ++k) {
    const double t = 2 * std::numbers::pi * (k + 0.5) / 24;
    Line l;
    l.points = {{10 * std::cos(t), 10 * std::sin(t)}, {145 * std::cos(t), 145 * std::sin(t)}};
    l.kind = LineKind::Unassigned;
    l.source = "ray" + std::to_string(k);
    p.lines.push_back(l);
  }
  return p;
}

// A figure for the JSON line, to four significant digits.
std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

struct FoldFigure {
  int triangles = 0;
  double strain_max = 0;
  double seconds = 0;
  int iterations = 0;     // over all steps
  bool converged = true;  // every step stopped on its tolerance
};

// The arc meshed at `scale` times the default sizes.
cf::mesh::CreaseMesh arc_mesh(double scale) {
  namespace t = cf::mesh::testing;
  return cf::mesh::crease_mesh(t::isometric_arc_pattern(t::arc_chord_sagitta(scale)), t::arc_mesh_options(scale));
}

// That mesh folded to 90°.
FoldFigure folded_arc(double scale, const cf::fold::FoldOptions& fold_options) {
  const auto mesh = arc_mesh(scale);
  const auto fm = cf::fold::fold_mesh_from_document(cf::mesh::mesh_fold_document(mesh, "bench"), "arc");
  const cf::fold::FoldOptions& fo = fold_options;
  cf::Timer t;
  cf::fold::FoldSequence seq(fm, fo);
  FoldFigure f;
  f.triangles = mesh.summary.triangles;
  for (int k = 1; k <= seq.last_step(); ++k) {
    const auto r = seq.solve_step(k);
    f.strain_max = r.figures.strain_max;
    f.iterations += r.iterations;
    f.converged = f.converged && r.converged;
  }
  f.seconds = t.seconds();
  return f;
}

// What the command line sets.
struct BenchOptions {
  double max_edge_mm = 1;  // the big pattern's largest triangle edge
  int rings = 40;          // the big pattern's circles
  bool fold_only = false;  // a 1-ring big pattern at 10 mm: the arc's figures are what is wanted
  int first_level = 0;     // the arc folded at levels first_level .. fold_levels - 1,
  int fold_levels = 3;     // level l at 2^-l times the default size
  // The fold of the arc: solved to convergence by default (see the README's
  // benchmark note), so that its strain is the mesh's discretisation error.
  cf::fold::FoldOptions fold = [] {
    cf::fold::FoldOptions fo;
    fo.step_deg = 30;
    fo.tolerance = 1e-12;
    fo.max_iterations = 1000;
    return fo;
  }();
};

// The whole benchmark: exit status 0.
int mesh_bench(const BenchOptions& b) {
  const cf::fold::FoldOptions& fo = b.fold;
  const int rings = b.fold_only ? 1 : b.rings;
  const auto pattern = big_pattern(rings);

  cf::mesh::MeshOptions plain;
  plain.refine = false;
  plain.free_strips = false;
  cf::Timer t0;
  const auto base = cf::mesh::crease_mesh(pattern, plain);
  const double base_s = t0.seconds();

  cf::mesh::MeshOptions options;
  options.max_edge_mm = b.fold_only ? 10 : b.max_edge_mm;
  cf::Timer t1;
  const auto mesh = cf::mesh::crease_mesh(pattern, options);
  const double s = t1.seconds();

  const auto& m = mesh.summary;
  std::printf("pattern: 300 mm square, %d rings of 720 segments, 24 radial creases\n", rings);
  std::printf("unrefined CDT: %d triangles in %.3f s\n", base.summary.triangles, base_s);
  std::printf(
      "refined (max edge %g mm, min angle %g°): %d vertices, %d triangles, smallest angle %.2f°, "
      "%d crease-pair "
      "and %d strip splits, %.3f s (%.0f triangles/s)\n",
      m.max_edge_mm, m.min_angle_deg, m.vertices, m.triangles, m.smallest_angle_deg, m.crease_pair_splits,
      m.strip_splits, s, m.triangles / s);
  double prev = 0;
  // The discretisation figures, finest last: the meshes mapped onto the
  // exact fold, then folded.
  std::string mapped, mapped_ratios;
  for (int level = 0; level < 3; ++level) {
    const double scale = std::pow(0.5, level);
    const auto mesh = arc_mesh(scale);
    const auto r = cf::mesh::testing::mapped_arc_strain(mesh, 90);
    std::printf(
        "arc at %g x the default size: %d triangles, mapped onto the exact fold at 90 deg: max strain %.4g%%%s\n",
        scale, mesh.summary.triangles, 100 * r.strain_max,
        r.crease_on_circle ? "" : " (crease off the circle: not an isometry)");
    mapped += (level ? "," : "") + number(r.strain_max);
    if (level) mapped_ratios += (level > 1 ? "," : "") + number(prev / r.strain_max);
    prev = r.strain_max;
  }
  std::string strains, ratios, iterations, converged;
  for (int level = b.first_level; level < b.fold_levels; ++level) {
    const double scale = std::pow(0.5, level);
    const FoldFigure f = folded_arc(scale, fo);
    std::printf(
        "arc at %g x the default size: %d triangles, max strain at 90 deg %.4g%% (%d iterations, %s, %.1f s)\n",
        scale, f.triangles, 100 * f.strain_max, f.iterations, f.converged ? "converged" : "NOT converged",
        f.seconds);
    std::fflush(stdout);
    const bool first = level == b.first_level;
    strains += (first ? "" : ",") + number(f.strain_max);
    iterations += (first ? "" : ",") + std::to_string(f.iterations);
    converged += std::string(first ? "" : ",") + (f.converged ? "true" : "false");
    if (!first) ratios += (level > b.first_level + 1 ? "," : "") + number(prev / f.strain_max);
    prev = f.strain_max;
  }
  std::printf(
      "{\"bench\":\"mesh\",\"triangles\":%d,\"seconds\":%.4f,\"baseline_cdt_seconds\":%.4f,"
      "\"baseline_cdt_triangles\":%d,\"over_baseline\":%.3f,\"arc_mapped_strain_max_by_size\":[%s],"
      "\"arc_mapped_ratio_per_halving\":[%s],\"arc_strain_max_by_size\":[%s],"
      "\"arc_strain_ratio_per_halving\":[%s],\"arc_fold_iterations\":[%s],\"arc_fold_converged\":[%s],"
      "\"arc_fold\":{\"creases\":\"%s\",\"tolerance\":%g,\"max_iterations\":%d,\"step_deg\":%g}}\n",
      m.triangles, s, base_s, base.summary.triangles, s / base_s, mapped.c_str(), mapped_ratios.c_str(),
      strains.c_str(), ratios.c_str(), iterations.c_str(), converged.c_str(),
      fo.creases == cf::fold::CreaseModel::kRigid ? "rigid" : "hinged", fo.tolerance, fo.max_iterations,
      fo.step_deg);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Mesh a large generated curved-crease pattern against its unrefined CDT, then the discretisation error of a "
      "circular valley meshed at 1, 1/2 and 1/4 of the default size; the last line is JSON."};
  BenchOptions b;
  cf::fold::FoldOptions& fo = b.fold;
  using namespace cf::app;
  app.add_option("--max-edge", b.max_edge_mm, "the big pattern's largest triangle edge, mm (0: diagonal / 40)")
      ->capture_default_str()
      ->check(non_negative("mm"));
  app.add_option("--rings", b.rings, "the big pattern's concentric circles")
      ->capture_default_str()
      ->check(integer_in(1, 1000));
  app.add_flag("--fold-only", b.fold_only, "a 1-ring big pattern at 10 mm, for the arc's figures");
  // Level 5 is about 3.7M triangles, level 6 would pass CF_MAX_TRIANGLES (1e7).
  app.add_option("--fold-levels", b.fold_levels,
                 "fold the arc at levels --fold-first-level to this - 1 (level L: 2^-L x the default size; 0: "
                 "no fold)")
      ->capture_default_str()
      ->check(integer_in(0, 6));
  app.add_option("--fold-first-level", b.first_level, "the first level the arc is folded at")
      ->capture_default_str()
      ->check(integer_in(0, 5));
  std::string creases = "hinged";
  app.add_option("--fold-creases", creases, "the arc fold's crease model")
      ->capture_default_str()
      ->check(CLI::IsMember({"hinged", "rigid"}));
  app.add_option("--fold-tolerance", fo.tolerance, "the arc fold's tolerance (as curvefold-fold --tolerance)")
      ->capture_default_str()
      ->check(positive());
  app.add_option("--fold-iterations", fo.max_iterations, "the arc fold's iterations per step at most")
      ->capture_default_str()
      ->check(integer_in(1, 100000));
  app.add_option("--fold-step", fo.step_deg, "the arc fold's step, degrees (it folds to 90)")
      ->capture_default_str()
      ->check(number_in_open_closed(0, 90, "degrees"));
  app.add_option("--fold-stretch", fo.stretch_weight, "the arc fold's stretch weight (the bend term has 1)")
      ->capture_default_str()
      ->check(positive());
  return run_app("curvefold-bench-mesh", app, argc, argv, [&] {
    if (b.first_level > b.fold_levels)
      throw cf::Error("--fold-first-level: must be at most --fold-levels (" + std::to_string(b.fold_levels) +
                      "), got \"" + std::to_string(b.first_level) + "\"");
    fo.creases = creases == "rigid" ? cf::fold::CreaseModel::kRigid : cf::fold::CreaseModel::kHinged;
    return mesh_bench(b);
  });
}

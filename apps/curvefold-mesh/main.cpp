// curvefold-mesh PATTERN -o MESH.fold: a crease pattern (SVG or FOLD) to a
// quality constrained-Delaunay triangle mesh, written as FOLD (and OBJ).

#include <cstdio>
#include <filesystem>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "io/fold_document.h"
#include "io/obj_file.h"
#include "mesh/crease_mesh.h"
#include "pattern/read_pattern.h"
#include "util/error.h"
#include "util/number_format.h"

#ifndef CF_VERSION
#define CF_VERSION "0"
#endif

namespace {

std::string mm(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}

// Four significant digits: a size to read, not to feed back (the exact
// scaled size is --max-edge-scale).
std::string size_mm(double x) { return cf::format_significant(x, 4); }

void print_summary(const cf::mesh::MeshSummary& s) {
  using cf::pattern::LineKind;
  std::fprintf(stderr,
               "curvefold-mesh: %d vertices, %d triangles, smallest angle %.2f° (bound %s°, max "
               "edge %s mm)\n",
               s.vertices, s.triangles, s.smallest_angle_deg, cf::format_number(s.min_angle_deg).c_str(),
               size_mm(s.max_edge_mm).c_str());
  const std::pair<LineKind, const char*> kinds[] = {
      {LineKind::Mountain, "mountain"}, {LineKind::Valley, "valley"}, {LineKind::Unassigned, "unassigned"},
      {LineKind::Cut, "cut"},           {LineKind::Facet, "facet"},   {LineKind::Boundary, "boundary"}};
  for (const auto& c : s.cleaned) std::fprintf(stderr, "curvefold-mesh: cleaned: %s\n", c.c_str());
  if (s.size_sources)
    std::fprintf(stderr,
                 "curvefold-mesh: triangles graded down to %s mm at %d crease points (curved, ends, "
                 "crossings)\n",
                 size_mm(s.smallest_size_mm).c_str(), s.size_sources);
  std::string line = "curvefold-mesh: edges:";
  for (const auto& [k, name] : kinds) {
    const auto& t = s.of(k);
    if (t.edges) line += std::string(" ") + name + " " + std::to_string(t.edges) + " (" + mm(t.length_mm) + " mm)";
  }
  std::fprintf(stderr, "%s\n", line.c_str());
  if (s.crease_pair_splits || s.strip_splits)
    std::fprintf(stderr,
                 "curvefold-mesh: split %d triangles lying on two creases, %d spanning from one "
                 "crease to another\n",
                 s.crease_pair_splits, s.strip_splits);
  if (s.sharp_wedges)
    std::fprintf(stderr,
                 "curvefold-mesh: kept %d triangles on two creases that meet at less than twice the angle "
                 "bound (a split would cut the drawing's angle)\n",
                 s.sharp_wedges);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Triangulate a crease pattern (SVG or FOLD) into mesh.fold."};
  std::string input, output, obj;
  cf::mesh::MeshOptions mesh_options;
  cf::pattern::PatternOptions pattern_options;
  using namespace cf::app;
  app.add_option("PATTERN", input, "crease pattern, .svg or .fold (else told by its content)")
      ->required()
      ->check(existing_file());
  app.add_option("-o,--output", output, "mesh to write (FOLD)")->required()->check(writable_file());
  app.add_option("--obj", obj, "also write the flat mesh as OBJ")->check(writable_file());
  app.add_option("--max-edge", mesh_options.max_edge_mm, "largest triangle edge, mm (0: diagonal / 40)")
      ->check(non_negative("mm"));
  app.add_option("--max-edge-scale", mesh_options.max_edge_scale,
                 "multiplies the largest edge, given or default (0.5: a mesh twice as fine)")
      ->capture_default_str()
      ->check(positive());
  app.add_option("--min-angle", mesh_options.min_angle_deg, "smallest triangle angle refinement aims for, degrees")
      ->capture_default_str()
      ->check(number_in(0, cf::mesh::kMaxMinAngleDeg, "degrees"));
  app.add_option("--curvature-strain", mesh_options.curvature_strain,
                 "triangle size next to a curved crease of radius R is sqrt(24 x this) R (0: no grading)")
      ->capture_default_str()
      ->check(number_in(0, 0.04));
  app.add_option("--end-size", mesh_options.end_size_ratio,
                 "triangle size at crease ends inside the sheet and crossings, fraction of the max edge (0: none)")
      ->capture_default_str()
      ->check(number_in(0, 1));
  app.add_option("--curve-tolerance", pattern_options.curve_tolerance_mm,
                 "largest distance between a curve and its flattened polyline, mm (0: from the size)")
      ->check(non_negative("mm"));
  app.add_option("--merge-tolerance", mesh_options.merge_tolerance_mm,
                 "points closer than this are merged, mm; dangling line ends snap to lines 10 times as far "
                 "(0: 1e-4 of the diagonal)")
      ->check(non_negative("mm"));
  app.add_option("--gather-ends", mesh_options.gather_ends,
                 "ends of 3 or more lines within this x the merge tolerance of each other become one point, a "
                 "vertex drawn as scattered ends (0: off)")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option("--open-cusps", mesh_options.open_cusps_deg,
                 "two lines leaving a point less than 4 degrees apart (or this angle if smaller, at least 3), or "
                 "a line ending on another (or short of it, snapped) that close to it: the later one (the ending "
                 "one) is opened to this angle, degrees (0: off)")
      ->capture_default_str()
      ->check(number_in(0, 20, "degrees"));
  app.add_option("--clean-curls", mesh_options.clean_curls_deg,
                 "a curve ending on a junction that turns by more than this within the snap distance of it "
                 "(a curl drawn smaller than the snap): its points there are replaced by one chord, degrees "
                 "(0: off)")
      ->capture_default_str()
      ->check(number_in(0, 180, "degrees"));
  app.add_option("--width-mm", pattern_options.width_mm, "physical width of the drawing, mm (0: from the file)")
      ->check(non_negative("mm"));
  app.add_flag("--snap-colors", pattern_options.snap_colors,
               "off-palette colours snap to the nearest palette colour");
  app.add_flag("--unassigned-when-no-creases", pattern_options.unassigned_when_no_creases,
               "read an all-black pattern's interior lines as unassigned creases (U)");
  return run_app("curvefold-mesh", app, argc, argv, [&] {
    const auto pattern = cf::pattern::read_pattern(input, pattern_options);
    const auto mesh = cf::mesh::crease_mesh(pattern, mesh_options);
    // Both files are built before either is written, so bad input leaves neither.
    const auto doc = cf::mesh::mesh_fold_document(mesh, std::string("curvefold-mesh ") + CF_VERSION);
    for (const auto& w : pattern.warnings) say("curvefold-mesh", "warning: " + input + ": " + w);
    for (const auto& w : mesh.summary.warnings) say("curvefold-mesh", "warning: " + input + ": " + w);
    cf::io::write_fold(output, doc);
    if (!obj.empty()) cf::io::write_obj(obj, cf::mesh::mesh_obj(mesh));
    print_summary(mesh.summary);
    return 0;
  });
}

// curvefold-deform MESH -o OUT.obj: PriMo shape editing with fixed regions
// and rigid handles (--constraints), or the robustness demo (--scramble SEED).
// Exit 0 on success, 2 on bad input or options (nothing written), 1 when the
// solve itself fails.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <vector>

#include "deform/deform_constraints.h"
#include "deform/deform_report.h"
#include "deform/demo_meshes.h"
#include "deform/deformed_shape.h"
#include "deform/triangle_mesh_file.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/timer.h"

namespace {
void say(const std::string& message) { std::fprintf(stderr, "curvefold-deform: %s\n", message.c_str()); }
}  // namespace

int main(int argc, char** argv) {
  cf::Timer total;
  CLI::App app{"PriMo shape editing: deform a triangle mesh with fixed regions and rigid handles, "
               "or scramble its prisms and recover the shape (robustness demo)."};
  std::string mesh_path, out_path, constraints_path, report_path, generate, write_input;
  std::optional<std::uint64_t> scramble;
  std::vector<double> size;
  std::vector<int> segments;
  cf::deform::DeformOptions options;
  options.solver.max_iterations = 50;
  double resolution = 4;

  app.add_option("MESH", mesh_path, "input mesh (OBJ, OFF, PLY, STL, OM); omit with --generate");
  app.add_option("-o,--output", out_path, "output OBJ (input's vertex order)")->required();
  app.add_option("--constraints", constraints_path, "constraints JSON (fixed regions, handles)");
  app.add_option("--scramble", scramble, "robustness demo: scramble every free prism with this seed, then recover");
  app.add_option("--iterations", options.solver.max_iterations, "Newton-type iterations per solve at most")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--tolerance", options.solver.tolerance, "stop when the relative energy decrease falls below this")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--substeps", options.substeps, "move handles in this many steps (0: the constraints' value, default 1)")
      ->check(CLI::Range(0, 10000));
  app.add_option("--prism-half-height,--prism-height", options.solver.prism_half_height,
                 "prism half-height in mesh units (0: half the mean edge length)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--threads", options.solver.threads, "threads for assembly and projection (same result for any)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  app.add_option("--report", report_path, "per-iteration report JSON");
  app.add_option("--generate", generate, "use a generated demo mesh instead of MESH")
      ->check(CLI::IsMember({"bar", "plane", "cylinder", "sphere"}));
  app.add_option("--size", size, "demo mesh extent X,Y,Z (bar 8,1,1; plane 4,4; cylinder diameter,_,height 1,1,4; "
                                 "sphere diameter 2)")
      ->delimiter(',')
      ->expected(1, 3);
  app.add_option("--resolution", resolution, "demo mesh segments per unit length")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--segments", segments, "demo mesh segment counts (bar x,y,z; plane x,y; cylinder around,along; "
                                         "sphere around,rings)")
      ->delimiter(',')
      ->expected(1, 3);
  app.add_option("--write-input", write_input, "also write the (generated) input mesh as OBJ");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    say(e.what());
    return cf::kExitBadInput;
  }

  cf::deform::TriangleMesh mesh;
  cf::deform::DeformConstraints constraints;
  std::string mesh_name;
  try {
    if (generate.empty() == mesh_path.empty())
      throw cf::Error(generate.empty() ? "give a MESH or --generate bar|plane|cylinder|sphere"
                                       : "give either a MESH or --generate, not both");
    if (generate.empty() && (!size.empty() || !segments.empty() || app.count("--resolution")))
      throw cf::Error("--size, --segments and --resolution only apply with --generate");
    if (!generate.empty()) {
      cf::deform::DemoMeshOptions demo;
      demo.shape = cf::deform::demo_shape_named(generate);
      for (size_t k = 0; k < size.size(); ++k) {
        if (!(size[k] > 0)) throw cf::Error("--size components must be positive");
        demo.size[static_cast<int>(k)] = size[k];
      }
      for (size_t k = 0; k < segments.size(); ++k) {
        if (segments[k] < 1) throw cf::Error("--segments counts must be at least 1");
        demo.segments[static_cast<int>(k)] = segments[k];
      }
      demo.resolution = resolution;
      mesh = cf::deform::demo_mesh(demo);
      mesh_name = "generated " + generate;
      cf::deform::check_triangle_mesh(mesh, mesh_name);
    } else {
      mesh = cf::deform::read_triangle_mesh(mesh_path);
      mesh_name = mesh_path;
    }
    if (!constraints_path.empty()) constraints = cf::deform::read_deform_constraints(constraints_path);
    // Validate the constraints against the mesh before any work or output.
    (void)cf::deform::face_roles(constraints, mesh);
  } catch (const cf::Error& e) {
    say(e.what());
    return cf::kExitBadInput;
  }

  options.scramble_seed = scramble;
  cf::deform::DeformResult result;
  try {
    result = cf::deform::deformed_shape(mesh, constraints, options);
  } catch (const cf::Error& e) {
    say(e.what());
    return cf::kExitFailed;
  }

  try {
    if (!write_input.empty()) cf::deform::write_triangle_mesh_obj(write_input, mesh, {"curvefold-deform input: " + mesh_name});
    cf::deform::write_triangle_mesh_obj(out_path, {result.V, mesh.F}, {"curvefold-deform"});
    if (!report_path.empty()) {
      cf::deform::DeformReportInfo info;
      info.mesh = mesh_name;
      info.vertices = static_cast<int>(mesh.V.rows());
      info.faces = static_cast<int>(mesh.F.rows());
      info.scramble_seed = scramble;
      info.total_s = total.seconds();
      cf::write_file_atomic(report_path, cf::deform::deform_report_json(result, info));
    }
  } catch (const cf::Error& e) {
    say(e.what());
    return cf::kExitBadInput;
  }

  int iterations = 0;
  bool converged = true;
  for (const auto& s : result.solves) {
    iterations += static_cast<int>(s.stats.iterations.size());
    converged = converged && s.stats.converged;
  }
  std::fprintf(stderr, "curvefold-deform: %d faces (%d fixed, %d handle), %zu solve(s), %d iterations%s",
               static_cast<int>(mesh.F.rows()), result.roles.fixed_faces, result.roles.handle_faces,
               result.solves.size(), iterations, converged ? ", converged" : ", stopped at the iteration cap");
  if (scramble)
    std::fprintf(stderr, ", max deviation after rigid alignment %.3g of the bbox diagonal",
                 result.max_deviation_aligned / result.bbox_diagonal);
  std::fprintf(stderr, ", %.2f s\n", total.seconds());
  return 0;
}
